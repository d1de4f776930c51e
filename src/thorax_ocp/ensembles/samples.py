"""The samples of an ensemble solved by its base study, chunk by chunk (no Dask here: `cluster`
sends the chunks to the workers). Each sample is the ensemble's problem with the plan's values of
sample i (`sampling`), solved by the base study (orbit, sweep or co-design; docs/model.md §6-7);
its row holds its inputs, status, metrics and whether it meets the requirements.

A `SampleSolver` builds the base study's solver once and solves many samples with it. For an
orbit it first solves the nominal orbit and its sensitivities to every parameter the plan moves
(the implicit-function theorem on the collocation equations, events included); a sample starts
from the orbit they predict, then from the nearest orbit already solved in its chunk (the
orbit solver's warm start, which re-seeds by CVODES where the lock's contacts moved), then cold.
Where the nominal orbit was shot (the paper's lock form, docs/model.md §6), every sample is shot
too: the chord method on the nominal's monodromy from the fixed point that the nominal's cycle-map
sensitivities predict.
Every orbit is verified by CVODES like any orbit (periodicity residual, Floquet multipliers).

The chunks are fixed by the plan (consecutive sample ids), and within a chunk the samples are
solved in a fixed order (a nearest-neighbour tour from the nominal values in the plan's own units),
so a sample's row depends on neither the workers nor retries.
"""
from __future__ import annotations

import math
import os
import time
import traceback
from dataclasses import dataclass

import numpy as np

from thorax_ocp.continuation import inputs as continuation_inputs
from thorax_ocp.continuation.sweep import SweepSolver
from thorax_ocp.design import inputs as design_inputs
from thorax_ocp.ensembles import inputs as ensemble_inputs
from thorax_ocp.ensembles.sampling import Plan
from thorax_ocp.model.metrics import GRAM_FORCE, REQUIREMENTS, meets, result_metrics
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.drive import drive_values
from thorax_ocp.orbit.event_meshes import Alignment, align
from thorax_ocp.orbit.results import Orbit, OrbitResult
from thorax_ocp.orbit.startup import reached_orbit
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.schema import ProblemSpec

STATUSES = ("ok", "solver_failed", "exception", "worker_lost", "timeout")
#: orbit metrics of a sample (result file units), beside `stable`
ORBIT_METRICS = ("stroke_amplitude_deg", "rotation_amplitude_deg", "mean_lift_gf", "mean_drag_N", "lift_to_drag",
                 "aero_power_W", "input_power_W", "alpha_midstroke_deg", "flip_phase_deg", "max_floquet_modulus",
                 "periodicity_residual", "energy_balance_error")
#: the drive's metrics of an orbit under a four-bar (`metrics.drive_metrics`; NaN without a drive train)
DRIVE_METRICS = ("crank_torque_peak_N_m", "drive_power_W", "motor_current_A")
POINT_METRICS = ("mean_lift_gf", "aero_power_W", "stroke_amplitude_deg", "rotation_amplitude_deg", "max_floquet_modulus")
SWEEP_METRICS = ("peak_stroke_amplitude_deg", "peak_stroke_frequency_hz", "peak_lift_gf", "peak_lift_frequency_hz",
                 "jumps", "first_jump_sweeping_up", "first_jump_sweeping_down", "hysteresis_width")
#: requirements a sweep's sample meets at its peaks: name -> the metric
SWEEP_REQUIREMENTS = {"min_lift_gf": "peak_lift_gf", "max_stroke_amplitude_deg": "peak_stroke_amplitude_deg"}
#: Floquet multipliers of a predicted sample come from its event mesh's collocation monodromy where all
#: lie below this modulus, from CVODES's variational equations otherwise (near the unit circle)
EVENT_MESH_MULTIPLIERS_BELOW = 0.9
#: environment variable of the fault injection the tests use: "i,j,..." the samples whose worker exits
#: every time, "i,j,...@DIR" only the first time (a marker file in DIR)
FAULT_ENV = "THORAX_OCP_TEST_EXIT_ON_SAMPLES"


def chunks(count: int, size: int) -> list[range]:
    """The sample ids of every chunk: consecutive ids, `size` a chunk (fixed by the plan)."""
    return [range(i, min(i + size, count)) for i in range(0, count, size)]


