"""The co-design's closed-form part limits (`parts.limits`) against the rainflow check of the sized
part (`parts.springs`): every candidate of every form, over histories whose extremes the limits see."""
import numpy as np
import pytest

from thorax_ocp.parts import limits, springs
from thorax_ocp.parts.materials import SPRING_MATERIALS

T = np.linspace(0, 2 * np.pi, 4001)[:-1]
DEG = np.pi / 180
ROD = springs.Envelope(0.035, offset=1.5e-3)
CASES = {   # form, K1, K2, deflection history (a harmonic added: extremes not half a period apart), envelope
    "rod, softening law, mean up": ("cantilever_rod", 2e-4, -1e-5, 60 * DEG * np.sin(T) + 5 * DEG * np.sin(2 * T + 0.3)
                                    + 4 * DEG, ROD),
    "rod, mean down": ("cantilever_rod", 2e-4, 0.0, 40 * DEG * np.sin(T) - 8 * DEG, ROD),
    "rod, one-sided": ("cantilever_rod", 2e-4, 0.0, 20 * DEG * np.sin(T) + 25 * DEG, ROD),
    "bar, rotation spring": ("torsion_bar", 2e-4, 1e-5, 60 * DEG * np.sin(T) + 10 * DEG, springs.Envelope(0.035)),
    "bar, flap spring, mean down": ("torsion_bar", 8e-3, 1e-3, 20 * DEG * np.sin(T) - 3 * DEG,
                                    springs.Envelope(0.025, 0.004)),
    "coil pair": ("helical_torsion_pair", 8e-3, 1e-3, 20 * DEG * np.sin(T) + 2 * DEG + 3 * DEG * np.cos(3 * T),
                  springs.Envelope(0.025, max_outside_diameter=8e-3)),
}


@pytest.mark.parametrize("case", CASES)
def test_the_limits_give_each_candidates_rainflow_factor_peak_stress_and_envelope(case):
    form, K1, K2, theta, envelope = CASES[case]
    span = (theta.min(), theta.max())
    law = springs.fitted_law(form, K1, K2, span)
    found = springs.candidates(form, law, theta, span, envelope, SPRING_MATERIALS, 1e7)
    assert len(found) >= 5
    limit = limits.SpringLimit("flap_spring", form, envelope, 2.0, tuple(SPRING_MATERIALS))
    for part in found:
        values = limits.factors(limit, K1, K2, *span, limits.constants(form, part))
        assert values["fatigue_safety_factor"] == pytest.approx(part.fatigue_safety_factor, rel=1e-9)
        assert values["static_stress"] == pytest.approx(part.peak_stress / part.allowable, rel=1e-9)
        dims = part.dimensions
        if form == "helical_torsion_pair":      # the body length and the two turns a coil needs
            share = max((dims["active_turns"] + 1) * part.diameter / envelope.max_length, 2 / dims["active_turns"])
        else:
            share = dims["length_m"] / envelope.max_length
            if envelope.min_length:
                share = max(share, envelope.min_length / dims["length_m"])
        assert values["envelope"] >= share * (1 - 1e-12) and values["envelope"] <= 1


def test_a_part_of_factor_one_or_more_does_no_miner_damage():
    form, K1, K2, theta, envelope = CASES["rod, softening law, mean up"]
    span = (theta.min(), theta.max())
    found = springs.candidates(form, springs.fitted_law(form, K1, K2, span), theta, span, envelope,
                               SPRING_MATERIALS, 1e7)
    metals = [c for c in found if c.miner_damage is not None]
    assert any(c.fatigue_safety_factor < 1 for c in metals) and any(c.fatigue_safety_factor >= 1 for c in metals)
    for part in metals:
        assert (part.miner_damage == 0) == (part.fatigue_safety_factor >= 1)
