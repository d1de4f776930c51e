"""Parts against independent references (docs/model.md §13): each form's law from its strain energy or
from beam theory by another path, the Goodman line through Zimmerli's point, rainflow against the
range-pair extraction, Miner's sum at the S-N line's ends, the sizing rule by exhaustion, the tube's
geometry and the acceptance tables."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from thorax_ocp.parts import fatigue, springs
from thorax_ocp.parts.build import PartsOptions, SpringOptions, acceptance, lock_block, parts, tube_block
from thorax_ocp.parts.materials import MATERIALS, PREFERRED_DIAMETERS, ZIMMERLI_UNPEENED, material
from thorax_ocp.parts.springs import Envelope

THETA = np.linspace(-1.2, 1.2, 2001)


def test_the_rod_torque_is_the_derivative_of_its_strain_energy_and_the_tip_force_moment():
    law = springs.fitted_law("cantilever_rod", 1e-4, 0.0, (-1.2, 1.2))
    k_e2 = law["amplitude"]
    e = 1.5e-3
    k = k_e2 / e ** 2
    # energy of the tip's displacement chord (the rod as a linear spring of stiffness k at its tip)
    def energy(theta):
        return 0.5 * k * ((e * np.cos(theta) - e) ** 2 + (e * np.sin(theta)) ** 2)
    h = 1e-6
    torque_energy = (energy(THETA + h) - energy(THETA - h)) / (2 * h)
    # the tip force k delta at the contact point r: the moment r x F about the leading edge
    r = e * np.vstack([np.cos(THETA), np.sin(THETA)])
    F = k * (r - np.array([[e], [0.0]]))
    torque_moment = -(r[0] * F[1] - r[1] * F[0])
    part = springs.Part("r", "cantilever_rod", "music_wire", True, True, "", law=law)
    assert np.allclose(part.torque(THETA), torque_energy, atol=1e-9 * k_e2)
    assert np.allclose(part.torque(THETA), -torque_moment, atol=1e-12)
    # a sine softens: K2 = -K1/6 for small angles, and it departs from a linear law by < 10 % over +-1.2 rad
    small = springs.fitted_law("cantilever_rod", 1e-4, 0.0, (-0.05, 0.05))
    assert small["K2_N_m_per_rad3"] == pytest.approx(-small["K1_N_m_per_rad"] / 6, rel=2e-3)
    assert 0.05 < law["max_departure"] < 0.15


def test_the_coil_and_bar_stiffness_and_stress_follow_beam_and_shaft_theory():
    mat = material("music_wire")
    d, D, k = 0.8e-3, 6.4e-3, 0.0086
    dims = springs._geometry("helical_torsion_pair", mat, d, k, Envelope(0.05, max_outside_diameter=0.01), 1.0)
    # Castigliano: a wire of length pi D N in pure bending turns by M pi D N / (E I)
    length = math.pi * dims["mean_diameter_m"] * dims["active_turns"]
    castigliano = mat.E * math.pi * d ** 4 / 64 / length
    assert castigliano / k == pytest.approx(67.86 / 64, rel=1e-12)       # Shigley's friction allowance
    C = dims["mean_diameter_m"] / d
    sigma = springs._stress_histories("helical_torsion_pair", mat, d, dims, np.array([1.0]))[0][0]
    assert sigma == pytest.approx((4 * C * C - C - 1) / (4 * C * (C - 1)) * k * 1.0 * (d / 2) / (math.pi * d ** 4 / 64))
    bar = springs._geometry("torsion_bar", mat, d, k, Envelope(10.0), 1.0)
    assert mat.G * (math.pi * d ** 4 / 32) / bar["length_m"] == pytest.approx(k)
    tau = springs._stress_histories("torsion_bar", mat, d, bar, np.array([0.5]))[0][0]
    assert tau == pytest.approx(k * 0.5 * (d / 2) / (math.pi * d ** 4 / 32))          # T r / J


def test_the_goodman_line_passes_through_zimmerlis_point():
    S_sa, S_sm = ZIMMERLI_UNPEENED
    for name in ("music_wire", "stainless_302"):
        S_e, S_u = fatigue.strengths(material(name), 0.5e-3, "shear")
        assert fatigue.goodman_factor(S_sa, S_sm, S_e, S_u) == pytest.approx(1.0)
        S_e, S_u = fatigue.strengths(material(name), 0.5e-3, "bending")
        assert fatigue.goodman_factor(S_sa / 0.577, S_sm / 0.577, S_e, S_u) == pytest.approx(1.0)
    # S_ut = A / d^m (Shigley Table 10-4): music wire of 1 mm is 2211 MPa
    assert material("music_wire").ultimate_strength(1e-3) == pytest.approx(2211e6)
    assert fatigue.strengths(material("carbon_rod"), 1e-3, "bending") is None


def _range_pairs(history):
    """Independent rainflow of a periodic history: repeatedly remove the smallest adjacent pair of
    reversals (each removal one full cycle) until two remain."""
    points = list(fatigue.reversals(history)[:-1])       # a closed loop of reversals
    cycles = []
    while len(points) > 2:
        n = len(points)
        i = min(range(n), key=lambda j: abs(points[(j + 1) % n] - points[j]))
        a, b = points[i], points[(i + 1) % n]
        cycles.append((abs(b - a), 0.5 * (a + b)))
        for j in sorted({i, (i + 1) % n}, reverse=True):
            points.pop(j)
    cycles.append((abs(points[1] - points[0]), 0.5 * (points[0] + points[1])))
    return sorted((round(r, 9), round(m, 9)) for r, m in cycles)


@pytest.mark.parametrize("seed", range(5))
def test_rainflow_counts_the_range_pairs_of_a_periodic_history(seed):
    history = np.random.default_rng(seed).normal(size=40).cumsum()
    counted = fatigue.rainflow(history)
    full = []
    for r, m, c in counted:
        full += [(round(r, 9), round(m, 9))] * int(round(2 * c))
    # half cycles of one range pair up into the full cycles of the closed loop
    assert sorted(full[::1]) == sorted(x for x in _range_pairs(history) for _ in (0, 1))


def test_astm_e1049_history():
    # ASTM E1049 Fig. 6's history as one period: its closed cycles have ranges 4, 3, 7 and 9
    counted = fatigue.rainflow(np.array([-2, 1, -3, 5, -1, 3, -4, 4, -2], float))
    assert sorted((r, c) for r, _, c in counted) == [(3, 1), (4, 1), (7, 1), (9, 0.5), (9, 0.5)]


def test_miner_damage_at_the_ends_of_the_sn_line():
    S_e, S_u = 500e6, 2000e6
    assert fatigue.miner_damage([(2 * 0.99 * S_e, 0.0, 1.0)], S_e, S_u, 1e7) == 0.0
    assert fatigue.miner_damage([(2 * S_e, 0.0, 1.0)], S_e, S_u, 1e7) == pytest.approx(1.0)
    assert fatigue.miner_damage([(2 * 0.9 * S_u, 0.0, 1.0)], S_e, S_u, 1e3) == pytest.approx(1.0)


def test_sizing_is_the_lightest_candidate_that_passes():
    theta = 1.0 * np.cos(np.linspace(0, 2 * np.pi, 400, endpoint=False))
    envelope = Envelope(0.035, offset=1.5e-3)
    part = springs.size("rotation_spring", "cantilever_rod", 5e-5, 0.0, theta, (-1.0, 1.0), envelope,
                        ("music_wire", "titanium_6al4v", "carbon_rod"), 2.0, 1e7)
    assert part.sized and part.passes and part.fatigue_safety_factor >= 2
    assert part.peak_stress <= part.allowable
    lighter = []
    for name in ("music_wire", "titanium_6al4v", "carbon_rod"):
        mat = material(name)
        for d in PREFERRED_DIAMETERS:
            dims = springs._geometry("cantilever_rod", mat, d, part.law["amplitude"], envelope, 1.0)
            if dims is None or dims["mass"] >= part.mass or not mat.diameter_range[0] <= d <= mat.diameter_range[1]:
                continue
            peak, allowable, factor, damage = springs._check("cantilever_rod", mat, d, dims, theta, 1e7)
            lighter.append(peak <= allowable and factor >= 2 and (damage is None or damage <= 1))
    assert not any(lighter)
    # an envelope too small for any rod, and a law the rod cannot give
    assert not springs.size("r", "cantilever_rod", 5e-5, 0, theta, (-1, 1), Envelope(1e-3, offset=1.5e-3),
                            ("music_wire",), 2.0, 1e7).sized
    hard = springs.size("r", "cantilever_rod", 1e-5, 1e-4, theta, (-1, 1), envelope, ("music_wire",), 2.0, 1e7)
    assert not hard.sized and hard.law["max_departure"] > springs.LAW_TOLERANCE


def test_tube_lock_and_acceptance_tables():
    block, added = tube_block(5e-5, 1.5e-3, 1.0e-3, "brass")
    L = block["dimensions"]["length_m"]
    assert MATERIALS["brass"].density * math.pi / 4 * (1.5e-3 ** 2 - 1e-3 ** 2) * L == pytest.approx(5e-5)
    # a thick tube about its axis: m (R^2 + r^2) / 2
    assert added["Jy"] == pytest.approx(5e-5 * ((0.75e-3) ** 2 + (0.5e-3) ** 2) / 2)
    phase = np.linspace(0, 2 * np.pi, 2000, endpoint=False)
    theta_r = 1.17 * np.cos(phase) + 0.05 * np.sin(40 * phase)      # ringing against the lock
    lock = lock_block(theta_r, 1.15, 0.2, "stop", 1e7)
    entries = sum(abs(theta_r[i]) >= 1.15 and abs(theta_r[i - 1]) < 1.15 for i in range(theta_r.size))
    assert lock["contacts_per_cycle"] == entries > 2
    assert lock["contacts"] == entries * 1e7
    assert lock["peak_contact_torque_N_m"] == pytest.approx(0.2 * (np.abs(theta_r).max() - 1.15))
    part = springs.Part("f", "torsion_bar", "music_wire", True, True, "", law={"amplitude": 0.01})
    rows = acceptance(part, (-1.0, 1.0), 0.01, 0.0, 4.0)
    assert len(rows) >= 5
    for row in rows:
        assert row["torque_N_m"] == pytest.approx(0.01 * math.radians(row["deflection_deg"]))
        assert row["high_N_m"] - row["low_N_m"] == pytest.approx(0.08 * abs(row["torque_N_m"]))


def test_parts_of_a_mechanism_and_an_elastic_band_reported_as_not_sized():
    phase = np.linspace(0, 2 * np.pi, 1000, endpoint=False)
    dense = [{"theta_e": 0.5 * np.cos(phase), "theta_f": 1.5 * np.sin(phase), "theta_r": 1.15 * np.tanh(5 * np.sin(phase))}]
    q = {"K_f1": 0.0086, "K_f2": 0.0, "K_r1": 5e-5, "K_r2": 0.0, "K_r3": 0.2, "m_pt": 5e-5}
    options = PartsOptions(SpringOptions("cantilever_rod", Envelope(0.035, offset=1.5e-3)),
                           SpringOptions("elastic_band", Envelope(0.025)), fatigue_safety_factor=2.0,
                           tube_diameters=(1.5e-3, 1e-3))
    out = parts(q, dense, 1.1345, "stop", options)
    assert set(out) == {"flap_spring", "rotation_spring", "lock", "pterostigma"}
    assert not out["flap_spring"]["sized"] and not out["flap_spring"]["passes"]
    assert len(out["flap_spring"]["acceptance"]) >= 5
    rod = out["rotation_spring"]
    assert rod["sized"] and rod["tolerances_pct"]["diameter_m"] == pytest.approx(5.0 / 4)
    assert rod["tolerances_pct"]["length_m"] == pytest.approx(5.0 / 3)
    assert out["lock"]["sized"] and out["lock"]["passes"]
    # the decoupled model (no rotation spring, its theta_r the instantaneous flip): the flap spring alone
    assert set(parts(q, dense, None, "stop", options)) == {"flap_spring", "pterostigma"}


INCH, KPSI, LBF_IN = 0.0254, 6.894757e6, 0.1129848


def test_shigleys_example_10_8_torsion_spring():
    """Shigley's Mechanical Engineering Design (10th ed.), Example 10-8: a stock helical torsion spring of
    0.072 in music wire, outside diameter 19/32 in, 4.25 body turns (its straight ends neglected). The book's
    results: S_ut = 201 kpsi in^m / d^0.145 = 294.4 kpsi (eq. 10-14, Table 10-4), S_y = 0.78 S_ut,
    C = 7.247 and K_i = 1.115 (eq. 10-43), the torque at yield M_y = pi d^3 S_y / (32 K_i) = 7.546 lbf in
    (eq. 10-44) and the rate k' = d^4 E / (10.8 D N) = 31.98 lbf in/turn with E = 28.5 Mpsi (eq. 10-51,
    Table 10-5 for this diameter): 0.236 turn at M_y. The catalog holds A in SI (2211 MPa mm^m, the
    table's rounding of 201 kpsi in^m: 0.25 % lower)."""
    mat = material("music_wire")
    d, outside = 0.072 * INCH, 19 / 32 * INCH
    assert mat.ultimate_strength(d) == pytest.approx(294.4 * KPSI, rel=3e-3)
    book = dataclasses.replace(mat, E=28.5e3 * KPSI, strength_A=201 * KPSI * (INCH * 1e3) ** 0.145)   # Pa mm^m
    assert book.ultimate_strength(d) == pytest.approx(294.4 * KPSI, rel=2e-4)
    rate = 31.98 * LBF_IN / (2 * math.pi)                                      # N m/rad
    dims = springs._geometry("helical_torsion_pair", book, d, rate, Envelope(0.05, max_outside_diameter=outside), 1.0)
    assert dims["mean_diameter_m"] / d == pytest.approx(7.247, abs=1e-3)
    assert dims["active_turns"] == pytest.approx(4.25, rel=1e-3)
    C = dims["mean_diameter_m"] / d
    assert (4 * C * C - C - 1) / (4 * C * (C - 1)) == pytest.approx(1.115, abs=5e-4)
    # at the book's yield torque the coil's bending stress is the static allowable 0.78 S_ut
    yield_angle = 7.546 * LBF_IN / rate
    assert yield_angle / (2 * math.pi) == pytest.approx(0.236, abs=5e-4)
    peak, allowable, _, _ = springs._check("helical_torsion_pair", book, d, dims, np.array([0.0, yield_angle, 0.0]), 1.0)
    assert allowable == pytest.approx(0.78 * 294.4 * KPSI, rel=2e-4)
    assert peak == pytest.approx(allowable, rel=1e-3)
