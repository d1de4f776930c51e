"""The bench sweeps over traced pieces (`bench_sweeps.Walker`), on synthetic branches with known answers.

A branch point is a stand-in with a parameter, a stroke amplitude (also its x(0), so that
matching is by amplitude) and a stability flag. The landing march is a stand-in too: it
returns the stable orbit of a known response curve.
"""
from types import SimpleNamespace as N

import numpy as np
import pytest

from thorax_ocp.continuation.bench_sweeps import MIN_JUMP, Piece, Walker, hysteresis_bands, walk_amplitude

DEG = np.pi / 180


def point(lam, amp, stable=True, status="verified"):
    return N(parameter=float(lam), stable=stable,
             result=N(metrics={"stroke_amplitude": float(amp)}, orbit=N(Z=np.array([[amp], [0.0], [0.0], [0.0]])),
                      status=status))


def hysteresis_piece():
    """Upper stable 0 -> 2 (100 -> 80 deg), fold at 2, unstable back to 1 (80 -> 40), fold at 1,
    lower stable 1 -> 3 (40 -> 20)."""
    upper = [point(lam, (100 - 10 * lam) * DEG) for lam in np.linspace(0, 2, 21)]
    middle = [point(lam, (40 + 40 * (lam - 1)) * DEG, False) for lam in np.linspace(2, 1, 11)[1:-1]]
    lower = [point(lam, (50 - 10 * lam) * DEG) for lam in np.linspace(1, 3, 21)]
    return Piece(tuple(upper + middle + lower), folds={21: 2.0, 30: 1.0})


def upper_at(lam):
    return (100 - 10 * lam) * DEG


def lower_at(lam):
    return (50 - 10 * lam) * DEG


def landing(pt, lam):
    """Where a march from pt at lam settles: the other stable branch where this one has ended."""
    on_upper = pt.result.metrics["stroke_amplitude"] > 60 * DEG
    amp = lower_at(lam) if on_upper and lam > 2 else upper_at(lam) if not on_upper and lam < 1 else None
    return (point(lam, amp), 40, True) if amp is not None else (None, 0, False)


def no_extension(pt, sign):
    return None


def holes(walk, lo, hi):
    """Stretches of [lo, hi] that neither a stretch nor a micro-fold of the walk covers (wider than 1e-9)."""
    spans = sorted([(s.lower, s.upper) for s in walk.stretches] + [(m.lower, m.upper) for m in walk.micro_folds])
    out, reached = [], lo
    for a, b in spans:
        if a > reached + 1e-9:
            out.append((reached, a))
        reached = max(reached, b)
    return out + ([(reached, hi)] if reached < hi - 1e-9 else [])


def test_walks_up_and_down_jump_once_each_at_the_folds_and_give_the_band():
    pieces = [hysteresis_piece()]
    walker = Walker(pieces, 0.0, 3.0, no_extension, landing)
    up = walker.walk(1, 0, 0)
    assert up.gaps == [] and up.unstable == [] and up.micro_folds == []
    (jump,) = up.jumps
    assert jump.direction == "down" and jump.parameter == pytest.approx(2.0) and jump.sweep == "increasing"
    assert jump.from_amplitude == pytest.approx(80 * DEG) and jump.to_amplitude == pytest.approx(lower_at(jump.landing))
    assert up.stretches[-1].upper == pytest.approx(3.0)
    down = walker.walk(-1, 0, len(pieces[0].points) - 1)
    (back,) = down.jumps
    assert back.direction == "up" and back.parameter == pytest.approx(1.0) and back.sweep == "decreasing"
    assert down.stretches[-1].lower == pytest.approx(0.0) and down.gaps == []
    assert hysteresis_bands([up, down], pieces) == [[pytest.approx(1.0), pytest.approx(2.0)]]
    assert holes(up, 0.0, 3.0) == [] and holes(down, 0.0, 3.0) == []     # the landing branch back to the fold


