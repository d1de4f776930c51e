"""Event-aligned meshes: interval edges pinned to the lock's contact events (docs/model.md §2, §4).

The stiff lock makes the pitch motion a sequence of contacts (theta_r beyond
+-theta_r*, where the smoothed stop of docs/model.md §4 switches on); case A at
10 Hz has 14 per cycle, the wing ringing against the lock. On a fixed mesh
these events move across the nodes as a parameter changes, the discrete orbit
depends on the parameter in a rough, node-by-node way, and Newton's method on
the collocation equations has a basin of a few hundredths of a hertz.

Here the edge at each contact's entry and exit is an unknown phase e_i, held
by the event condition z_theta_r(e_i) = s_i theta_r*(p) (s_i = +-1: which
stop), and the intervals between consecutive events keep fixed fractions of
their segment. The orbit then moves smoothly with the parameters: on case A,
Newton from the 10 Hz orbit converges in 4-6 iterations at 10.05-10.3 Hz
(on the fixed mesh it diverges beyond 10.02 Hz). `newton.PeriodicNewton`
solves for the phases with the node states.

Events are found from the node states (no dense sampling): a contact is a run
of nodes beyond the stop; contacts shorter than MIN_CONTACT, or running over
tau = 0, are left to the mesh.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit.collocation import TWO_PI, Mesh

MIN_CONTACT = 0.005         # shortest contact (phase, rad) whose events are pinned
CONTACT_TOLERANCE = 1e-7    # rad beyond the stop that count as contact (a pinned node sits at 0)
MIN_SEGMENT_INTERVALS = 2   # intervals at least between consecutive pinned edges
MIN_SEGMENT_CHANGE = 0.5    # an event mesh is renewed once a segment has shrunk to this fraction of its
                            # length, or grown by its inverse
EDGE_MARGIN = 0.02          # phase (rad) from tau = 0 within which events are not pinned
PIN_RATE = 0.2              # events crossed at a scaled pitch rate |d theta_r / d tau| of at least this are
UNPIN_RATE = 0.1            # pinned, and kept while above this (a contact fading out, e.g. at a grazing,
                            # would make its pinned events' branch fold back)


def stop_angle(p: np.ndarray) -> float:
    """theta_r* = pi/2 - alpha* (rad)."""
    return float(np.pi / 2 - p[PARAM_LAYOUT.index("alpha_star")])


@dataclass(frozen=True)
class EventMesh:
    """Interval edges pinned to events: event i is the start of interval `edges[i]`, on the stop
    `signs[i]`; every other edge sits at a fixed fraction of its segment between events."""

    edges: np.ndarray           # (ne,) increasing interval indices
    signs: np.ndarray           # (ne,) +1 or -1
    rho_lo: np.ndarray          # (N,) fraction of interval k's start within its segment
    rho_hi: np.ndarray          # (N,) fraction of its end
    segment: np.ndarray         # (N,) segment of interval k (segment s lies between events s-1 and s)
    lengths: np.ndarray         # (ne+1,) segment lengths when the mesh was made

    @staticmethod
    def pinned(widths: np.ndarray, edges, phases, signs) -> tuple["EventMesh", np.ndarray]:
        """The event mesh whose events sit at `phases` on the given edges of the mesh `widths`
        (the other edges keep their phases); returns it and its widths."""
        N = widths.size
        at = np.concatenate([[0.0], np.cumsum(widths)])
        edges = np.asarray(edges, dtype=int)
        at[edges] = phases
        at[-1] = TWO_PI
        bounds = np.concatenate([[0], edges, [N]])
        segment = np.searchsorted(bounds, np.arange(N), side="right") - 1
        lo_phase, hi_phase = at[bounds[segment]], at[bounds[segment + 1]]
        length = hi_phase - lo_phase
        mesh = EventMesh(edges, np.asarray(signs, dtype=float), (at[:-1] - lo_phase) / length,
                         (at[1:] - lo_phase) / length, segment, np.diff(at[bounds]))
        return mesh, mesh.widths(np.asarray(phases, dtype=float))

    @property
    def count(self) -> int:
        return self.edges.size

    def lengths_at(self, phases: np.ndarray) -> np.ndarray:
        return np.diff(np.concatenate([[0.0], phases, [TWO_PI]]))

    def _bounds(self, phases: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        E = np.concatenate([[0.0], phases, [TWO_PI]])
        return E[self.segment], E[self.segment + 1]

    def widths(self, phases: np.ndarray) -> np.ndarray:
        lo, hi = self._bounds(phases)
        return (self.rho_hi - self.rho_lo) * (hi - lo)

    @cached_property
    def coupling(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per interval k: the events at its segment's ends (lo, hi; -1 where the end is tau = 0
        or 2 pi) and (dh_k/de_lo, dh_k/de_hi, dt_k/de_lo, dt_k/de_hi), t_k its start phase."""
        ne = self.count
        lo = self.segment - 1
        hi = np.where(self.segment < ne, self.segment, -1)
        fraction = self.rho_hi - self.rho_lo
        coef = np.stack([-fraction, fraction, 1 - self.rho_lo, self.rho_lo], axis=1)
        return lo.astype(np.int64), hi.astype(np.int64), np.ascontiguousarray(coef)

    def residuals(self, Z: np.ndarray, p: np.ndarray, degree: int) -> np.ndarray:
        """z_theta_r - s_i theta_r* at every event's node."""
        return Z[1, self.edges * (degree + 1)] - self.signs * stop_angle(p)


