"""Figures in the paper's style.

- `time_history` draws one steady-state cycle like the paper's Fig. 2: flap
  angle theta_f, rotation theta_r and excitation theta_e (deg) against t/T,
  with the lift below, and under a four-bar drive the crank torque and the
  motor current.
- `frequency_response` draws sweeps like the paper's Fig. 12: stroke
  amplitude, mean lift and aero power against the swept parameter, solid
  where the orbit is stable and dashed where it is not (dots where orbits were
  solved one by one), physical special points marked plainly, the lock's
  micro-folds as small light dots and points CVODES does not confirm as small
  grey crosses (`output.sweep_summary` tells them apart), the bench sweeps'
  jumps as arrows and their hysteresis bands shaded, stretches without a stable
  period-1 orbit as bars along the axis; several result documents overlay in
  one figure, or in columns side by side.
- `fit_response` draws a fit like Fig. 12: the measurements with their error
  bars, and the frequency responses at the initial and the fitted parameters.
- `tolerance_bands` draws a co-design's tolerance study as a tornado chart: each
  part's change of every requirement's metric at the edges of its band, beside
  the limit and the scatter's spread.
- `ensemble_figures` draws an ensemble: histograms of its metrics with the
  requirements' limits, a scatter matrix of its most influential parameters
  (samples that meet the requirements apart from those that do not), and for
  a 2-D grid a heat map of the main metric with the requirement's contour.
"""
from __future__ import annotations

import io as _io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from thorax_ocp.model.metrics import GRAM_FORCE, REQUIREMENTS  # noqa: E402
from thorax_ocp.output.sweep_summary import KIND_NAMES, classify, min_jump_of  # noqa: E402

DEG = 180 / np.pi


def drive_panel(ax, s: np.ndarray, samples: dict) -> None:
    """The crank torque over the cycle (t/T = s) and, with a drive train, the motor current beside it."""
    ax.plot(s, np.asarray(samples["crank_torque_N_m"]) * 1e3, color="C4", lw=1.5)
    ax.axhline(0, color="0.8", lw=0.8)
    ax.set_ylabel(r"crank $T_s$ (mN m)", color="C4")
    ax.grid(alpha=0.3)
    if "motor_current_A" in samples:
        ax_i = ax.twinx()
        ax_i.plot(s, np.asarray(samples["motor_current_A"]), color="C1", lw=1.2, ls="--")
        ax_i.set_ylabel("motor current (A)", color="C1")


def time_history(samples: dict, title: str = "") -> bytes:
    """PNG bytes of a Fig. 2-style time history of one cycle."""
    t = np.asarray(samples["t"])
    s = t / t[-1] if t[-1] > 0 else t
    drive = "crank_torque_N_m" in samples            # a four-bar drive: the crank torque (and motor current) below
    fig, axes = plt.subplots(3 if drive else 2, 1, figsize=(7.0, 7.2 if drive else 5.2), sharex=True,
                             gridspec_kw={"height_ratios": [2, 1, 1] if drive else [2, 1]})
    ax, ax_l = axes[:2]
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
    ax_l.grid(alpha=0.3)
    if drive:
        drive_panel(axes[2], s, samples)
    axes[-1].set_xlabel("t / T")
    axes[-1].set_xlim(0, 1)
    return _png(fig)


#: rows of the frequency-response figure: (metric key of a result file, axis label)
RESPONSE_ROWS = (("stroke_amplitude_deg", r"$\Theta_f$ (deg)"), ("mean_lift_gf", r"$\bar L$ (gf)"),
                 ("aero_power_W", r"$\bar P_a$ (W)"))
SPECIAL_MARKERS = {kind: (marker, KIND_NAMES[kind]) for kind, marker in
                   (("fold", "o"), ("period_doubling", "s"), ("neimark_sacker", "D"), ("branch_point", "^"))}


def _runs(values: np.ndarray, cuts=()) -> list[slice]:
    """Maximal runs of equal values, each extended by one point so that the segments join, and
    cut before each index of `cuts` (a new piece: not joined)."""
    edges = sorted({0, values.size, *[i for i in range(1, values.size) if values[i] != values[i - 1]], *cuts})
    return [slice(a, b if b in cuts else min(b + 1, values.size)) for a, b in zip(edges[:-1], edges[1:])]


