"""The sweep summary puts the physical features first and folds the lock's micro-folds and the points
CVODES does not confirm into one line each; the figure marks them apart."""
import numpy as np

from thorax_ocp.output.plots import frequency_response
from thorax_ocp.output.sweep_summary import classify, summary_lines


def point(kind, parameter, confirmed=True, stepped_over=False):
    return {"kind": kind, "parameter": parameter, "confirmed_by_cvodes": confirmed, "stepped_over": stepped_over,
            "stroke_amplitude_deg": 60.0 + parameter, "mean_lift_gf": 3.0, "aero_power_W": 0.1,
            "between_points": [0, 1]}


def sweep_document():
    return {"parameter": "frequency_hz",
            "special_points": [point("fold", 12.1), point("fold", 12.11), point("fold", 19.4),
                               point("neimark_sacker", 12.105), point("fold", 13.4, stepped_over=True),
                               point("period_doubling", 14.0, confirmed=False)],
            "micro_folds": [{"from": 12.09, "to": 12.12, "reason": "micro_fold", "sweep": "increasing",
                             "span_deg": 0.4},
                            {"from": 12.08, "to": 12.115, "reason": "micro_fold", "sweep": "decreasing",
                             "span_deg": 1.2}],
            "jumps": [{"direction": "down", "parameter": 19.4, "sweep": "increasing", "at": "fold",
                       "from_stroke_amplitude_deg": 76.0, "to_stroke_amplitude_deg": 23.0}],
            "hysteresis_band": [[18.7, 19.4]], "gaps": [], "unstable_stretches": [],
            "peaks": {"stroke_amplitude": {"value_deg": 80.0, "parameter": 16.0}}, "pieces": []}


def test_folds_inside_micro_fold_spans_are_told_apart():
    features = classify(sweep_document())
    assert sorted(p["parameter"] for p in features.micro_folds) == [12.1, 12.11]
    assert sorted((p["kind"], p["parameter"]) for p in features.physical) == [("fold", 19.4),
                                                                              ("neimark_sacker", 12.105)]
    assert sorted(p["parameter"] for p in features.unconfirmed) == [13.4, 14.0]
    assert len(features.micro_spans) == 2


def test_summary_lists_physical_features_then_one_line_each_for_micro_folds_and_unconfirmed():
    lines = summary_lines(sweep_document())
    assert lines[0].startswith("jump")
    assert len(lines) == 1 + 1 + 2 + 1 + 2           # jump, band, two physical points, peak, two summary lines
    micro, unconfirmed = lines[-2], lines[-1]
    assert micro.startswith("micro-folds: 2 ") and "12.08-12.12" in micro and "1.20 deg" in micro
    assert unconfirmed.startswith("not confirmed by CVODES: 2 ") and "13.4-14" in unconfirmed
    assert not any("13.4 Hz:" in line for line in lines[:-1])


def test_many_physical_points_get_one_line_a_kind():
    document = sweep_document()
    document["special_points"] = [point("branch_point", 5 + 0.1 * k) for k in range(12)]
    document["micro_folds"] = []
    lines = summary_lines(document)
    assert [line.split(" at ")[0] for line in lines if "branch point" in line] == ["12 branch points"]


def test_figure_draws_a_document_with_every_kind_of_point():
    document = sweep_document()
    n = 5
    document["name"] = "synthetic"
    document["orbits"] = [{"parameter": 10.0 + k, "stable": k != 2, "verification": {"status": "verified"},
                           "metrics": {"stroke_amplitude_deg": 60.0 + k, "mean_lift_gf": 3.0 + k,
                                       "aero_power_W": 0.1 * k}} for k in range(n)]
    document = {"name": "synthetic", "orbits": document.pop("orbits"), "sweep": document}
    png = frequency_response([document])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and np.frombuffer(png, np.uint8).size > 10_000


def test_a_small_s_shape_is_a_micro_fold_but_a_jump_fold_is_physical():
    """Folds that are neighbours along the branch and whose stroke amplitudes differ by less than the
    jump threshold bound an S a bench sweep steps over; the fold a bench sweep jumps at stays."""
    folds = [dict(point("fold", 19.4376), stroke_amplitude_deg=76.46, between_points=[40, 41]),
             dict(point("fold", 19.4314), stroke_amplitude_deg=74.38, between_points=[42, 43]),
             dict(point("fold", 18.7072), stroke_amplitude_deg=36.96, between_points=[82, 83]),
             dict(point("fold", 18.7762), stroke_amplitude_deg=43.56, between_points=[86, 87])]
    sweep = {**sweep_document(), "special_points": folds, "micro_folds": [],
             "jumps": [{"parameter": 19.4376, "at": "fold", "direction": "down", "sweep": "increasing",
                        "from_stroke_amplitude_deg": 76.8, "to_stroke_amplitude_deg": 23.3}]}
    features = classify(sweep, min_jump_deg=5.0)
    assert [p["parameter"] for p in features.micro_folds] == [19.4314]
    assert sorted(p["parameter"] for p in features.physical) == [18.7072, 18.7762, 19.4376]
    assert [p["parameter"] for p in classify(sweep, min_jump_deg=7.0).micro_folds] == [19.4314, 18.7072, 18.7762]