def test_a_micro_fold_is_passed_without_a_jump_or_a_march():
    """An S of the branch within MIN_JUMP of stroke amplitude: the walk goes on past it."""
    first = [point(lam, (60 + lam) * DEG) for lam in np.linspace(0, 1, 11)]
    back = [point(1.0 - 0.002 * i, (61.1 + 0.1 * i) * DEG, False) for i in range(1, 4)]
    on = [point(lam, (62 + lam - 1) * DEG) for lam in np.linspace(1.01, 2, 12)]

    def no_march(pt, lam):
        raise AssertionError("a micro-fold needs no march")

    walker = Walker([Piece(tuple(first + back + on))], 0.0, 2.0, no_extension, no_march)
    up = walker.walk(1, 0, 0)
    assert up.jumps == [] and up.gaps == []
    (micro,) = up.micro_folds
    assert micro.reason == "micro_fold" and micro.amplitude_span < MIN_JUMP
    assert up.stretches[-1].upper == pytest.approx(2.0) and holes(up, 0.0, 2.0) == []


def test_a_piece_that_ends_short_of_the_range_is_a_gap_when_it_cannot_be_extended():
    walker = Walker([Piece(tuple(point(lam, 50 * DEG) for lam in np.linspace(0, 1, 5)))], 0.0, 2.0,
                    no_extension, landing)
    up = walker.walk(1, 0, 0)
    (gap,) = up.gaps
    assert (gap.lower, gap.upper) == (pytest.approx(1.0), pytest.approx(2.0))


def test_a_piece_end_is_joined_to_the_piece_that_goes_on():
    """Two pieces of one branch, overlapping: the walk moves from the first onto the second."""
    a = Piece(tuple(point(lam, (50 + lam) * DEG) for lam in np.linspace(0, 1.2, 13)))
    b = Piece(tuple(point(lam, (50 + lam) * DEG) for lam in np.linspace(1.0, 2.0, 11)))
    walker = Walker([a, b], 0.0, 2.0, no_extension, landing)
    up = walker.walk(1, 0, 0)
    assert up.gaps == [] and [s.piece for s in up.stretches] == [0, 1]


def test_orbits_that_cvodes_finds_not_periodic_are_marched_across_not_walked():
    """A stretch of collocated orbits, 'stable' but missing x(0) by CVODES (a stiff lock the mesh does
    not resolve, 2 deg off): the walk does not report them; it marches from the last verified orbit
    to the true one and goes on along the piece traced from there."""
    def true(lam):
        return (50 + lam) * DEG

    off = Piece(tuple(point(lam, true(lam) + (2 * DEG if 1 < lam < 2 else 0),
                            status="not_periodic" if 1 < lam < 2 else "verified") for lam in np.linspace(0, 3, 31)))
    good = Piece(tuple(point(lam, true(lam)) for lam in np.linspace(1.0, 3.0, 21)))

    def march(pt, lam):
        return point(lam, true(lam)), 10, True

    up = Walker([off], 0.0, 3.0, lambda pt, sign: good, march).walk(1, 0, 0)
    assert up.gaps == [] and up.jumps == []
    covered = [(pt.parameter, s.piece) for s in up.stretches
               for pt in ([off, good][s.piece].points[min(s.first, s.last):max(s.first, s.last) + 1])]
    assert not [lam for lam, k in covered if k == 0 and 1 < lam < 2]
    assert up.stretches[-1].upper == pytest.approx(3.0)


def test_a_break_right_after_the_start_of_a_piece_is_marched_across():
    """Orbit by orbit, the next orbit was another one (a jump): the walk marches, it does not
    extend the piece again and again."""
    broken = Piece((point(2.0, 80 * DEG), point(2.1, lower_at(2.1))), breaks=frozenset({1}), method="orbit_by_orbit")
    lower = Piece(tuple(point(lam, lower_at(lam)) for lam in np.linspace(1.9, 3.0, 12)))

    def extend(pt, sign):
        raise AssertionError("nothing to extend")

    up = Walker([broken, lower], 0.0, 3.0, extend, landing).walk(1, 0, 0)
    (jump,) = up.jumps
    assert jump.direction == "down" and jump.parameter == pytest.approx(2.0) and up.gaps == []
    assert up.stretches[-1].upper == pytest.approx(3.0)