def frequency_response(documents: list[dict], title: str = "", columns: int = 1) -> bytes:
    """PNG bytes of a Fig. 12-style response of one or more sweep result documents; with `columns`,
    the documents in order fill that many columns of equal share (each overlaid within its column,
    the rows' scales shared across the columns)."""
    if columns < 1 or len(documents) % columns:
        raise ValueError(f"{len(documents)} result files do not fill {columns} columns evenly")
    fig, grid = plt.subplots(len(RESPONSE_ROWS), columns, figsize=(7.0 * (1 + 0.85 * (columns - 1)), 8.0),
                             sharex="col", sharey="row", squeeze=False)
    share = len(documents) // columns
    for c in range(columns):
        _response_column(grid[:, c], documents[c * share:(c + 1) * share], title if columns == 1 else "")
    if columns > 1:
        fig.suptitle(title)
    return _png(fig)


def _response_column(axes, documents: list[dict], title: str) -> None:
    """One column of `frequency_response`: its rows of overlaid documents, with their legends."""
    seen_kinds = set()
    for n, doc in enumerate(documents):
        color = f"C{n}"
        orbits, sweep = doc["orbits"], doc["sweep"]
        features = classify(sweep, min_jump_of(doc))
        x = np.array([o["parameter"] for o in orbits])
        stable = np.array([bool(o["stable"]) for o in orbits])
        pieces = sweep.get("pieces", [])
        cuts = {pc["points"][0] for pc in pieces} | {sp["between_points"][1] for sp in sweep["special_points"]
                                                     if sp.get("stepped_over")}
        one_by_one = [pc["points"] for pc in pieces if pc["method"] == "orbit_by_orbit"]
        found = np.array([o["verification"]["status"] not in ("not_converged", "verification_failed")
                          for o in orbits])
        for ax, (key, label) in zip(axes, RESPONSE_ROWS):
            y = np.where(found, [o["metrics"][key] for o in orbits], np.nan)      # no orbit: a break
            for low, high in sweep.get("hysteresis_band") or []:
                ax.axvspan(low, high, color=color, alpha=0.08, lw=0)
            for k, run in enumerate(_runs(stable, cuts - {0})):
                ax.plot(x[run], y[run], color=color, lw=1.8, ls="-" if stable[run.start] else "--",
                        label=doc["name"] if k == 0 and ax is axes[0] else None)
            for first, last in one_by_one:
                ax.plot(x[first:last + 1], y[first:last + 1], ".", color=color, ms=3)
            if key == "stroke_amplitude_deg":
                for jump in sweep.get("jumps", []):
                    ax.annotate("", (jump["parameter"], jump["to_stroke_amplitude_deg"]),
                                (jump["parameter"], jump["from_stroke_amplitude_deg"]),
                                arrowprops={"arrowstyle": "->", "color": color, "lw": 1.0, "ls": ":"})
            for sp in features.physical:
                ax.plot(sp["parameter"], sp[key], SPECIAL_MARKERS[sp["kind"]][0], color=color, mfc="white",
                        mew=1.2, ms=6)
                seen_kinds.add(sp["kind"])
            for sp in features.micro_folds:
                ax.plot(sp["parameter"], sp[key], ".", color=color, alpha=0.35, ms=4)
                seen_kinds.add("micro_fold")
            for sp in features.unconfirmed:
                ax.plot(sp["parameter"], sp[key], "x", color="0.6", ms=3.5, mew=0.8)
                seen_kinds.add("unconfirmed")
            for stretch in sweep.get("unstable_stretches", []):      # no stable period-1 orbit: a bar below
                ax.axvspan(stretch["from"], stretch["to"], ymin=0.0, ymax=0.025, color=color, alpha=0.7, lw=0)
                seen_kinds.add("no_period_1")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    parameter = documents[0]["sweep"]["parameter"] if documents else ""
    axes[-1].set_xlabel("drive frequency (Hz)" if parameter == "frequency_hz" else parameter)
    handles = [plt.Line2D([], [], color="0.3", ls="-", label="stable"),
               plt.Line2D([], [], color="0.3", ls="--", label="unstable")]
    handles += [plt.Line2D([], [], color="0.3", ls="", marker=SPECIAL_MARKERS[k][0], mfc="white",
                           label=SPECIAL_MARKERS[k][1]) for k in SPECIAL_MARKERS if k in seen_kinds]
    if "no_period_1" in seen_kinds:
        handles.append(plt.Line2D([], [], color="0.3", lw=4, alpha=0.7, label="no stable period-1 orbit"))
    if "micro_fold" in seen_kinds:
        handles.append(plt.Line2D([], [], color="0.3", ls="", marker=".", alpha=0.35, ms=4,
                                  label="micro-fold (bench change below the jump threshold)"))
    if "unconfirmed" in seen_kinds:
        handles.append(plt.Line2D([], [], color="0.6", ls="", marker="x", ms=3.5, label="not confirmed by CVODES"))
    first = axes[0].legend(loc="upper left", frameon=False, fontsize=8)
    axes[0].add_artist(first)
    axes[1].legend(handles=handles, loc="upper left", frameon=False, fontsize=8)
    axes[0].set_title(title)