def metric_names(spec: ProblemSpec) -> tuple[str, ...]:
    """The float metric columns of an ensemble's samples (its base study's metrics)."""
    base = spec.study.base
    drive = DRIVE_METRICS if spec.model.excitation.kind == "four_bar" else ()
    if base.kind == "sweep":
        return SWEEP_METRICS
    if base.kind == "orbit":
        return ORBIT_METRICS + drive
    names = ["cost"] + [f"design.{v}" for v in base.variables]
    for k in range(max(1, len(base.operating_points))):
        names += [f"point{k}.{m}" for m in POINT_METRICS + drive]
    return tuple(names)


def requirement_names(spec: ProblemSpec) -> tuple[str, ...]:
    """The requirements an ensemble's yield counts (those given, and `stable` where true)."""
    r = spec.study.requirements
    return tuple(n for n in REQUIREMENTS if getattr(r, n) is not None) + (("stable",) if r.stable else ())


def tour(plan: Plan, ids) -> list[int]:
    """The order a chunk's samples are solved in: from the one nearest the nominal values, each next
    the nearest not yet solved (distances in units of each dimension's spread)."""
    ids = list(ids)
    if len(ids) < 3:
        return ids
    x = np.array([_coordinates(plan, i) for i in ids])
    order, left = [], list(range(len(ids)))
    at = np.zeros(x.shape[1])
    while left:
        j = min(left, key=lambda k: float(np.sum((x[k] - at) ** 2)))
        order.append(ids[j])
        left.remove(j)
        at = x[j]
    return order


def _coordinates(plan: Plan, i: int) -> np.ndarray:
    values, nominal = plan.values(i), _nominal_values(plan)
    return np.array([(values[name] - nominal[name]) / (d.spread or 1.0) for name, d in plan.dimensions])


def _nominal_values(plan: Plan) -> dict[str, float]:
    """The centre of each dimension: a group's factor 1, a parameter's distribution mean or median
    (a uniform's or grid's midpoint)."""
    out = {}
    for name, d in plan.dimensions:
        if name.startswith("group:") and d.kind != "grid":
            out[name] = 1.0
        elif d.kind in ("normal", "lognormal"):
            out[name] = d.mean
        elif d.kind == "uniform":
            out[name] = 0.5 * (d.lower + d.upper)
        else:
            out[name] = 0.5 * (min(d.values) + max(d.values))
    return out


@dataclass(frozen=True)
class Sample:
    """One sample's outcome: its metrics (file units; NaN where it failed) and how it was found."""

    status: str
    message: str
    metrics: dict
    stable: bool | None
    warm_from: int | None
    start: str
    wall_s: float
    floquet_from: str = ""          # event_mesh (collocation) | cvodes
    attracting: bool | None = None  # whether start-up from rest ends on its orbit (None: not marched)


class Rows:
    """The columns of an ensemble's table and the row of each sample (inputs, status, metrics,
    requirements met, and how it was solved)."""

    def __init__(self, spec: ProblemSpec, plan: Plan | None = None):
        self.spec = spec
        self.plan = ensemble_inputs.ensemble_plan(spec) if plan is None else plan
        self.kind = spec.study.base.kind
        self.metric_names = metric_names(spec)
        self.requirements = requirement_names(spec)
        self.inputs = tuple(self.plan.values(0)) if self.plan.count else ()

    def row(self, i: int, values: dict, sample: Sample, worker: str, attempts: int = 1) -> dict:
        """The table row of a sample."""
        ok = sample.status == "ok"
        row = {"sample_id": i, **values, "success": ok, "status": sample.status, "message": sample.message,
               "stable": sample.stable, "attracting": sample.attracting}
        for name in self.metric_names:
            row[name] = float(sample.metrics.get(name, math.nan)) if ok else math.nan
        met = []
        for name in self.requirements:
            flag = ok and (bool(sample.stable) and sample.attracting is not False if name == "stable" else
                           meets(name, getattr(self.spec.study.requirements, name),
                                 sample.metrics.get(self.requirement_metric(name), math.nan)))
            row[f"meets_{name}"] = flag
            met.append(flag)
        row["meets_requirements"] = ok and all(met)
        row.update({"worker": worker, "attempts": attempts, "warm_from": sample.warm_from, "start": sample.start,
                    "floquet_from": sample.floquet_from, "wall_s": sample.wall_s})
        return row

    def failed(self, i: int, status: str, message: str, attempts: int) -> dict:
        """The row of a sample whose task never returned (its inputs, no metrics)."""
        return self.row(i, self.plan.values(i), Sample(status, message, {}, None, None, "", 0.0), "", attempts)

    def requirement_metric(self, requirement: str) -> str:
        """The metric a requirement bounds (a sweep's: at its peaks; a co-design's: its worst point;
        None for `stable`)."""
        if requirement == "stable":
            return None
        if self.kind == "sweep":
            return SWEEP_REQUIREMENTS[requirement]
        if self.kind == "codesign":      # the worst operating point
            return f"worst.{REQUIREMENTS[requirement][0]}"
        return REQUIREMENTS[requirement][0]


