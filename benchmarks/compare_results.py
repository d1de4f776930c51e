"""Compare regenerated result files with those committed at a git revision, every number bit for bit
but the fields that describe a run rather than its results (times, dates, the Dask workers' addresses,
which kernels ran compiled).

    python benchmarks/compare_results.py [--rev HEAD] [--dir results]

Prints one line a file (`same`, or how many values differ and the largest relative difference) and
the first differences; exits 1 where any file differs.
"""
from __future__ import annotations

import argparse
import io
import math
import re
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
#: keys whose values describe the run (times, dates, workers, kernels), not its results
TIMING = re.compile(r"(^|_)(time|times|date|seconds)(_s)?$|_s$|^worker$|^kernels$")


def committed(rev: str, path: str) -> bytes | None:
    done = subprocess.run(["git", "show", f"{rev}:{path}"], cwd=ROOT, capture_output=True)
    return done.stdout if done.returncode == 0 else None


def differences(old, new, path="", out=None):
    out = [] if out is None else out
    if isinstance(old, dict) and isinstance(new, dict):
        for key in sorted(set(old) | set(new), key=str):
            if TIMING.search(str(key)):
                continue
            if key not in old or key not in new:
                out.append((f"{path}.{key}", old.get(key, "<absent>"), new.get(key, "<absent>"), math.inf))
            else:
                differences(old[key], new[key], f"{path}.{key}", out)
    elif isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            out.append((f"{path}[len]", len(old), len(new), math.inf))
        for i, (a, b) in enumerate(zip(old, new)):
            differences(a, b, f"{path}[{i}]", out)
    elif isinstance(old, float) and isinstance(new, float):
        if not (old == new or (math.isnan(old) and math.isnan(new))):
            out.append((path, old, new, abs(old - new) / max(abs(old), abs(new), 1e-300)))
    elif old != new:
        out.append((path, old, new, math.inf))
    return out


def compare_table(old: bytes, new: Path):
    import pyarrow.parquet as pq
    a, b = pq.read_table(io.BytesIO(old)), pq.read_table(new)
    cols = [c for c in a.column_names if not TIMING.search(c)]
    return differences({c: a.column(c).to_pylist() for c in cols},
                       {c: b.column(c).to_pylist() if c in b.column_names else "<absent>" for c in cols})


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rev", default="HEAD")
    parser.add_argument("--dir", default="results")
    args = parser.parse_args()
    failed = 0
    for path in sorted((ROOT / args.dir).glob("*")):
        if path.suffix not in (".yaml", ".parquet"):
            continue
        old = committed(args.rev, f"results/{path.name}")
        if old is None:
            print(f"{path.name}: not committed at {args.rev}")
            continue
        if path.suffix == ".parquet":
            diff = compare_table(old, path)
        else:
            diff = differences(yaml.safe_load(old), yaml.safe_load(path.read_text()))
        if not diff:
            print(f"{path.name}: same")
            continue
        failed += 1
        largest = max(d[3] for d in diff)
        print(f"{path.name}: {len(diff)} values differ, largest relative difference {largest:.3g}")
        for where, a, b, _ in diff[:5]:
            print(f"    {where}: {str(a)[:60]} -> {str(b)[:60]}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