def fit_response(document: dict, responses: dict, title: str = "") -> bytes:
    """PNG bytes of a fit: one row per measured column, the data (circles: sweeps up, squares: down,
    bars: 1 sd) and the responses {label: arrays} of `fit_study.fit_responses` (solid stable, dashed
    unstable; grey the initial, blue the fitted)."""
    from thorax_ocp.problem.measurements import COLUMNS
    points = document["fit"]["points"]
    names = [name for name in COLUMNS if any(name in pt for pt in points)]
    fig, axes = plt.subplots(len(names), 1, figsize=(7.0, 2.6 * len(names) + 0.8), sharex=True, squeeze=False)
    styles = {"initial": ("0.6", "initial"), "fitted": ("C0", "fitted")}
    for ax, name in zip(axes[:, 0], names):
        for label, response in responses.items():
            color, text = styles[label]
            x, y, stable = response["frequency_hz"], response[name], response["stable"]
            for k, run in enumerate(_runs(stable, [i for i in range(1, x.size)
                                                   if response["piece"][i] != response["piece"][i - 1]])):
                ax.plot(x[run], y[run], color=color, lw=1.6, ls="-" if stable[run.start] else "--",
                        label=text if k == 0 else None)
        for direction, marker in (("up", "o"), ("down", "s")):
            rows = [pt for pt in points if name in pt and pt["direction"] == direction]
            if rows:
                ax.errorbar([pt["frequency_hz"] for pt in rows], [pt[name]["measured"] for pt in rows],
                            yerr=[pt[name]["sd"] for pt in rows], fmt=marker, color="k", ms=4, mfc="white",
                            capsize=2, lw=1.0, label="measured" + (" (sweep down)" if direction == "down" else ""))
        ax.set_ylabel(COLUMNS[name].label)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper left", frameon=False, fontsize=8)
    axes[-1, 0].set_xlabel("drive frequency (Hz)")
    axes[0, 0].set_title(title)
    return _png(fig)


def _png(fig, rect=(0, 0, 1, 1)) -> bytes:
    fig.tight_layout(rect=rect)
    buffer = _io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120)
    plt.close(fig)
    return buffer.getvalue()


def rotation_patterns(patterns: list[dict], title: str = "") -> bytes:
    """PNG bytes of a Fig. 8-style comparison of rotational patterns.

    Left: bars of C_L, L/D and flip phase phi_r per pattern; right: theta_r over one cycle.
    `patterns` are the `codesign.patterns` entries of a result document.
    """
    fig, (ax_bar, ax_t) = plt.subplots(1, 2, figsize=(11.0, 4.2), gridspec_kw={"width_ratios": [1.1, 1]})
    quantities = [("lift_coefficient", r"$C_L$", 1.0), ("lift_to_drag", r"$\bar L/\bar D$", 1.0),
                  ("flip_phase_deg", r"$\phi_r$ / 100°", 0.01)]
    width = 0.8 / max(len(patterns), 1)
    x = np.arange(len(quantities))
    for i, pat in enumerate(patterns):
        values = [pat[key] * factor for key, _, factor in quantities]
        bars = ax_bar.bar(x + (i - (len(patterns) - 1) / 2) * width, values, width, color=f"C{i}",
                          label=f"({i + 1}) {pat['pattern']}")
        for bar, (key, _, _) in zip(bars, quantities):
            ax_bar.annotate(f"{pat[key]:.2f}" if key != "flip_phase_deg" else f"{pat[key]:.0f}°",
                            (bar.get_x() + bar.get_width() / 2, bar.get_height()), ha="center", va="bottom",
                            fontsize=7)
        s = pat["samples"]
        ax_t.plot(s["t_over_T"], s["theta_r_deg"], color=f"C{i}", lw=1.6, label=f"({i + 1})")
    ax_bar.set_xticks(x, [label for _, label, _ in quantities])
    ax_bar.axhline(0, color="0.6", lw=0.8)
    ax_bar.legend(frameon=False, fontsize=8, loc="upper left")
    ax_t.set_xlabel("t / T")
    ax_t.set_ylabel(r"$\theta_r$ (deg)")
    ax_t.axhline(0, color="0.8", lw=0.8)
    ax_t.legend(frameon=False, fontsize=8)
    ax_t.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return _png(fig)