class SampleSolver:
    """The base study of an ensemble, built once, solving sample after sample (on one worker)."""

    def __init__(self, spec: ProblemSpec):
        self.spec, self.plan = spec, ensemble_inputs.ensemble_plan(spec)
        self.rows = Rows(spec, self.plan)
        self.base = ensemble_inputs.base_problem(spec)
        self.kind = self.base.study.kind
        self.p0 = model_values.parameter_vector(self.base)
        self.train = model_values.drive_train(self.base)
        self._tangents = self._shot = None
        if self.kind == "orbit":
            self.solver = orbit_inputs.build_solver(self.base)
            self._prepare_predictions()
        elif self.kind == "sweep":
            st = self.base.study
            name, factor = model_values.key_path_parameter(st.parameter)
            self.solver = SweepSolver(model_values.model_structure(self.base), orbit_inputs.mesh(self.base), name, factor,
                                      orbit_inputs.verification_options(self.base),
                                      max_intervals=self.base.discretization.max_intervals)
        else:
            self.solver = design_inputs.codesign_solver(self.base)
        self.new_chunk()

    # ------------------------------------------------------------------
    def parameters(self, i: int) -> tuple[dict, np.ndarray]:
        """The inputs of sample i (key path or group -> value) and its model parameter vector."""
        values = self.plan.values(i)
        q = PARAM_LAYOUT.unpack(self.p0)
        for path, v in values.items():
            if not path.startswith("group:"):
                s = catalog.key_path(path)
                q[s.parameter] = s.to_si(v)
        return values, PARAM_LAYOUT.pack(q)

    def new_chunk(self) -> None:
        """Forget the orbits of the last chunk: a chunk's samples start from the nominal orbit and from
        each other only, so that its rows do not depend on which chunks ran before on this worker."""
        self._solved: list[tuple[int, np.ndarray, Orbit]] = []
        self._current: int | None = None       # the sample being solved
        if self._tangents is not None:
            self._anchors = [(None, np.zeros(len(self._moved)), self._tangents[0], self._tangents[1])]

    def run(self, ids, worker: str = "") -> list[dict]:
        """The rows of the samples `ids` (one chunk), solved in the chunk's tour order and returned in
        id order; a sample whose study fails is a row with its status, never an exception."""
        faults, _, once = os.environ.get(FAULT_ENV, "").partition("@")
        faults = {int(v) for v in faults.split(",") if v.strip()}
        self.new_chunk()
        rows = {}
        for i in tour(self.plan, ids):
            if i in faults:                 # fault injection (tests): the worker dies on this sample
                marker = os.path.join(once, f"died-on-sample-{i}") if once else None
                if marker is None or not os.path.exists(marker):
                    if marker:
                        open(marker, "w").close()
                    os._exit(70)
            values, p = self.parameters(i)
            t0 = time.perf_counter()
            try:
                sample = self._solve(i, p)
            except Exception as err:        # noqa: BLE001 - a sample's failure is a row
                sample = Sample("exception", f"{type(err).__name__}: {err}; {traceback.format_exc(limit=2)}",
                                {}, None, None, "", time.perf_counter() - t0)
            rows[i] = self.rows.row(i, values, sample, worker)
        return [rows[i] for i in ids]

    # ------------------------------------------------------------------
    def _solve(self, i: int, p: np.ndarray) -> Sample:
        t0 = time.perf_counter()
        if self.kind == "orbit":
            self._current = i
            result, warm_from, start = self.orbit(p)
            if result.success:
                self._solved.append((i, self._scaled(p), result.orbit))
            source = "event_mesh" if result.solver.get("multipliers") == "event mesh" else "cvodes"
            attracting = None
            if result.success and self.base.study.startup:
                reached, march, _ = reached_orbit(self.solver, p, result)
                if reached.orbit is not result.orbit:          # start-up ends on another orbit
                    start, source = "start-up", "cvodes"
                result, attracting = reached, bool(march.attracting)
            return Sample("ok" if result.success else "solver_failed", result.message, self.metrics(result),
                          result.stable, warm_from, start, time.perf_counter() - t0, source, attracting)
        if self.kind == "sweep":
            return self._sweep(p, t0)
        return self._codesign(p, t0)

    def metrics(self, result: OrbitResult) -> dict:
        """An orbit's metrics (result file units), with its drive's under a four-bar."""
        orbit_solver = self.solver if self.kind == "orbit" else self.solver.orbit_solver
        return {**orbit_metrics(result), **drive_values(orbit_solver, result, self.train)}

    def _prepare_predictions(self) -> None:
        """The nominal orbit and its sensitivities to each model parameter the plan moves (per relative
        change of that parameter), on the event mesh of its contacts (full model)."""
        self._nominal = self.solver.solve(self.p0)
        self._moved = sorted({PARAM_LAYOUT.index(catalog.key_path(path).parameter)
                              for path in list(self.spec.study.parameters) +
                              [p for g in self.spec.study.groups.values() for p in g.paths]})
        self._unit = np.array([max(abs(self.p0[j]), 1e-12) for j in self._moved])
        self._tangents = self._shot = None
        if not self._nominal.success:
            return
        if self._nominal.solver.get("method") == "shooting":
            self._prepare_shot_predictions()
            return
        orbit = self._nominal.orbit
        self._base_widths = orbit.widths
        aligned = align(self.solver.mesh, orbit.Z, orbit.widths, self.p0) \
            if self.solver.structure.kind == "full" else None
        h, Z = aligned if aligned else (orbit.widths, orbit.Z)
        out, _ = self.solver.correct_at(Z, self.p0, h)
        if out.status != "converged":
            return
        directions = []
        for j, unit in zip(self._moved, self._unit):
            d = np.zeros(PARAM_LAYOUT.size)
            d[j] = unit
            directions.append(d)
        tangents, _ = self.solver.newton.sensitivities(out.Z, self.p0, out.h, directions, events=True)
        self._tangents = (out.Z, out.h, tangents)

    def _prepare_shot_predictions(self) -> None:
        """A shot nominal orbit (the paper's lock form): the fixed point's sensitivities to each moved
        parameter by the implicit-function theorem on the cycle map (one CVODES integration), and its
        monodromy, on which the samples' Newton iterations are the chord method."""
        z, directions = self._nominal.orbit.Z[:, 0], np.zeros((PARAM_LAYOUT.size, len(self._moved)))
        directions[self._moved, np.arange(len(self._moved))] = self._unit
        out = self.solver.shooting_integrator.parametric(z, self.p0, directions)
        monodromy = out["dz0"][-1]
        self._shot = (z, np.linalg.solve(np.eye(z.size) - monodromy, out["ds"][-1]), monodromy)

    def _shot_orbit(self, p: np.ndarray, s: np.ndarray) -> tuple[OrbitResult, int | None, str]:
        """A sample's orbit by shooting (the nominal was shot): the chord method from the fixed point
        the nominal's sensitivities predict, sampled on a mesh adapted to it (on the nominal's, the
        rotation amplitude misses the lock's peaks by 4e-4-1.2e-3); then the chord method from
        the nearest sample shot in the chunk; then shooting from the nominal's fixed point (a march
        first). The Floquet multipliers come from CVODES's variational equations at the orbit (at their
        default tolerance where all lie well inside the unit circle: `shooting.QUICK_FLOQUET_BELOW`)."""
        z, dz, monodromy = self._shot
        result = self.solver.shooting(p, z + dz @ s, settle=False, jacobian=monodromy, quick_floquet=True)
        if result.success:
            return result, None, "predicted"
        if self._solved:
            warm_from, _, orbit = self._nearest_solved(s)
            result = self.solver.shooting(p, orbit.Z[:, 0], settle=False, jacobian=monodromy, quick_floquet=True)
            if result.success:
                return result, warm_from, "warm"
        return self.solver.shooting(p, z), None, "cold"

    def _nearest_solved(self, s: np.ndarray) -> tuple[int, np.ndarray, Orbit]:
        """(sample id, scaled inputs, orbit) of the chunk's solved sample nearest to scaled inputs s."""
        return min(self._solved, key=lambda solved: float(np.sum((solved[1] - s) ** 2)))

    def _scaled(self, p: np.ndarray) -> np.ndarray:
        return (p[self._moved] - self.p0[self._moved]) / self._unit

    def orbit(self, p: np.ndarray) -> tuple[OrbitResult, int | None, str]:
        """A sample's orbit: Newton from the nominal orbit's first-order prediction, then the orbit
        solver's warm start from the nearest orbit solved in the chunk (or the nominal), then cold."""
        s = self._scaled(p)
        if self._shot is not None:
            return self._shot_orbit(p, s)
        if self._tangents is not None:
            result, anchor = self._predicted(p, s)
            if result is not None and result.success:
                return result, anchor, "predicted"
        warm, warm_from = (self._nominal.orbit if self._nominal.success else None), None
        if self._solved:
            near, x, orbit = self._nearest_solved(s)
            if np.sum((x - s) ** 2) < np.sum(s ** 2) or warm is None:
                warm_from, warm = near, orbit
        if warm is not None:
            result = self.solver.solve(p, warm=warm)
            if result.success:
                return result, warm_from, "warm"
        return self.solver.solve(p), None, "cold"

    def _predicted(self, p: np.ndarray, s: np.ndarray) -> tuple[OrbitResult | None, int | None]:
        """Newton from the first-order prediction of the orbit at p (scaled s) by the nominal orbit's
        sensitivities, from the nearest orbit on its event mesh (the nominal, or a sample predicted
        before in the chunk); where Newton diverges, in two halves; where the contacts changed, once
        more on the event mesh of the contacts it reached. Returns the orbit (None where that fails)
        and the sample it started from (None: the nominal)."""
        anchor, s0, Z0, h0 = min(self._anchors, key=lambda a: float(np.sum((a[1] - s) ** 2)))
        reached = self._newton_from(Z0, h0, s - s0, p)
        if reached is None:                     # halfway first
            half = self.p0.copy()
            half[self._moved] = self.p0[self._moved] + self._unit * 0.5 * (s + s0)
            mid = self._newton_from(Z0, h0, 0.5 * (s - s0), half, realign=False)
            reached = None if mid is None else self._newton_from(*mid, 0.5 * (s - s0), p)
        if reached is None:
            return None, anchor
        Z, h = reached
        if isinstance(h, Alignment):
            if h.mesh is self._tangents[1].mesh:        # the nominal's contacts: a start for the next
                self._anchors.append((self._current, s, Z, h))
            reached = self._on_own_mesh(Z, h, p)
            if reached is not None:
                Z, h = reached
        widths, monodromy, info = h, None, {"method": "newton", "start": "ensemble prediction"}
        if isinstance(h, Alignment):
            # the event mesh's monodromy, its contacts following x(0): within 6e-4 of CVODES at 1e-9 on
            # the shipped samples, closer than CVODES at the variational equations' own 1e-4
            widths, monodromy = h.widths, self.solver.newton.linearize(Z, p, h).monodromy
            if np.max(np.abs(np.linalg.eigvals(monodromy))) < EVENT_MESH_MULTIPLIERS_BELOW:
                info["multipliers"] = "event mesh"
            else:
                monodromy = None
        result = self.solver.result_of(Orbit(Z, widths, p), info, monodromy=monodromy)
        return (self.solver.refined(result)[0] if self.solver.needs_finer_mesh(result) else result), anchor

    def _on_own_mesh(self, Z: np.ndarray, h: Alignment, p: np.ndarray):
        """The orbit re-solved on the event mesh of its contacts over a mesh adapted to it (the nominal's
        event mesh, stretched where the contacts moved, resolves a sample less well: aero power 1.7e-4
        from a 2400-interval orbit against 2e-7 on its own mesh); None where Newton fails there."""
        base = self.solver.widths_for(Orbit(Z, h.widths, p))
        aligned = align(self.solver.mesh, Z, h.widths, p, base)
        if aligned is None:
            return None
        out, ok = self.solver.correct_at(aligned[1], p, aligned[0])
        return (out.Z, out.h) if ok else None

    def _newton_from(self, Z0, h0, ds: np.ndarray, p: np.ndarray, realign: bool = True):
        """(Z, mesh) of Newton at p from (Z0, h0) moved by ds along the nominal sensitivities; None if it
        does not converge (or its contacts are not those pinned, after one re-alignment with `realign`)."""
        tangents = self._tangents[2]
        Z = Z0 + sum(si * dZ for si, (dZ, _) in zip(ds, tangents))
        h = h0
        if isinstance(h0, Alignment):
            h = h0.moved(sum(si * de for si, (_, de) in zip(ds, tangents)))
            if np.any(h.widths <= 0):
                return None
        for attempt in range(2 if realign else 1):
            out, ok = self.solver.correct_at(Z, p, h)
            if ok:
                return out.Z, out.h
            if out.status != "converged":
                return None
            aligned = align(self.solver.mesh, out.Z, out.h.widths, p, self._base_widths) if realign else None
            if aligned is None:
                return None
            h, Z = aligned
        return None

    def _sweep(self, p: np.ndarray, t0: float) -> Sample:
        st = self.base.study
        result = self.solver.solve(p, continuation_inputs.continuation_settings(self.base), st.verify, None,
                                   np.radians(st.min_jump_deg))
        return Sample("ok" if result.success else "solver_failed", result.message, sweep_metrics(result),
                      _peak_stable(result), None, "sweep", time.perf_counter() - t0)

    def _codesign(self, p: np.ndarray, t0: float) -> Sample:
        st = self.base.study
        result = self.solver.solve(p, starts=list(st.starts), max_passes=st.max_passes)
        m = {"cost": result.cost, **{f"design.{k}": v for k, v in result.design.items()}}
        for k, pt in enumerate(result.points):
            om = self.metrics(pt.orbit)
            m.update({f"point{k}.{name}": om.get(name, math.nan) for name in POINT_METRICS + DRIVE_METRICS})
        for name, (metric, sense) in REQUIREMENTS.items():
            values = [m.get(f"point{k}.{metric}", math.nan) for k in range(len(result.points))]
            m[f"worst.{metric}"] = (min if sense == ">=" else max)(values) if values else math.nan
        stable = bool(result.points) and all(pt.orbit.stable for pt in result.points)
        return Sample("ok" if result.success else "solver_failed", result.message, m, stable, None, "codesign",
                      time.perf_counter() - t0)