@dataclass(frozen=True)
class Alignment:
    """An event mesh and its events' phases: the mesh of one orbit."""

    mesh: EventMesh
    phases: np.ndarray

    @cached_property
    def widths(self) -> np.ndarray:
        return self.mesh.widths(self.phases)

    def moved(self, dphases: np.ndarray) -> "Alignment":
        return Alignment(self.mesh, self.phases + dphases)


def contacts(mesh: Mesh, Z: np.ndarray, widths: np.ndarray, p: np.ndarray) -> list[tuple]:
    """The lock contacts of an orbit from its node states: (entry phase, exit phase, stop sign,
    entry rate, exit rate), in phase order, each at least MIN_CONTACT long and not running over
    tau = 0; the rates are d theta_r / d tau there."""
    return list(zip(*(column.tolist() for column in _contacts(mesh, Z, widths, p))))


def _contacts(mesh: Mesh, Z: np.ndarray, widths: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, ...]:
    """`contacts` as arrays: (entry phases, exit phases, signs, entry rates, exit rates)."""
    nodes = mesh.distinct_nodes
    theta = Z[1, nodes]
    limit = stop_angle(p)
    inside = np.abs(theta) - limit > CONTACT_TOLERANCE      # a run of contact nodes lies on one stop
    change = np.flatnonzero(inside[1:] != inside[:-1])
    i0 = change[~inside[change]] + 1                 # first node inside
    exits = change[inside[change]]                   # last node inside
    later = np.searchsorted(exits, i0)
    ok = later < exits.size
    i0, i1 = i0[ok], exits[later[ok]]
    sign = np.sign(theta[i0])
    at = nodes[np.stack([i0 - 1, i0, i1, i1 + 1])]    # the nodes either side of each entry and exit
    d = mesh.degree
    k, j = at // (d + 1), at % (d + 1)
    starts = np.concatenate([[0.0], np.cumsum(widths)])
    tau = starts[k] + widths[k] * mesh.roots[j]
    a = sign * Z[1, at] - limit
    rate = Z[3, at]
    w_in = -a[0] / (a[1] - a[0])
    w_out = a[2] / (a[2] - a[3])
    t_in = tau[0] + (tau[1] - tau[0]) * w_in
    t_out = tau[2] + (tau[3] - tau[2]) * w_out
    long = t_out - t_in >= MIN_CONTACT
    return (t_in[long], t_out[long], sign[long], (rate[0] + w_in * (rate[1] - rate[0]))[long],
            (rate[2] + w_out * (rate[3] - rate[2]))[long])