def tolerance_bands(block: dict, title: str = "") -> bytes:
    """PNG bytes of a tolerance study (`codesign.tolerances`) as a tornado chart: for each requirement, at
    its operating point with the least margin, each part's change of the metric at the edges of its band
    (linear in the sensitivities; +-1 % where no band holds), largest on top, the limit (dashed) and
    +-1 sd of the scatter (shaded)."""
    bands = block["bands_pct"]
    tightest: dict[str, dict] = {}
    for check in block["requirements"]:
        if check["margin"] < tightest.get(check["requirement"], {"margin": np.inf})["margin"]:
            tightest[check["requirement"]] = check
    parts = list(block["sensitivity_per_percent"])
    width = np.array([bands[p] if bands else 1.0 for p in parts])
    effects = {name: np.array([block["sensitivity_per_percent"][p][name][c["operating_point"]] for p in parts]) * width
               for name, c in tightest.items()}
    order = np.argsort([max(abs(e[j]) / max(abs(tightest[n]["margin"]), 1e-12) for n, e in effects.items())
                        for j in range(len(parts))])           # barh draws the first at the bottom
    fig, axes = plt.subplots(1, len(tightest), figsize=(max(7.0, 4.4 * len(tightest)), 2.0 + 0.45 * len(parts)),
                             squeeze=False)
    y = np.arange(len(parts))
    for ax, (name, check) in zip(axes[0], tightest.items()):
        effect = effects[name][order]
        ax.barh(y, effect, color="C0", label="part at +band")
        ax.barh(y, -effect, color="C0", alpha=0.45, label="part at -band")
        ax.axvspan(-check["scatter_sd"], check["scatter_sd"], color="0.85", zorder=0, label="scatter, 1 sd")
        metric, sense = REQUIREMENTS[name]
        ax.axvline(-check["margin"] if sense == ">=" else check["margin"], color="C3", ls="--", lw=1.5,
                   label="the limit")
        ax.axvline(0, color="0.4", lw=0.8)
        ax.set_yticks(y, [f"{parts[j]} ±{width[j]:.3g} %" for j in order], fontsize=8)
        ax.set_xlabel(f"change of {metric} at {check['operating_point']}")
        ax.set_title(f"{name} {check['limit']:g} (margin {check['margin']:.3g})", fontsize=9)
        ax.grid(alpha=0.3, axis="x")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, frameon=False, fontsize=8)
    achieved = block.get("achieved")
    fig.suptitle(f"{title}: yield {achieved['yield']:.3f} (95 % {achieved['yield_ci95'][0]:.3f}-"
                 f"{achieved['yield_ci95'][1]:.3f}, {achieved['samples']} samples)" if achieved else
                 f"{title}: no band holds the yield {block['target_yield']:g}", fontsize=10)
    return _png(fig, rect=(0, 0.1, 1, 1))      # room for the legend below


#: the metrics an ensemble's figures show first, per base study
ENSEMBLE_METRICS = {"orbit": ("mean_lift_gf", "aero_power_W", "stroke_amplitude_deg", "max_floquet_modulus"),
                    "sweep": ("peak_lift_gf", "peak_stroke_amplitude_deg", "peak_lift_frequency_hz",
                              "hysteresis_width"),
                    "codesign": ("cost", "point0.mean_lift_gf", "point0.aero_power_W", "point0.stroke_amplitude_deg")}


