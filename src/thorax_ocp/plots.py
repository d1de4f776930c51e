"""Figures in the paper's style.

`time_history` draws one steady-state cycle like the paper's Fig. 2: flap
angle theta_f, rotation theta_r and excitation theta_e (deg) against t/T,
with the lift below.
"""
from __future__ import annotations

import io as _io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .metrics import GRAM_FORCE  # noqa: E402

DEG = 180 / np.pi


def time_history(samples: dict, title: str = "") -> bytes:
    """PNG bytes of a Fig. 2-style time history of one cycle."""
    t = np.asarray(samples["t"])
    s = t / t[-1] if t[-1] > 0 else t
    fig, (ax, ax_l) = plt.subplots(2, 1, figsize=(7.0, 5.2), sharex=True,
                                   gridspec_kw={"height_ratios": [2, 1]})
    ax.plot(s, np.asarray(samples["theta_f"]) * DEG, color="C0", lw=1.8, label=r"$\theta_f$")
    ax.plot(s, np.asarray(samples["theta_r"]) * DEG, color="C3", lw=1.8, label=r"$\theta_r$")
    if "theta_e" in samples:
        ax.plot(s, np.asarray(samples["theta_e"]) * DEG, color="0.4", lw=1.2, ls="--", label=r"$\theta_e$")
    ax.axhline(0, color="0.8", lw=0.8)
    ax.set_ylabel("angle (deg)")
    ax.legend(loc="upper right", ncol=3, frameon=False)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax_l.plot(s, np.asarray(samples["lift_N"]) / GRAM_FORCE, color="C2", lw=1.5)
    ax_l.axhline(0, color="0.8", lw=0.8)
    ax_l.set_ylabel("lift (gf)")
    ax_l.set_xlabel("t / T")
    ax_l.set_xlim(0, 1)
    ax_l.grid(alpha=0.3)
    fig.tight_layout()
    buffer = _io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120)
    plt.close(fig)
    return buffer.getvalue()