def _events(mesh: Mesh, found: tuple[np.ndarray, ...], widths: np.ndarray, *min_rates: float) -> list[list[tuple]]:
    """(edge, phase, sign) of the events to pin of the contacts `found` (`_contacts`), for each of
    `min_rates`: each contact's entry and exit crossed at a pitch rate of at least that, on the
    nearest edge of the mesh `widths`, at least MIN_SEGMENT_INTERVALS apart and EDGE_MARGIN from
    tau = 0."""
    N = mesh.intervals
    t_in, t_out, sign, r_in, r_out = found
    phases = np.stack([t_in, t_out], axis=1).ravel()            # in phase order
    rates = np.abs(np.stack([r_in, r_out], axis=1).ravel())
    at = np.concatenate([[0.0], np.cumsum(widths)])
    right = np.clip(np.searchsorted(at, phases), 1, N)
    nearest = np.where(at[right] - phases < phases - at[right - 1], right, right - 1)
    ok = ((nearest >= MIN_SEGMENT_INTERVALS) & (nearest <= N - MIN_SEGMENT_INTERVALS)
          & (phases >= EDGE_MARGIN) & (phases <= TWO_PI - EDGE_MARGIN))
    candidates = list(zip(nearest[ok].tolist(), phases[ok].tolist(), np.repeat(sign, 2)[ok].tolist(),
                          rates[ok].tolist()))
    lists = []
    for min_rate in min_rates:
        out: list[tuple] = []
        for j, t, s, r in candidates:
            if r >= min_rate and (not out or j - out[-1][0] >= MIN_SEGMENT_INTERVALS):
                out.append((j, t, s))
        lists.append(out)
    return lists


def align(mesh: Mesh, Z: np.ndarray, widths: np.ndarray, p: np.ndarray,
          base: np.ndarray | None = None) -> tuple[Alignment, np.ndarray] | None:
    """The event mesh of the orbit Z on the mesh `widths`: its events moved onto the nearest edges
    of the mesh `base` (default `widths`; a fixed base keeps a branch's meshes from drifting), and
    its node states interpolated onto it; None if the orbit has no contact to pin."""
    base = widths if base is None else base
    (events,) = _events(mesh, _contacts(mesh, Z, widths, p), base, PIN_RATE)
    if not events:
        return None
    edges, phases, signs = (np.array(v) for v in zip(*events))
    event_mesh, h = EventMesh.pinned(base, edges, phases, signs)
    return Alignment(event_mesh, phases.astype(float)), mesh.interpolate(Z, widths, mesh.node_phases(h))


def consistent(alignment: Alignment, mesh: Mesh, Z: np.ndarray, p: np.ndarray) -> bool:
    """Whether an orbit on its event mesh still has the pinned events, each crossed at a pitch
    rate of at least UNPIN_RATE, and no other that `align` would pin (none has appeared), and no
    segment has shrunk below MIN_SEGMENT_CHANGE of its length (e.g. an event nearing tau = 0)."""
    change = alignment.mesh.lengths_at(alignment.phases) / alignment.mesh.lengths
    if np.any(change < MIN_SEGMENT_CHANGE) or np.any(change > 1 / MIN_SEGMENT_CHANGE):
        return False
    pinned = set(zip(alignment.mesh.edges.tolist(), alignment.mesh.signs.tolist()))
    held, new = ({(j, sign) for j, _, sign in events}
                 for events in _events(mesh, _contacts(mesh, Z, alignment.widths, p), alignment.widths,
                                       UNPIN_RATE, PIN_RATE))
    return pinned <= held and new <= pinned


__all__ = ["EventMesh", "Alignment", "align", "contacts", "consistent", "stop_angle", "MIN_CONTACT"]