def ensemble_figures(document: dict, table, grid: tuple[int, ...] | None, title: str = "") -> dict[str, bytes]:
    """PNG bytes of an ensemble's figures: `histograms`, `scatter` and, for a 2-D grid, `map`."""
    block = document["ensemble"]
    base = document["problem"]["study"]["base"]["kind"]
    limits = {entry["metric"]: entry["limit"] for entry in block["requirements"].values() if "metric" in entry}
    shown = [m for m in dict.fromkeys([*limits, *ENSEMBLE_METRICS[base]]) if m in table.column_names][:4]
    ok = np.array(table.column("success").to_pylist(), dtype=bool)
    met = np.array(table.column("meets_requirements").to_pylist(), dtype=bool)
    figures = {"histograms": _histograms(table, shown, limits, ok, block, title)}
    dims = list(block["sensitivities"])
    main = shown[0]
    ranked = sorted(dims, key=lambda d: -abs(np.nan_to_num(block["sensitivities"][d].get(main, 0.0))))[:3]
    figures["scatter"] = _scatter_matrix(table, ranked, main, ok, met, title)
    if grid is not None and len(grid) == 2:
        figures["map"] = _heat_map(table, dims, grid, main, limits.get(main), title)
    return figures


def _histograms(table, shown, limits, ok, block, title) -> bytes:
    fig, axes = plt.subplots(1, len(shown), figsize=(3.2 * len(shown), 3.0), squeeze=False)
    for ax, name in zip(axes[0], shown):
        v = np.asarray(table.column(name).to_numpy(zero_copy_only=False), dtype=float)[ok]
        v = v[np.isfinite(v)]
        if v.size:
            ax.hist(v, bins=min(40, max(5, int(np.sqrt(v.size)))), color="C0", alpha=0.8)
        if name in limits:
            ax.axvline(limits[name], color="C3", ls="--", lw=1.5, label="requirement")
            ax.legend(frameon=False, fontsize=8)
        ax.set_xlabel(name)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("samples")
    fig.suptitle(f"{title}: yield {block['yield']:.3f} (95 % {block['yield_ci95'][0]:.3f}-"
                 f"{block['yield_ci95'][1]:.3f}), {block['succeeded']}/{block['samples']} solved")
    return _png(fig)


def _scatter_matrix(table, dims, main, ok, met, title) -> bytes:
    k = len(dims)
    fig, axes = plt.subplots(k, k, figsize=(2.6 * k + 0.6, 2.6 * k), squeeze=False)
    y = np.asarray(table.column(main).to_numpy(zero_copy_only=False), dtype=float)
    cols = {d: np.asarray(table.column(d).to_numpy(), dtype=float) for d in dims}
    for r, dr in enumerate(dims):
        for c, dc in enumerate(dims):
            ax = axes[r][c]
            if r == c:        # the metric against the parameter
                ax.scatter(cols[dc][ok], y[ok], s=3, c=np.where(met[ok], "C0", "C3"))
                ax.set_ylabel(main if c == 0 else "")
            elif r > c:
                ax.scatter(cols[dc][~met], cols[dr][~met], s=3, color="C3", label="misses")
                ax.scatter(cols[dc][met], cols[dr][met], s=3, color="C0", label="meets")
                ax.set_ylabel(dr if c == 0 else "")
            else:
                ax.axis("off")
                continue
            ax.set_xlabel(dc if r == k - 1 else "")
            ax.ticklabel_format(style="sci", scilimits=(-2, 3), useOffset=False)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
    fig.suptitle(f"{title}: most influential parameters on {main} (blue: meets the requirements)")
    return _png(fig)


def _heat_map(table, dims, grid, main, limit, title) -> bytes:
    x = np.asarray(table.column(dims[0]).to_numpy(), dtype=float).reshape(grid)
    y = np.asarray(table.column(dims[1]).to_numpy(), dtype=float).reshape(grid)
    z = np.asarray(table.column(main).to_numpy(zero_copy_only=False), dtype=float).reshape(grid)
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    mesh = ax.pcolormesh(x, y, z, shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=main)
    if limit is not None and np.isfinite(z).sum() > 3 and np.nanmin(z) < limit < np.nanmax(z):
        ax.contour(x, y, z, levels=[limit], colors="w", linewidths=1.5)
    best = np.unravel_index(np.nanargmax(np.where(np.isfinite(z), z, -np.inf)), grid)
    ax.plot(x[best], y[best], "r*", ms=12, label=f"best {main} {z[best]:.3g}")
    for axis, values in ((ax.set_xscale, x[:, 0]), (ax.set_yscale, y[0])):
        if np.all(values > 0) and values.size > 2 and np.allclose(np.diff(np.log(values)), np.diff(np.log(values))[0]):
            axis("log")
    ax.set_xlabel(dims[0])
    ax.set_ylabel(dims[1])
    ax.legend(loc="upper right", frameon=True, fontsize=8)
    ax.set_title(f"{title}: {main}" + ("" if limit is None else f" (white: {limit:g})"))
    return _png(fig)
