"""The bench sweeps of a frequency response: walks up and down the stable orbits of the traced branch.

A slow bench sweep steps the drive and lets the mechanism settle at each step. It
follows a stable periodic orbit until that orbit ends at a fold or loses
stability, and then jumps to wherever the motion settles. `Walker.walk` does the
same over the pieces of the branch that `sweep` traced, in increasing or in
decreasing parameter:

* along a piece, while the orbits are stable and the parameter moves the walk's way;
* at a fold, past an S-shaped micro-fold of the lock's ringing (the piece turns
  twice within MIN_JUMP of stroke amplitude and goes on stable: the smoothed form
  of a grazing bifurcation, where a contact appears or vanishes), as the motion does;
* at any other end of a stable stretch, physically: CVODES marches from the last
  stable orbit at PROBE of the range past it, and the orbit it settles on is the
  landing (a jump where the stroke amplitude changes by MIN_JUMP or more). Where no
  period-1 state is reached, the stretch is unstable and the march probes further on;
* the landing orbit is looked up on the traced pieces; where none holds it, or where
  a piece ends short of the range, a new piece is traced from it (`extend`).

A stretch the walk cannot cover is a gap; the sweep succeeds only without gaps.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np

MIN_JUMP = np.radians(5.0)      # default (study.min_jump_deg): a change of stroke amplitude at the end of a
                                # stable stretch smaller than this is a micro-fold, not a jump (the stop lock's
                                # grazing micro-folds of cases A and B: 0.3-3.1 deg; the jumps of hardening
                                # springs: tens of degrees)
MATCH_AMPLITUDE = np.radians(1.0)   # an orbit is on a traced piece within this of stroke amplitude
PROBE = 0.005                   # a landing is marched this fraction of the range past the stretch's end
MATCH_STATE = 5e-2              # ... and within this (scaled x(0), 2-norm; the shipped sweeps' periodicity
                                # tolerance)
BOW = 0.25                      # ... plus this share of the difference between the two orbits read between
BAND_READS = 5                  # points at which two walks are compared between two jumps (hysteresis_bands)
MICRO_FOLD_POINTS = 60          # points looked ahead along a piece for the far end of a micro-fold
MAX_MOVES = 400                 # moves of one walk at most (stretches, landings, extensions)
MAX_IDLE = 3                    # piece ends met in a row without getting further: a gap


@dataclass(frozen=True)
class Piece:
    """A traced stretch of the branch: points in order (`sweep.SweepPoint`), broken where the
    tracer stepped over a fold (`breaks`: i, with points i - 1 and i not connected)."""

    points: tuple
    breaks: frozenset = frozenset()
    method: str = "continuation"        # continuation | orbit_by_orbit
    status: str = "complete"
    message: str = ""
    folds: dict = field(default_factory=dict)      # index i -> parameter of the fold between i - 1 and i
    special: tuple = ()                            # sweep.SpecialSweepPoint, indices of this piece
    changes: dict = field(default_factory=dict)    # index i -> parameter of another special point (a change
                                                   # of stability) between i - 1 and i


@dataclass(frozen=True)
class Stretch:
    """Part of a walk along one piece: points first..last (indices of the piece)."""

    piece: int
    first: int
    last: int
    lower: float
    upper: float
    method: str


@dataclass(frozen=True)
class Jump:
    direction: str                  # up | down: to a larger or a smaller stroke amplitude
    parameter: float                # where the stable stretch ends (the fold)
    sweep: str                      # increasing | decreasing
    from_amplitude: float           # rad
    to_amplitude: float             # rad
    at: str = "fold"                # fold | loss_of_stability
    landing: float = np.nan         # parameter of the marched landing orbit
    cycles: int = 0                 # CVODES cycles of the landing march


@dataclass(frozen=True)
class Span:
    """A stretch of the parameter with what happens there (micro-fold, gap, unstable stretch)."""

    lower: float
    upper: float
    reason: str
    sweep: str
    amplitude_span: float = 0.0     # rad (micro-folds)


@dataclass
class Walk:
    sweep: str                      # increasing | decreasing
    stretches: list = field(default_factory=list)
    jumps: list = field(default_factory=list)
    micro_folds: list = field(default_factory=list)
    gaps: list = field(default_factory=list)
    unstable: list = field(default_factory=list)
    reached: float = np.nan         # how far it got


def amplitude(point) -> float:
    return float(point.result.metrics["stroke_amplitude"])


def state(point) -> np.ndarray:
    return point.result.orbit.Z[:, 0]


def holds(point) -> bool:
    """Whether a walk may stay on this orbit: stable, and not one that CVODES finds not periodic."""
    return point.stable and point.result.status in ("verified", "unverified")


def distance_between(z: np.ndarray, amp: float, a, b, lam: float, amplitude_tolerance: float = MATCH_AMPLITUDE,
                     bow: float = BOW) -> float | None:
    """How far (scaled x(0), 2-norm) an orbit (x(0) z, stroke amplitude amp) at parameter lam is from
    the linear read between sweep points a and b; None where it is not on the segment: beyond
    MATCH_STATE or amplitude_tolerance, each plus `bow` times the two points' own difference (the
    linear read between two orbits far apart is off by a share of their difference)."""
    w = (lam - a.parameter) / (b.parameter - a.parameter)
    za, zb = state(a), state(b)
    d = float(np.linalg.norm(z - ((1 - w) * za + w * zb)))
    if d < MATCH_STATE + bow * np.linalg.norm(zb - za) and \
            abs(amplitude_between(a, b, lam) - amp) < amplitude_tolerance + bow * abs(amplitude(b) - amplitude(a)):
        return d
    return None


def amplitude_between(a, b, lam: float) -> float:
    """The stroke amplitude at parameter lam read linearly between sweep points a and b."""
    w = (lam - a.parameter) / (b.parameter - a.parameter)
    return (1 - w) * amplitude(a) + w * amplitude(b)


class Walker:
    """Walks over `pieces` (a list, extended as the walks need) on the range [lo, hi].

    `extend(point, sign)`: a new Piece traced from a point toward the end of the range in the
    direction `sign` (None if it cannot start). `land(point, lam)`: (orbit point or None, cycles,
    periodic) of CVODES marched from the point's orbit at parameter lam. `check(point)`: the point
    verified by CVODES, for a point whose instability comes from the collocation's multipliers
    alone (checked before the walk marches away from it). `reverse(points, a, b)`: whether step a -> b
    = a - 1 of an orbit-by-orbit piece holds against the direction it was traced in (else it
    becomes a break: the walk marches across). `confirm(point, target)`: whether an orbit continued
    to the parameter of a point of an orbit-by-orbit piece is that point's orbit (where x(0) between
    two of its orbits, far apart, is no linear read: the lock's ringing)."""

    def __init__(self, pieces: list, lo: float, hi: float, extend: Callable, land: Callable,
                 min_jump: float = MIN_JUMP, check: Callable | None = None, reverse: Callable | None = None,
                 confirm: Callable | None = None):
        self.pieces, self.lo, self.hi = pieces, lo, hi
        self.extend, self.land, self.check, self.reverse, self.confirm = extend, land, check, reverse, confirm
        self._reversed: set = set()         # (piece, index) of steps checked by `reverse`
        self.min_jump = min_jump
        self.probe = PROBE * (hi - lo)

    def begin(self, sign: int, point) -> Walk:
        """The bench sweep from a point that is not a stable orbit (e.g. the state at rest) at one
        end of the range: marched there, then PROBE x 4 further in at a time until it settles on a
        stable period-1 orbit (the stretch before is unstable), then walked from there."""
        name = "increasing" if sign > 0 else "decreasing"
        out = Walk(name)
        end = self.hi if sign > 0 else self.lo
        lam = point.parameter
        while True:
            landed, _, periodic = self.land(point, lam)
            if landed is not None and landed.stable:
                break
            if sign * (lam - end) >= 0:
                why = "no stable period-1 orbit" if periodic else "no period-1 steady state within the march"
                out.unstable.append(self._gap(point.parameter, end, sign, why))
                out.reached = end
                return out
            lam = min(lam + 4 * self.probe, end) if sign > 0 else max(lam - 4 * self.probe, end)
        if lam != point.parameter:
            out.unstable.append(self._gap(point.parameter, lam, sign, "no period-1 steady state within the march"))
        found = self._go_on(out, landed, sign, end, "the branch could not be continued from its first orbit")
        return out if found is None else self.walk(sign, *found, out=out)

    def walk(self, sign: int, piece: int, index: int, out: Walk | None = None) -> Walk:
        """The bench sweep from point `index` of piece `piece`, in increasing (`sign` 1) or
        decreasing (-1) parameter, to the end of the range (continuing `out`, if given)."""
        name = "increasing" if sign > 0 else "decreasing"
        out = out or Walk(name)
        end = self.hi if sign > 0 else self.lo
        k, i = piece, index
        out.reached = self.pieces[k].points[i].parameter
        idle, resumed, entry, progress = 0, set(), None, None     # progress: the last piece end met
        for _ in range(MAX_MOVES):
            points = self.pieces[k].points
            s = self._orientation(k, i, sign)
            j = i
            while s and self._passes(k, j, j + s) and (points[j + s].parameter - points[j].parameter) * sign > 0 \
                    and self._stable(k, j + s):
                j += s
                points = self.pieces[k].points
            lam = points[j].parameter
            # from where the walk joined the piece (it can lie between two of its orbits)
            first = points[i].parameter if entry is None else min(points[i].parameter, entry, key=lambda v: -sign * v)
            if holds(points[i]) and sign * (lam - first) >= 0:
                a, b = sorted((first, lam))
                out.stretches.append(Stretch(k, i, j, a, b, self.pieces[k].method))
            entry = None
            out.reached = lam if sign * (lam - out.reached) > 0 else out.reached
            if abs(lam - end) <= 1e-9 * max(1.0, abs(end)) or sign * (lam - end) > 0:
                return out
            if not s:       # no way on along the piece but, maybe, across a step-over or a break
                s = next((t for t in (1, -1) if 0 <= i + t < len(points) and max(i, i + t) in self.pieces[k].breaks
                          and (points[i + t].parameter - lam) * sign > 0), 0)
            nxt = j + s if s else None
            if nxt is None or not 0 <= nxt < len(points):      # the piece ends here
                stuck = progress is not None and sign * (lam - progress) <= 0
                if stuck:       # the piece the walk went on along from here made no way: march across
                    found = self._landing(out, points[j], lam, sign, end, "fold")
                else:
                    found = self._go_on(out, points[j], sign, end, "the branch could not be continued from here",
                                        (k, j))
                if found is None:
                    return out
                idle = idle + 1 if stuck else 0
                progress = lam if not stuck else progress
                if idle > MAX_IDLE:
                    out.gaps.append(self._gap(lam, end, sign, "the branch could not be continued from here"))
                    return out
                (k, i), entry = found, lam
                continue
            broken = not self._connected(k, j, nxt)             # the tracer stepped over a fold here
            turned = broken or (points[nxt].parameter - lam) * sign <= 0 or max(j, nxt) in self.pieces[k].folds \
                or (self._connected(k, nxt, nxt + s) and (points[nxt + s].parameter - points[nxt].parameter) * sign <= 0)
            if turned and not broken and holds(points[j]):
                far = self._micro_fold(k, j, s, sign)
                if far is not None:
                    m, lower, upper, span = far
                    before = m - s          # from the point before on the strand that goes on: no hole
                    on_strand = self._connected(k, before - s, before) and sign * (
                        points[before].parameter - points[before - s].parameter) > 0
                    resume = before if before != j and on_strand and self._stable(k, before) else m
                    if (k, resume) not in resumed:      # else it goes round: march across instead
                        resumed.add((k, resume))
                        out.micro_folds.append(Span(lower, upper, "micro_fold", name, span))
                        i = resume
                        continue
            if turned:      # beyond the fold: the far one of the two points, or the located fold
                edge = lam if broken else max(lam, points[nxt].parameter) if sign > 0 else min(lam, points[nxt].parameter)
                located = None if broken else self.pieces[k].folds.get(max(j, nxt))
            else:           # stability is lost between j and nxt: where located, else at j
                edge, located = lam, self.pieces[k].changes.get(max(j, nxt))
            at_lam = located if located is not None else edge
            moved = self._landing(out, points[j], at_lam, sign, end, "fold" if turned else "loss_of_stability")
            if moved is None:
                return out
            (k, i), entry = moved, at_lam
        out.gaps.append(self._gap(out.reached, end, sign, f"the walk made {MAX_MOVES} moves without reaching the end"))
        return out

    # ------------------------------------------------------------------
    def _landing(self, out: Walk, point, at_lam: float, sign: int, end: float, kind: str):
        """March from `point` past at_lam; record the jump, micro-fold or unstable stretch; the
        position (piece, index) to go on from, or None (a gap, or the end of the range: done)."""
        lam = at_lam + sign * self.probe
        unstable_from = None
        while True:
            if sign * (lam - end) > 0:
                lam = end
            landed, cycles, periodic = self.land(point, lam)
            if landed is not None and landed.stable:
                break
            if unstable_from is None:
                unstable_from = at_lam
            if lam == end:
                why = "no stable period-1 orbit" if periodic else "no period-1 steady state within the march"
                out.unstable.append(self._gap(unstable_from, end, sign, why))
                out.reached = end
                return None
            lam += sign * self.probe * 4
        found = self._go_on(out, landed, sign, end, "the branch could not be continued from the landing orbit")
        if found is not None:       # the stable orbits of the landing piece back toward at_lam cover the way
            found = self._rewound(*found, sign, at_lam)
            resumed = self.pieces[found[0]].points[found[1]].parameter
            lam = resumed if sign * (lam - resumed) > 0 else lam
        if unstable_from is not None and sign * (lam - unstable_from) > 0:
            out.unstable.append(self._gap(unstable_from, lam, sign, "no period-1 steady state within the march"))
        a0, a1 = amplitude(point), amplitude(landed)
        if abs(a1 - a0) >= self.min_jump:
            out.jumps.append(Jump("up" if a1 > a0 else "down", float(at_lam), out.sweep, a0, a1,
                                  kind if unstable_from is None else "loss_of_stability", landed.parameter, cycles))
        else:
            a, b = sorted((point.parameter, lam))
            out.micro_folds.append(Span(a, b, "micro_fold" if kind == "fold" else kind, out.sweep, abs(a1 - a0)))
        return found

    def _go_on(self, out: Walk, point, sign: int, end: float, why: str, exclude=None) -> tuple[int, int] | None:
        """Where the walk goes on from `point`: a traced piece that holds it, else a new piece traced
        from it; None (a gap from there, `why`) if none can be traced."""
        found = self.find(point.parameter, point, sign, exclude)
        if found is None:
            new = self.extend(point, sign)
            if new is None or len(new.points) < 2:
                out.gaps.append(self._gap(point.parameter, end, sign, why))
                return None
            self.pieces.append(new)
            found = (len(self.pieces) - 1, 0)
        return found

    def _rewound(self, k: int, i: int, sign: int, back_to: float) -> tuple[int, int]:
        """Point i of piece k moved back along its stable stretch toward parameter back_to (not past
        it): the landing branch between the end of the last stretch and the landing is covered too."""
        s = self._orientation(k, i, sign)
        pts = self.pieces[k].points
        while s and self._passes(k, i, i - s) and (pts[i].parameter - pts[i - s].parameter) * sign > 0 \
                and sign * (pts[i - s].parameter - back_to) >= 0 and self._stable(k, i - s):
            i -= s
            pts = self.pieces[k].points
        return k, i

    def find(self, lam: float, point, sign: int, exclude=None) -> tuple[int, int] | None:
        """The position (piece, index) of a traced stable orbit at parameter lam matching `point`
        (MATCH_STATE, MATCH_AMPLITUDE), from which the piece goes on in the direction `sign`. On an
        orbit-by-orbit piece, an orbit that matches in stroke amplitude alone is `confirm`ed at the
        nearer of the two orbits (the closest such pair only)."""
        z, amp = state(point), amplitude(point)
        best, unsure = None, None
        for k, piece in enumerate(self.pieces):
            pts = piece.points
            for a in range(len(pts) - 1):
                b = a + 1
                la, lb = pts[a].parameter, pts[b].parameter
                if not self._connected(k, a, b) or not (holds(pts[a]) and holds(pts[b])) or la == lb:
                    continue
                if not min(la, lb) <= lam <= max(la, lb) or exclude in ((k, a), (k, b)):
                    continue
                ahead = lb if (lb - la) * sign > 0 else la
                if sign * (ahead - lam) <= 1e-12 * max(1.0, abs(lam)):
                    continue            # the pair ends here: nothing to go on along
                d = distance_between(z, amp, pts[a], pts[b], lam)
                behind = a if (lb - la) * sign > 0 else b
                if d is not None and (best is None or d < best[0]):
                    best = (d, k, behind)
                if d is None and piece.method == "orbit_by_orbit":
                    off = abs(amplitude_between(pts[a], pts[b], lam) - amp)
                    if off < MATCH_AMPLITUDE + BOW * abs(amplitude(pts[b]) - amplitude(pts[a])) \
                            and (unsure is None or off < unsure[0]):
                        unsure = (off, k, behind, a if abs(la - lam) <= abs(lb - lam) else b)
        if best is None and unsure is not None and self.confirm is not None:
            _, k, behind, near = unsure
            if self.confirm(point, self.pieces[k].points[near]):
                return k, behind
        return None if best is None else best[1:]

    def _micro_fold(self, k: int, j: int, s: int, sign: int):
        """Where the piece, turned back at the fold after point j, turns again and goes on stable
        past it within min_jump of stroke amplitude: (index, lower, upper, amplitude span) or None;
        lower and upper: the parameters the S spans, from the last stable point before it to the
        first after."""
        pts = self.pieces[k].points
        a0, lam0 = amplitude(pts[j]), pts[j].parameter
        lams, amps = [lam0], [a0]
        m = j
        for _ in range(MICRO_FOLD_POINTS):
            if not self._connected(k, m, m + s):
                return None
            m += s
            lams.append(pts[m].parameter)
            amps.append(amplitude(pts[m]))
            if abs(amps[-1] - a0) >= self.min_jump:
                return None
            nxt = m + s
            if sign * (pts[m].parameter - max(lams[:-1], key=lambda v: sign * v)) > 0 and holds(pts[m]) \
                    and self._connected(k, m, nxt) and (pts[nxt].parameter - pts[m].parameter) * sign > 0:
                return m, min(lams), max(lams), max(amps) - min(amps)
        return None

    def _stable(self, k: int, i: int) -> bool:
        """Whether point i of piece k is stable, by CVODES where the collocation says it is not; never
        an orbit that CVODES does not confirm periodic (`not_periodic`: the walk marches from the last
        one it does)."""
        pt = self.pieces[k].points[i]
        if pt.stable or self.check is None or pt.result.status != "unverified":
            return holds(pt)
        checked = self.check(pt)
        points = list(self.pieces[k].points)
        points[i] = checked
        self.pieces[k] = replace(self.pieces[k], points=tuple(points))
        return holds(checked)

    def _orientation(self, k: int, i: int, sign: int) -> int:
        """The index direction (+1, -1) along piece k from point i in which the parameter moves the
        walk's way, to a stable point if one does (at a fold both neighbours can; 0: neither)."""
        pts = self.pieces[k].points
        ways = [s for s in (1, -1)
                if self._connected(k, i, i + s) and (pts[i + s].parameter - pts[i].parameter) * sign > 0]
        return next((s for s in ways if holds(pts[i + s])), ways[0] if ways else 0)

    def _passes(self, k: int, a: int, b: int) -> bool:
        """Whether the walk may step from point a to point b of piece k: connected and, against the
        direction an orbit-by-orbit piece was traced in, confirmed by `reverse` (once; a step it
        does not confirm becomes a break)."""
        piece = self.pieces[k]
        if not self._connected(k, a, b):
            return False
        if b > a or piece.method != "orbit_by_orbit" or self.reverse is None or (k, a) in self._reversed:
            return True
        self._reversed.add((k, a))
        if self.reverse(piece.points, a, b):
            return True
        self.pieces[k] = replace(piece, breaks=piece.breaks | {a})
        return False

    def _connected(self, k: int, a: int, b: int) -> bool:
        n = len(self.pieces[k].points)
        return 0 <= a < n and 0 <= b < n and abs(a - b) == 1 and max(a, b) not in self.pieces[k].breaks

    def _gap(self, a: float, b: float, sign: int, reason: str) -> Span:
        lo, hi = sorted((a, b))
        return Span(float(lo), float(hi), reason, "increasing" if sign > 0 else "decreasing")


