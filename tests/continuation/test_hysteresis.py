"""The full model's hysteresis (problems/hysteresis_case_b.yaml) against slow bench sweeps.

The reference is the independent model of tests/independent_model.py (its own equations,
marched with IDAS): a slow sweep up from 18 to 20 Hz and one down from 20 to 18 Hz in steps of
0.25 Hz, each frequency marched from the previous one's last state until a cycle moves the
scaled state by less than 1e-6 (the first from rest; 18 and 20 Hz lie outside the band, where
the steady state is unique). The sweep study must report exactly one jump each way, inside the
step where the marched sweep jumps, the band between them, and along its bench sweeps the
orbits the marched sweeps settle on.
"""
import numpy as np
import pytest
from cases import ROOT
from independent_model import march_sweep

from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.studies.run import run_problem

PROBLEM = ROOT / "problems" / "hysteresis_case_b.yaml"
STEP = 0.25
FREQUENCIES = np.arange(18.0, 20.0 + STEP / 2, STEP)


def marched(sweep_name: str):
    """The independent model's slow bench sweep (frequencies, stroke amplitudes in deg)."""
    model = load_problem_file(PROBLEM).to_dict()["model"]
    frequencies = FREQUENCIES if sweep_name == "increasing" else FREQUENCIES[::-1]
    marches = march_sweep(model, frequencies)
    assert all(m.converged for m in marches), [m.message for m in marches]
    return frequencies, np.array([m.stroke_amplitude_deg for m in marches])


def marched_jump(frequencies, amplitudes):
    """The step (f before, f after) where the marched sweep's stroke amplitude changes most."""
    k = int(np.argmax(np.abs(np.diff(amplitudes))))
    return frequencies[k], frequencies[k + 1], amplitudes[k + 1] - amplitudes[k]


def walk_amplitudes(doc, sweep, f):
    """Stroke amplitudes (deg) at frequency f of every stretch of the study's bench sweep `sweep`
    that covers f (linear between its points; a stretch can begin between two of them)."""
    orbits = doc["orbits"]
    out = []
    for stretch in doc["sweep"]["walks"][sweep]:
        first, last = stretch["points"]
        lam = np.array([orbits[i]["parameter"] for i in range(first, last + 1)])
        amp = np.array([orbits[i]["metrics"]["stroke_amplitude_deg"] for i in range(first, last + 1)])
        order = np.argsort(lam)
        if lam.size > 1 and stretch["from"] <= f <= stretch["to"]:
            out.append(float(np.interp(f, lam[order], amp[order])))
    return out


@pytest.mark.slow
def test_jumps_and_band_match_slow_march_sweeps():
    """The shipped problem solved once, against both marched sweeps (one test: a module fixture would
    be solved again on each pytest worker)."""
    sweep = run_problem(load_problem_file(PROBLEM)).document
    assert sweep["status"]["success"] is True and sweep["sweep"]["gaps"] == []
    assert sweep["sweep"]["points"] == len(sweep["orbits"])
    assert all("floquet_multipliers" in entry["metrics"] for entry in sweep["orbits"])
    for name in ("increasing", "decreasing"):
        frequencies, amplitudes = marched(name)
        before, after, change = marched_jump(frequencies, amplitudes)
        assert abs(change) > 30                                         # the marched sweep jumps
        jumps = [j for j in sweep["sweep"]["jumps"] if j["sweep"] == name]
        assert len(jumps) == 1
        (jump,) = jumps
        assert jump["direction"] == ("up" if change > 0 else "down")
        assert min(before, after) <= jump["parameter"] <= max(before, after)
        (band,) = sweep["sweep"]["hysteresis_band"]
        assert min(before, after) <= band[1 if name == "increasing" else 0] <= max(before, after)
        # the bench sweep's orbits are those the march settles on, at every marched frequency
        for f, a in zip(frequencies, amplitudes):
            covered = walk_amplitudes(sweep, name, f)
            assert covered and min(abs(np.array(covered) - a)) < 1.0, (name, f, a, covered)
