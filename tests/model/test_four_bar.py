"""The crank-rocker's closed-form kinematics (model.four_bar) against the linkage's own geometry,
sampled densely over the crank's turn: the loop closes, the swing's ends are its extremes, the
transmission angle is the angle between the coupler and rocker vectors, the time ratio is that of
the sampled strokes, the amplitude's sensitivities are finite differences of the sampled swing,
and the harmonics rebuild the sampled motion. The synthesis (design.drive) meets its constraints,
and no linkage of a dense scan of the free ratios within the envelope has less distortion."""
import numpy as np
import pytest

from thorax_ocp.design.drive import synthesize
from thorax_ocp.model import four_bar as fb

LINKS = {"ground_m": 0.035, "crank_m": 0.01, "coupler_m": 0.04, "rocker_m": 0.02}
TURN = np.linspace(0.0, 2 * np.pi, 20001)


def _geometry(links, theta_2):
    d, a, b, c = (links[k] for k in fb.LINKS)
    theta_4 = np.array(fb.rocker_angle((d, a, b, c), theta_2)).ravel()
    A = np.stack([a * np.cos(theta_2), a * np.sin(theta_2)])
    B = np.stack([d + c * np.cos(theta_4), c * np.sin(theta_4)])
    return A, B, theta_4


def _sampled_swing(links):
    _, _, theta_4 = _geometry(links, TURN)
    theta_4 = np.unwrap(np.mod(theta_4, 2 * np.pi))
    return theta_4.max(), theta_4.min(), theta_4


def test_the_loop_closes_and_the_rocker_stays_on_the_open_assembly():
    A, B, _ = _geometry(LINKS, TURN)
    assert np.max(np.abs(np.hypot(*(B - A)) - LINKS["coupler_m"])) < 1e-14
    assert np.all(B[1] > 0)


def test_the_toggles_are_the_swing_ends_and_theta_e_is_largest_at_tau_zero():
    top, bottom, _ = _sampled_swing(LINKS)
    x = tuple(LINKS[k] for k in fb.LINKS)
    t = {k: float(v) for k, v in fb.toggles(x).items()}
    assert t["top"] == pytest.approx(top, abs=1e-8) and t["bottom"] == pytest.approx(bottom, abs=1e-8)
    theta_e = np.array(fb.excitation(x, TURN)).ravel()
    amplitude = float(fb.amplitude(x))
    assert theta_e[0] == pytest.approx(amplitude, abs=1e-12)
    assert theta_e.max() == pytest.approx(amplitude, abs=1e-9) and theta_e.min() == pytest.approx(-amplitude, abs=1e-8)


def test_transmission_angle_range_and_time_ratio_match_the_sampled_linkage():
    A, B, _ = _geometry(LINKS, TURN)
    O4 = np.array([[LINKS["ground_m"]], [0.0]])
    u, v = A - B, O4 - B                    # along the coupler and the rocker, from the rocker pin
    mu = np.arccos(np.sum(u * v, axis=0) / np.hypot(*u) / np.hypot(*v))
    analysis = fb.analyse(LINKS)
    lo, hi = analysis.transmission_angle_deg
    assert lo == pytest.approx(np.degrees(mu.min()), abs=1e-6) and hi == pytest.approx(np.degrees(mu.max()), abs=1e-6)
    _, _, theta_4 = _sampled_swing(LINKS)
    rising = np.diff(theta_4) > 0
    ratio = max(rising.mean(), 1 - rising.mean()) / min(rising.mean(), 1 - rising.mean())
    assert analysis.time_ratio == pytest.approx(ratio, rel=1e-3)
    assert analysis.grashof and analysis.time_ratio > 1.1          # this linkage is a quick return


def test_amplitude_sensitivities_are_finite_differences_of_the_sampled_swing():
    analysis = fb.analyse(LINKS)
    for name in fb.LINKS:
        swings = []
        for f in (1.001, 0.999):
            top, bottom, _ = _sampled_swing({**LINKS, name: LINKS[name] * f})
            swings.append(0.5 * (top - bottom))
        fd = np.degrees(swings[0] - swings[1]) / 0.2          # per 1 %
        assert analysis.amplitude_per_percent_deg[name] == pytest.approx(fd, rel=1e-4), name


def test_harmonics_rebuild_the_motion_and_the_mismatch_is_the_mirrored_side():
    analysis = fb.analyse(LINKS)
    x = tuple(LINKS[k] for k in fb.LINKS)
    tau = np.linspace(0, 2 * np.pi, 512, endpoint=False)
    theta_e = np.degrees(np.array(fb.excitation(x, tau)).ravel())
    rebuilt = analysis.mean_deg + sum(h["amplitude_deg"] * np.cos(h["order"] * tau + np.radians(h["phase_deg"]))
                  for h in fb.harmonics(np.radians(theta_e), 40))
    assert np.max(np.abs(rebuilt - theta_e)) < 1e-6 and analysis.mean_deg == pytest.approx(theta_e.mean(), abs=1e-9)
    pure = fb.harmonics(0.5 * np.cos(tau + 0.3))
    assert pure[0]["amplitude_deg"] == pytest.approx(np.degrees(0.5)) and pure[0]["phase_deg"] == pytest.approx(np.degrees(0.3))
    assert max(h["amplitude_deg"] for h in pure[1:]) < 1e-10
    # the left linkage, a mirror image on the same crank, runs this motion backwards from the top
    mismatch = np.max(np.abs(theta_e - np.degrees(np.array(fb.excitation(x, -tau)).ravel())))
    assert analysis.left_right_mismatch_deg == pytest.approx(mismatch, rel=1e-2)


def test_synthesis_meets_its_constraints_and_beats_a_dense_scan():
    out = synthesize(30.0, max_link_m=0.03, min_link_m=0.002)
    assert out.success, out.message
    a = out.analysis
    assert a.amplitude_deg == pytest.approx(30.0, abs=1e-8) and a.grashof
    assert 40 - 1e-6 <= a.transmission_angle_deg[0] and a.transmission_angle_deg[1] <= 140 + 1e-6
    assert all(0.002 * (1 - 1e-6) <= v <= 0.03 * (1 + 1e-6) for v in a.links.values())
    assert a.second_harmonic_ratio() < 0.03
    # the scan: crank, coupler and ground on a grid, the rocker set by bisection for a 30 deg swing
    best = np.inf
    for crank in np.linspace(0.002, 0.004, 5):
        for coupler in np.linspace(0.006, 0.03, 25):
            for ground in np.linspace(0.006, 0.03, 25):
                lo, hi = crank * 1.0001, 0.03
                rocker = None
                for _ in range(60):
                    mid = 0.5 * (lo + hi)
                    x = (ground, crank, coupler, mid)
                    if not fb.grashof_crank_rocker(x):
                        hi = mid
                        continue
                    swing = np.degrees(float(fb.amplitude(x)))
                    lo, hi = (mid, hi) if swing > 30 else (lo, mid)
                    rocker = mid
                x = (ground, crank, coupler, rocker) if rocker else None
                if x is None or not fb.grashof_crank_rocker(x) or abs(np.degrees(float(fb.amplitude(x))) - 30) > 1e-6:
                    continue
                mu = np.degrees(np.array([float(m) for m in fb.transmission_range(x)]))
                if mu[0] < 40 or mu[1] > 140:
                    continue
                best = min(best, float(fb.distortion(x)))
    assert np.isfinite(best) and out.distortion <= best * (1 + 1e-6)