def walk_amplitude(walk: Walk, pieces, lam: float) -> float:
    """The stroke amplitude of the walk's orbit at parameter lam (linear between the orbits of the
    stretch that holds it; NaN where none does: a micro-fold, an unstable stretch, a gap)."""
    for st in reversed(walk.stretches):
        if st.lower <= lam <= st.upper and st.first != st.last:
            pts = pieces[st.piece].points[min(st.first, st.last):max(st.first, st.last) + 1]
            lams, amps = zip(*sorted((pt.parameter, amplitude(pt)) for pt in pts))
            return float(np.interp(lam, lams, amps))
    return np.nan


def hysteresis_bands(walks, pieces, min_jump: float = MIN_JUMP) -> list[list[float]]:
    """[low, high] of each hysteresis band: a stretch between two jumps where the increasing and
    the decreasing walk are on different orbits (their stroke amplitudes min_jump / 2 or more apart),
    as a bench sweep up and down shows. Between two jumps the walks are read at BAND_READS points."""
    by_name = {w.sweep: w for w in walks}
    if set(by_name) != {"increasing", "decreasing"}:
        return []
    up, down = by_name["increasing"], by_name["decreasing"]
    cuts = sorted({float(j.parameter) for w in walks for j in w.jumps})
    bands: list[list[float]] = []
    for a, b in zip(cuts[:-1], cuts[1:]):
        reads = [(walk_amplitude(up, pieces, lam), walk_amplitude(down, pieces, lam))
                 for lam in np.linspace(a, b, BAND_READS + 2)[1:-1]]
        apart = [abs(u - d) >= min_jump / 2 for u, d in reads if np.isfinite(u) and np.isfinite(d)]
        if apart and all(apart):
            if bands and bands[-1][1] == a:
                bands[-1][1] = b
            else:
                bands.append([a, b])
    return bands


__all__ = ["Walker", "Walk", "Piece", "Stretch", "Jump", "Span", "hysteresis_bands", "MIN_JUMP", "MATCH_STATE",
           "MATCH_AMPLITUDE"]
