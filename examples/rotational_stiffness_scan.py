"""The paper's case-C claim, from verified orbits at fixed frequencies.

The paper reports that cutting the rotational spring (case C against case A)
raises the peak stroke amplitude Theta_f* but lowers the lift and raises the
aero power. Case C's branch cannot be continued in frequency on the shipped
mesh (README, "Frequency response": without the spring the wing rests on its
locks, and the collocated branch splits into hundreds of micro-folds and
spurious multipliers), so this script computes, for both cases, the orbit at
each frequency of a grid directly (study `orbit`: cold start at the first
frequency, then warm starts), each verified by CVODES (residual, Floquet
multipliers). Peaks are taken by a parabola through the largest verified
point and its neighbours.

    python examples/rotational_stiffness_scan.py [--out results/rotational_stiffness_scan.png]
"""
import argparse
from pathlib import Path

import numpy as np

from thorax_ocp import configure
from thorax_ocp.io import load_problem_file
from thorax_ocp.metrics import GRAM_FORCE
from thorax_ocp.model import PARAM_LAYOUT
from thorax_ocp.studies import build_solver

ROOT = Path(__file__).resolve().parents[1]
CASES = ("delaware_case_a", "delaware_case_c")
FREQUENCIES = np.round(np.arange(8.0, 14.001, 0.25), 3)


def scan(name: str) -> list[dict]:
    spec = load_problem_file(ROOT / "problems" / f"{name}.yaml")
    solver, p = build_solver(spec), configure.parameter_vector(spec)
    rows, warm = [], None
    for f in FREQUENCIES:
        q = p.copy()
        q[PARAM_LAYOUT.index("omega_e")] = 2 * np.pi * f
        result = solver.solve(q, warm=warm)
        if not result.success and warm is not None:
            result = solver.solve(q)                   # cold start if the warm one fails
        if result.success:
            warm = result.orbit
        m = result.metrics
        rows.append({"f": f, "ok": result.success, "stable": result.stable,
                     "theta_f": np.degrees(m["stroke_amplitude"]), "lift": m["mean_lift"] / GRAM_FORCE,
                     "power": m["aero_power"]})
        print(f"{name} {f:6.2f} Hz: {result.status:13s} Theta_f {rows[-1]['theta_f']:6.2f} deg, "
              f"L {rows[-1]['lift']:5.3f} gf, P_a {rows[-1]['power']:.4f} W, stable {result.stable}, "
              f"residual {result.periodicity_residual:.1e}", flush=True)
    return rows


def peak(rows: list[dict], key: str) -> tuple[float, float]:
    """(frequency, value) of the parabola through the largest verified point and its neighbours."""
    ok = [r for r in rows if r["ok"]]
    i = int(np.argmax([r[key] for r in ok]))
    if 0 < i < len(ok) - 1:
        f = np.array([ok[j]["f"] for j in (i - 1, i, i + 1)])
        y = np.array([ok[j][key] for j in (i - 1, i, i + 1)])
        a, b, c = np.polyfit(f, y, 2)
        if a < 0:
            return -b / (2 * a), c - b * b / (4 * a)
    return ok[i]["f"], ok[i][key]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="write a Fig. 12-style figure of both scans here")
    args = parser.parse_args()
    scans = {name: scan(name) for name in CASES}
    print("\ncase | verified | Theta_f* (deg) at f* | peak L (gf) at f | largest P_a (W) | unstable orbits at (Hz)")
    for name, rows in scans.items():
        ok = [r for r in rows if r["ok"]]
        f_star, theta_star = peak(rows, "theta_f")
        f_lift, lift_peak = peak(rows, "lift")
        unstable = ", ".join(f"{r['f']:g}" for r in ok if not r["stable"]) or "none"
        print(f"{name} | {len(ok)}/{len(rows)} | {theta_star:.2f} at {f_star:.2f} Hz | {lift_peak:.3f} at "
              f"{f_lift:.2f} Hz | {max(r['power'] for r in ok):.4f} | {unstable}")
    a, c = ({r["f"]: r for r in scans[name] if r["ok"]} for name in CASES)
    common = sorted(set(a) & set(c))
    print(f"\nC - A at the {len(common)} frequencies where both are verified:")
    for key, unit in (("theta_f", "deg"), ("lift", "gf"), ("power", "W")):
        diff = np.array([c[f][key] - a[f][key] for f in common])
        print(f"  {key:8s}: higher at {int(np.sum(diff > 0))}/{len(common)}, difference "
              f"{diff.min():+.4g} to {diff.max():+.4g} {unit}")
    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(3, 1, sharex=True, figsize=(6.5, 7.5))
        for name, rows in scans.items():
            ok = [r for r in rows if r["ok"]]
            for ax, key in zip(axes, ("theta_f", "lift", "power")):
                ax.plot([r["f"] for r in ok], [r[key] for r in ok], "o-", ms=3, label=name)
                unstable = [r for r in ok if not r["stable"]]
                ax.plot([r["f"] for r in unstable], [r[key] for r in unstable], "kx", ms=6)
        for ax, label in zip(axes, (r"$\Theta_f$ (deg)", r"$\bar L$ (gf)", r"$\bar P_a$ (W)")):
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        axes[0].legend(frameon=False)
        axes[0].set_title("verified orbits at fixed frequencies (x: unstable)")
        axes[-1].set_xlabel("drive frequency (Hz)")
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)
        print(f"figure: {args.out}")


if __name__ == "__main__":
    main()