def test_the_band_spans_a_smaller_jump_of_the_increasing_walk_onto_a_middle_branch():
    """Upper 0 -> 1.5 (fold), a middle branch 1.3 -> 2 (fold), the lower one 1 (fold) -> 3: the walk
    up drops twice (at 1.5 by 13 deg, at 2 by 40 deg), the walk down rises at 1; the two walks are
    on different orbits from 1 to 2, and that is the band."""
    def upper(lam):
        return (100 - 10 * lam) * DEG

    def middle(lam):
        return (78 - 4 * lam) * DEG

    def lower(lam):
        return (50 - 10 * lam) * DEG

    top = [point(lam, upper(lam)) for lam in np.linspace(0, 1.5, 16)] + \
        [point(lam, (85 - 30 * (1.5 - lam)) * DEG, False) for lam in np.linspace(1.5, 1.3, 5)[1:]]
    mid = [point(lam, middle(lam)) for lam in np.linspace(1.3, 2, 15)] + \
        [point(lam, (70 - 60 * (2 - lam)) * DEG, False) for lam in np.linspace(2, 1.8, 5)[1:]]
    low = [point(lam, (40 + 30 * (lam - 1)) * DEG, False) for lam in np.linspace(1.2, 1, 5)[:-1]] + \
        [point(lam, lower(lam)) for lam in np.linspace(1, 3, 21)]
    pieces = [Piece(tuple(top), folds={16: 1.5}), Piece(tuple(mid), folds={15: 2.0}), Piece(tuple(low), folds={4: 1.0})]

    def land(pt, lam):
        amp = pt.result.metrics["stroke_amplitude"]
        to = middle if amp > 80 * DEG and lam > 1.5 else lower if 60 * DEG < amp <= 80 * DEG and lam > 2 \
            else upper if amp < 50 * DEG and lam < 1 else None
        return (point(lam, to(lam)), 30, True) if to else (None, 0, False)

    walker = Walker(pieces, 0.0, 3.0, no_extension, land)
    up = walker.walk(1, 0, 0)
    down = walker.walk(-1, 2, len(low) - 1)
    assert [(j.direction, round(j.parameter, 6)) for j in up.jumps] == [("down", 1.5), ("down", 2.0)]
    assert [(j.direction, round(j.parameter, 6)) for j in down.jumps] == [("up", 1.0)]
    assert up.gaps == [] and down.gaps == []
    assert hysteresis_bands([up, down], pieces) == [[pytest.approx(1.0), pytest.approx(2.0)]]



def test_a_landing_at_a_fold_point_goes_on_along_the_stable_strand():
    """A walk down lands on a piece at its fold point, whose neighbours are both below it (the
    stable strand and the unstable one back, next in index): it goes on down the stable strand."""
    strand = [point(lam, (50 + 10 * lam) * DEG) for lam in np.linspace(0, 1, 11)]
    tip = [point(lam, (60 - 20 * (1 - lam)) * DEG, False) for lam in np.linspace(1, 0.5, 6)[1:]]
    first = [point(lam, (20 + lam) * DEG) for lam in np.linspace(2, 1, 11)] + \
        [point(lam, (21 + 5 * (lam - 1)) * DEG, False) for lam in (1.1, 1.2)]
    pieces = [Piece(tuple(first), folds={11: 1.0}), Piece(tuple(strand + tip), folds={11: 1.0})]

    def land(pt, lam):
        return point(lam, (50 + 10 * lam) * DEG), 20, True

    walk = Walker(pieces, 0.0, 2.0, no_extension, land).walk(-1, 0, 0)
    assert walk.gaps == [] and [j.direction for j in walk.jumps] == ["up"]
    assert walk.stretches[-1].lower == pytest.approx(0.0) and walk.stretches[-1].piece == 1


