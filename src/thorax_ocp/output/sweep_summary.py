"""A sweep result read at a glance: which special points are physical and which are not.

A sweep document (`sweep` block of a result file) lists every special point the tracer met. Three
kinds are told apart here, for the CLI summary and for the Fig. 12-style figures:

- unconfirmed: points CVODES does not confirm, or that the tracer stepped over;
- micro-folds: folds a bench sweep would not see as a jump. A fold is one where it lies inside a
  span in which a bench sweep's stroke amplitude changes by less than `min_jump_deg`
  (`sweep.micro_folds`), or where it and the next or the previous fold along the branch bound an
  S-shape whose stroke amplitudes differ by less than `min_jump_deg` (the lock's small S-shapes).
  A fold where a bench sweep jumps is never one;
- physical: the rest (confirmed folds where the response jumps or turns by more, bifurcations).
"""
from __future__ import annotations

from dataclasses import dataclass

#: default of study.min_jump_deg: a smaller change of stroke amplitude is not a jump
MIN_JUMP_DEG = 5.0
#: kinds of special points, as the figures name them
KIND_NAMES = {"fold": "fold", "period_doubling": "period doubling", "neimark_sacker": "Neimark-Sacker",
              "branch_point": "branch point"}


@dataclass(frozen=True)
class SweepFeatures:
    """The special points of one sweep document, split by what a bench would see."""

    physical: tuple[dict, ...]
    """Special points confirmed by CVODES, outside the micro-fold spans."""
    micro_folds: tuple[dict, ...]
    """Folds a bench sweep does not see as a jump (in a micro-fold span, or a small S-shape)."""
    unconfirmed: tuple[dict, ...]
    """Special points CVODES does not confirm or that the tracer stepped over."""
    micro_spans: tuple[dict, ...]
    """The `sweep.micro_folds` entries: spans of change below the jump threshold."""


def min_jump_of(document: dict) -> float:
    """The jump threshold (deg) of a sweep result document: its problem's `study.min_jump_deg`."""
    return float(((document.get("problem") or {}).get("study") or {}).get("min_jump_deg", MIN_JUMP_DEG))


def _unconfirmed(point: dict) -> bool:
    return bool(point.get("stepped_over")) or point.get("confirmed_by_cvodes") is False


def _in_span(value: float, spans, slack: float) -> bool:
    return any(span["from"] - slack <= value <= span["to"] + slack for span in spans)


def classify(sweep: dict, min_jump_deg: float = MIN_JUMP_DEG) -> SweepFeatures:
    """Split `sweep["special_points"]` into physical points, micro-folds and unconfirmed points."""
    spans = tuple(sweep.get("micro_folds") or ())
    points = sweep.get("special_points") or []
    values = [p["parameter"] for p in points] + [v for s in spans for v in (s["from"], s["to"])]
    slack = 1e-9 * (max(values) - min(values)) if values else 0.0
    jumps = [j["parameter"] for j in sweep.get("jumps") or [] if j.get("at") == "fold"]
    confirmed = [p for p in points if not _unconfirmed(p)]
    folds = sorted((p for p in confirmed if p["kind"] == "fold"), key=lambda p: p["between_points"][0])
    small = set()
    for a, b in zip(folds, folds[1:]):                 # neighbours along the branch: an S-shape
        if abs(a["stroke_amplitude_deg"] - b["stroke_amplitude_deg"]) < min_jump_deg:
            small |= {id(a), id(b)}
    physical, micro = [], []
    for point in confirmed:
        at_jump = any(abs(point["parameter"] - j) <= slack for j in jumps)
        if point["kind"] == "fold" and not at_jump and (id(point) in small or
                                                         _in_span(point["parameter"], spans, slack)):
            micro.append(point)
        else:
            physical.append(point)
    return SweepFeatures(tuple(physical), tuple(micro), tuple(p for p in points if _unconfirmed(p)), spans)


#: at most this many physical special points get a line each; more get one line a kind
MAX_LISTED = 10


def _distinct(points) -> list[dict]:
    """Points sorted by parameter, those met twice (on two pieces of the branch) once."""
    seen, out = set(), []
    for point in sorted(points, key=lambda p: p["parameter"]):
        key = (point["kind"], f"{point['parameter']:.5g}", f"{point['stroke_amplitude_deg']:.2f}")
        if key not in seen:
            seen.add(key)
            out.append(point)
    return out


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" + ("" if n == 1 else "es" if noun.endswith("ch") else "s")


