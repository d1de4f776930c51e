"""The toolkit's own timings of two source trees, interleaved: `thorax-ocp solve` of shipped problems
by the source of a git revision (before) and of the working tree (after), reading each result's
`provenance.wall_time_s` (the study, not the process start-up).

    python benchmarks/bench_ab.py --before 3889cab [--pairs 5] [--problems delaware_case_a ...]

The revision is checked out into a temporary git worktree and run with PYTHONPATH set to its
`src/`, on the same interpreter and kernel cache. Each round solves every problem once by each
tree, in alternating order; the line a problem gives is the median over rounds of after / before.
A first round warms the kernel cache and is not counted.
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ("delaware_case_a", "delaware_case_b", "sweep_case_a", "hysteresis_case_b", "codesign_case_a",
            "fit_paper_case_b", "fit_synthetic_b")


def solve(source: Path, problem: str, out: Path) -> float:
    env = {**os.environ, "PYTHONPATH": str(source), "THORAX_OCP_BUILD": "wait", "MPLBACKEND": "Agg"}
    subprocess.run([sys.executable, "-m", "thorax_ocp.cli", "solve", str(ROOT / "problems" / f"{problem}.yaml"),
                    "--out", str(out), "--no-plot"], env=env, cwd=ROOT, capture_output=True, check=False)
    document = yaml.safe_load((out / f"{problem}.yaml").read_text())
    return float(document["provenance"]["wall_time_s"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", required=True, help="git revision of the 'before' tree")
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--problems", nargs="*", default=list(PROBLEMS))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "before"
        subprocess.run(["git", "worktree", "add", "--detach", str(tree), args.before], cwd=ROOT, check=True,
                       capture_output=True)
        try:
            sources = {"before": tree / "src", "after": ROOT / "src"}
            times: dict[str, dict[str, list[float]]] = {p: {"before": [], "after": []} for p in args.problems}
            for round_ in range(args.pairs + 1):
                for problem in args.problems:
                    order = ("before", "after") if round_ % 2 == 0 else ("after", "before")
                    for label in order:
                        out = Path(tmp) / label
                        out.mkdir(exist_ok=True)
                        seconds = solve(sources[label], problem, out)
                        if round_ > 0:
                            times[problem][label].append(seconds)
                print(f"round {round_}{' (warm-up)' if round_ == 0 else ''} done", file=sys.stderr, flush=True)
            ratios_all = []
            for problem, t in times.items():
                ratios = [a / b for a, b in zip(t["after"], t["before"])]
                ratios_all += ratios
                print(f"bench_ab: problem={problem} before_s={statistics.median(t['before']):.4g} "
                      f"after_s={statistics.median(t['after']):.4g} median_ratio={statistics.median(ratios):.3f} "
                      f"pairs={len(ratios)}")
            print(f"bench_ab: all median_ratio={statistics.median(ratios_all):.3f} pairs={len(ratios_all)}")
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT, capture_output=True)


if __name__ == "__main__":
    main()