def test_a_walk_against_an_orbit_by_orbit_piece_does_not_take_a_step_that_crossed_orbits():
    """Traced up orbit by orbit, the lower orbit (10 deg) ends at 1.1 and the next one (at 1.2) is the
    upper one (11 deg), which exists from 0.5 on: a bench sweep down stays on it to 0.5. The walk
    down asks `reverse` about the steps it takes against the tracing, marches across the one that
    does not lead back, and goes on along the upper orbits (a piece traced from the landing)."""
    def lower(lam):
        return (10 + 0.2 * lam) * DEG

    def upper(lam):
        return (11 - 0.1 * lam) * DEG

    traced = Piece(tuple(point(lam, lower(lam) if lam < 1.1 else upper(lam)) for lam in np.linspace(0, 2, 11)),
                   method="orbit_by_orbit")
    asked = []

    def reverse(points, a, b):
        asked.append((points[a].parameter, points[b].parameter))
        return not (points[b].parameter < 1.1 <= points[a].parameter)

    def land(pt, lam):
        on_upper = pt.result.metrics["stroke_amplitude"] > 10.7 * DEG
        return point(lam, upper(lam) if on_upper and lam >= 0.5 else lower(lam)), 20, True

    def extend(pt, sign):       # the upper orbits, traced down from the landing to where they end
        return Piece(tuple(point(lam, upper(lam)) for lam in np.linspace(pt.parameter, 0.5, 8)),
                     method="orbit_by_orbit")

    walker = Walker([traced], 0.0, 2.0, extend, land, reverse=reverse)
    up = walker.walk(1, 0, 0)
    assert asked == [] and up.stretches[-1].upper == pytest.approx(2.0)
    down = walker.walk(-1, 0, 10)
    assert (pytest.approx(1.2), pytest.approx(1.0)) in asked and down.gaps == [] and down.jumps == []
    reads = [(lam, np.degrees(w)) for lam in (0.6, 0.8, 1.0)
             for w in [walk_amplitude(down, walker.pieces, lam)]]
    assert all(abs(amp - np.degrees(upper(lam))) < 0.05 for lam, amp in reads), reads


def test_a_landing_that_matches_an_orbit_by_orbit_piece_in_amplitude_alone_is_confirmed_there():
    """Between two orbits of an orbit-by-orbit piece far apart, x(0) is no linear read (the lock's
    ringing): a landing that matches in stroke amplitude is confirmed by `confirm`, and the walk goes
    on along the piece instead of tracing a new one."""
    def ringing(lam, amp):
        pt = point(lam, amp)
        pt.result.orbit.Z[1, 0] = np.sin(40 * lam)
        return pt

    lower = Piece(tuple([point(lam, (40 + 40 * (lam - 1)) * DEG, False) for lam in (1.4, 1.3, 1.2, 1.1)]
                        + [point(lam, lower_at(lam)) for lam in np.linspace(1.0, 3.0, 21)]), folds={4: 1.0})
    upper = Piece(tuple(ringing(lam, upper_at(lam)) for lam in np.linspace(0.0, 2.0, 5)), method="orbit_by_orbit")
    confirmed = []

    def confirm(pt, target):
        confirmed.append(target.parameter)
        return abs(pt.result.metrics["stroke_amplitude"] - upper_at(pt.parameter)) < 1e-9

    def extend(pt, sign):
        raise AssertionError("the upper orbits are traced")

    down = Walker([upper, lower], 0.0, 3.0, extend, landing, confirm=confirm).walk(-1, 1, 24)
    assert down.gaps == [] and [j.direction for j in down.jumps] == ["up"] and confirmed
    assert down.stretches[-1].piece == 0 and down.stretches[-1].lower == pytest.approx(0.0)


def test_a_slow_landing_march_is_no_unstable_stretch_where_the_landing_orbits_reach_back():
    """A stable stretch ends at a loss of stability at 1; the march from its last orbit settles only
    from 1.05 on (slow, a multiplier near 1), on another orbit that is stable back to 0.9: the
    walk goes on from 1 along that orbit and reports no stretch without a stable orbit."""
    first = Piece(tuple(point(lam, (50 + lam) * DEG, stable=lam <= 1) for lam in np.linspace(0, 1.5, 16)),
                  changes={11: 1.0})
    other = Piece(tuple(point(lam, (52 + lam) * DEG) for lam in np.linspace(0.9, 2, 12)))

    def slow(pt, lam):
        return (point(lam, (52 + lam) * DEG), 200, True) if lam >= 1.05 else (None, 200, False)

    up = Walker([first, other], 0.0, 2.0, no_extension, slow).walk(1, 0, 0)
    assert up.gaps == [] and up.jumps == [] and up.unstable == []
    assert up.stretches[-1].piece == 1 and up.stretches[-1].lower == pytest.approx(1.0)
    assert holes(up, 0.0, 2.0) == []
