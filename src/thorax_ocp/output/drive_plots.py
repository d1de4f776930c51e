"""The drive's figure: the crank-rocker drawn at the top, the middle and the bottom of its swing (the
left linkage its mirror image), and theta_e over one crank turn beside the cosine of the same amplitude,
with the harmonics (docs/model.md §11); for a tuned mechanism also its orbit's crank torque and motor
current over the cycle (§12)."""
from __future__ import annotations

import numpy as np

from thorax_ocp.model import four_bar
from thorax_ocp.output.plots import _png, drive_panel, plt

DEG = 180 / np.pi


def _positions(links: tuple, theta_2: float) -> np.ndarray:
    """Pivot O2, crank pin A, rocker pin B and pivot O4 (x, y rows) at crank angle theta_2."""
    d, a, _, c = links
    theta_4 = float(four_bar.rocker_angle(links, theta_2))
    return np.array([[0.0, 0.0], [a * np.cos(theta_2), a * np.sin(theta_2)],
                     [d + c * np.cos(theta_4), c * np.sin(theta_4)], [d, 0.0]])


def drive_figure(analysis: four_bar.DriveAnalysis, title: str = "", samples: dict | None = None) -> bytes:
    """PNG bytes of the linkage in three positions and theta_e; with an orbit's `samples` (t,
    crank_torque_N_m and motor_current_A) also the crank torque and current over its cycle."""
    links = tuple(analysis.links[k] for k in four_bar.LINKS)
    t = {k: float(v) for k, v in four_bar.toggles(links).items()}
    torque = samples is not None and "crank_torque_N_m" in samples
    fig, axes = plt.subplots(3 if torque else 2, 1, figsize=(9, 10 if torque else 7.5),
                             gridspec_kw={"height_ratios": [1, 1.3, 1] if torque else [1, 1.3]})
    ax_l, ax_t = axes[:2]
    moments = (("top", t["crank_top"]), ("middle", t["crank_top"] + np.pi / 2),
               ("bottom", t["crank_bottom"]))
    for (label, theta_2), colour in zip(moments, ("C0", "C1", "C2")):
        right = _positions(links, theta_2) * 1e3            # mm; the left linkage is its mirror image
        ax_l.plot(right[:, 0], right[:, 1], "-o", color=colour, ms=3, lw=1.5, label=label)
        ax_l.plot(-right[:, 0], right[:, 1], "-o", color=colour, ms=3, lw=1.0, alpha=0.6)
    ax_l.plot([0, links[0] * 1e3], [0, 0], "k-", lw=3, alpha=0.3)
    ax_l.plot([0, -links[0] * 1e3], [0, 0], "k-", lw=3, alpha=0.3)
    ax_l.set_aspect("equal")
    ax_l.set_xlabel("x (mm)")
    ax_l.set_ylabel("y (mm)")
    ax_l.legend(title="swing", fontsize=8, loc="upper center", ncol=3)
    ax_l.set_ylim(-2.5 * links[1] * 1e3, 2.5 * links[3] * 1e3 + 4 * links[1] * 1e3)
    ax_l.set_title("right linkage and its mirror (left) on one crank", fontsize=9)
    tau = np.linspace(0, 2 * np.pi, 361)
    theta = np.array(four_bar.excitation(links, tau)).ravel() * DEG
    ax_t.plot(tau / (2 * np.pi), theta, "k-", lw=1.6, label=r"$\theta_e$, right")
    ax_t.plot(tau / (2 * np.pi), np.array(four_bar.excitation(links, -tau)).ravel() * DEG, "k--", lw=1.0,
              label=r"$\theta_e$, left (mirrored)")
    ax_t.plot(tau / (2 * np.pi), analysis.amplitude_deg * np.cos(tau), color="0.6", lw=1.0,
              label=rf"$\Theta_e \cos\omega_e t$, $\Theta_e$ = {analysis.amplitude_deg:.2f}°")
    ax_t.set_xlabel("t/T")
    ax_t.set_ylabel(r"$\theta_e$ (deg)")
    ax_t.legend(fontsize=8, loc="upper center")
    h = analysis.harmonics
    ax_t.set_title("harmonics (deg): " + ", ".join(f"{x['amplitude_deg']:.3g}" for x in h)
                   + f"; time ratio {analysis.time_ratio:.3f}", fontsize=9)
    if torque:
        time = np.asarray(samples["t"])
        drive_panel(axes[2], time / time[-1], samples)
        axes[2].set_xlabel("t/T")
        axes[2].set_xlim(0, 1)
        axes[2].set_title("the tuned orbit's crank torque (both sides) and motor current", fontsize=9)
    if title:
        fig.suptitle(title)
    return _png(fig, rect=(0, 0, 1, 0.95 if title else 1))