def orbit_metrics(result: OrbitResult) -> dict:
    """The metrics of a sample's orbit (result file units)."""
    m = result_metrics(result.metrics)
    m["max_floquet_modulus"] = float(np.max(np.abs(result.floquet_multipliers), initial=0.0))
    m["periodicity_residual"] = result.periodicity_residual
    m["energy_balance_error"] = result.energy_balance_error
    return m


def sweep_metrics(result) -> dict:
    """A sweep sample's metrics: its peaks, its jumps (where the first happens sweeping up and down, in
    the swept parameter's units) and the width of its hysteresis bands (the same units)."""
    peaks = result.peaks
    m = {}
    if "stroke_amplitude" in peaks:
        m["peak_stroke_amplitude_deg"] = math.degrees(peaks["stroke_amplitude"]["value"])
        m["peak_stroke_frequency_hz"] = peaks["stroke_amplitude"]["frequency_hz"]
    if "mean_lift" in peaks:
        m["peak_lift_gf"] = peaks["mean_lift"]["value"] / GRAM_FORCE
        m["peak_lift_frequency_hz"] = peaks["mean_lift"]["frequency_hz"]
    m["jumps"] = float(len(result.jumps))
    up = [j.parameter for j in result.jumps if j.sweep == "increasing"]
    down = [j.parameter for j in result.jumps if j.sweep == "decreasing"]
    m["first_jump_sweeping_up"] = min(up) if up else math.nan
    m["first_jump_sweeping_down"] = max(down) if down else math.nan
    m["hysteresis_width"] = float(sum(abs(b[1] - b[0]) for b in result.hysteresis_bands))
    return m


def _peak_stable(result) -> bool | None:
    peak = result.peaks.get("mean_lift")
    return None if peak is None else bool(peak["stable"])


__all__ = ["SampleSolver", "Sample", "Rows", "chunks", "tour", "metric_names", "requirement_names", "orbit_metrics",
           "STATUSES", "FAULT_ENV"]
