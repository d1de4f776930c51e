"""Progress as the CLI reports it: a bar on a terminal, the `thorax_ocp.progress` logger otherwise,
also from `Problem.solve` called as a library."""
import io
import logging

from cases import flap_problem

from thorax_ocp import ProgressReport


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_off_a_terminal_each_quarter_of_a_phase_is_logged(caplog):
    caplog.set_level(logging.INFO, logger="thorax_ocp.progress")
    with ProgressReport("case", stream=io.StringIO()) as report:
        for done in range(0, 101):
            report("continuation", done / 10, 10.0)
        report("verification", 3, 3)
    messages = [r.getMessage() for r in caplog.records if r.name == "thorax_ocp.progress"]
    continuation = [m for m in messages if "continuation" in m]
    assert len(continuation) == 1 + 4                   # started, 25, 50, 75 and 100 %
    assert [m for m in messages if "verification" in m][-1].startswith("case: verification 100 %")


def test_on_a_terminal_a_bar_is_drawn_and_nothing_logged(caplog):
    caplog.set_level(logging.INFO, logger="thorax_ocp.progress")
    stream = Terminal()
    with ProgressReport("case", stream=stream) as report:
        report("fit", 2, 8)
        report("fit", 8, 8)
    assert "fit:" in stream.getvalue() and "8/8" in stream.getvalue()
    assert [r for r in caplog.records if r.name == "thorax_ocp.progress"] == []


def test_problem_solve_reports_progress_by_default(tmp_path, caplog):
    caplog.set_level(logging.INFO, logger="thorax_ocp.progress")
    problem = flap_problem(tmp_path, {"variables": {"K_f1": {"lower": 0.002, "upper": 0.03}},
                                      "objective": {"kind": "max_lift"},
                                      "constraints": {"max_aero_power_W": 0.2}})
    outcome = problem.solve()
    assert outcome.success, outcome.message
    phases = {r.getMessage().split(": ")[1].split()[0] for r in caplog.records if r.name == "thorax_ocp.progress"}
    assert "codesign" in phases
    caplog.clear()
    assert problem.solve(progress=None).success
    assert [r for r in caplog.records if r.name == "thorax_ocp.progress"] == []