def _unit(sweep: dict) -> str:
    return " Hz" if sweep.get("parameter") == "frequency_hz" else ""


def _range(values, unit: str) -> str:
    low, high = min(values), max(values)
    return f"{low:.5g}{unit}" if low == high else f"{low:.5g}-{high:.5g}{unit}"


def summary_lines(sweep: dict, min_jump_deg: float = MIN_JUMP_DEG) -> list[str]:
    """Lines of a sweep's summary: the physical features first (jumps, bands, confirmed special points,
    gaps, stretches without a stable period-1 orbit, peaks), then one line for all micro-folds and one
    for all points CVODES did not confirm. The result file keeps the details."""
    unit = _unit(sweep)
    features = classify(sweep, min_jump_deg)
    lines = []
    jumps, bands = sweep.get("jumps") or [], sweep.get("hysteresis_band") or []
    if not jumps and not bands:
        lines.append("no jumps, no hysteresis band")
    for jump in jumps:
        lines.append(f"jump {jump['direction']} at {jump['parameter']:.5g}{unit} when sweeping "
                     f"{'up' if jump['sweep'] == 'increasing' else 'down'} "
                     f"({jump['from_stroke_amplitude_deg']:.1f} -> {jump['to_stroke_amplitude_deg']:.1f} deg)")
    for low, high in bands:
        lines.append(f"hysteresis band {low:.5g}-{high:.5g}{unit}")
    physical = _distinct(features.physical)
    if len(physical) <= MAX_LISTED:
        for point in physical:
            lines.append(f"{KIND_NAMES.get(point['kind'], point['kind'])} at {point['parameter']:.5g}{unit}: "
                         f"stroke amplitude {point['stroke_amplitude_deg']:.2f} deg, "
                         f"mean lift {point['mean_lift_gf']:.3f} gf")
    else:                                                    # many: one line a kind
        for kind, name in KIND_NAMES.items():
            at = [f"{p['parameter']:.4g}" for p in physical if p["kind"] == kind]
            if at:
                lines.append(f"{_count(len(at), name)} at {', '.join(at)}{unit}")
    for gap in sweep.get("gaps") or []:
        lines.append(f"gap {gap['from']:.5g}-{gap['to']:.5g}{unit} sweeping "
                     f"{'up' if gap['sweep'] == 'increasing' else 'down'}: {gap['reason']}")
    stretches = sweep.get("unstable_stretches") or []
    if stretches:
        spans = ", ".join(f"{s['from']:.4g}-{s['to']:.4g}" for s in stretches if s["sweep"] == "increasing")
        lines.append(f"no stable period-1 orbit: {_count(len(stretches), 'stretch')} in the bench sweeps"
                     + (f" (sweeping up: {spans}{unit})" if spans else ""))
    for name, peak in (sweep.get("peaks") or {}).items():
        value, what = (peak["value_deg"], "deg") if "value_deg" in peak else (peak["value_gf"], "gf")
        lines.append(f"peak {name.replace('_', ' ')} {value:.3f} {what} at {peak['parameter']:.5g}{unit}")
    if features.micro_spans or features.micro_folds:
        ends = [v for s in features.micro_spans for v in (s["from"], s["to"])]
        ends += [p["parameter"] for p in features.micro_folds]
        largest = (f"no change above {max(s['span_deg'] for s in features.micro_spans):.2f} deg, "
                   if features.micro_spans else "")
        lines.append(f"micro-folds: {len(features.micro_spans)} in the bench sweeps, "
                     f"{_count(len(features.micro_folds), 'fold')} of the branch, across {_range(ends, unit)}; "
                     f"{largest}a jump needs {min_jump_deg:g} deg")
    if features.unconfirmed:
        stepped = sum(bool(p.get("stepped_over")) for p in features.unconfirmed)
        where = [p["parameter"] for p in features.unconfirmed]
        lines.append(f"not confirmed by CVODES: {_count(len(features.unconfirmed), 'special point')} "
                     f"{'at' if min(where) == max(where) else 'across'} {_range(where, unit)} ({stepped} stepped over)")
    return lines
