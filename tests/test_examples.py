"""Every code example runs as written: the Python blocks of the README and the docs as scripts,
examples/*.py, the study sections shown in YAML as parts of a valid problem file, and the sweep
summary the docs show as the one the committed result gives."""
import os
import re
import subprocess
import sys

import pytest
import yaml

from cases import ROOT
from thorax_ocp.output.sweep_summary import min_jump_of, summary_lines
from thorax_ocp.problem.schema import parse_problem

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def blocks(language: str) -> list[tuple[str, str]]:
    """(page name, code) of every fenced block of `language`, each distinct block once."""
    found = {}
    for page in PAGES:
        for code in re.findall(rf"^```{language}\n(.*?)^```", page.read_text(), re.DOTALL | re.MULTILINE):
            found.setdefault(code, page.name)
    return [(name, code) for code, name in found.items()]


def run_script(path, cwd, *args, timeout=900):
    return subprocess.run([sys.executable, str(path), *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, "MPLBACKEND": "Agg"})


PYTHON_BLOCKS = blocks("python")


@pytest.mark.slow
@pytest.mark.parametrize("page, code", PYTHON_BLOCKS, ids=[f"{name}-{i}" for i, (name, _) in enumerate(PYTHON_BLOCKS)])
def test_python_block_runs_as_a_script(page, code, tmp_path):
    (tmp_path / "problems").symlink_to(ROOT / "problems")
    script = tmp_path / "example.py"
    script.write_text(code)
    done = run_script(script, tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    if "print(" in code:
        assert done.stdout.strip()
    if "my_results" in code:
        assert any((tmp_path / "my_results").glob("*.yaml"))


def test_every_page_with_python_has_its_blocks_found():
    assert len(PYTHON_BLOCKS) >= 3
    assert all("__main__" in code for _, code in PYTHON_BLOCKS if "solve(" in code)


def test_flap_torque_limit_example_runs(tmp_path):
    done = run_script(ROOT / "examples" / "flap_torque_limit.py", tmp_path, "--out", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr[-3000:]
    assert [line.split(":")[0].strip() for line in done.stdout.splitlines() if "K_f1 =" in line] == ["free", "limited"]
    assert any((tmp_path / "out").glob("*.yaml"))


@pytest.mark.slow
def test_upstroke_lift_example_runs(tmp_path):
    done = run_script(ROOT / "examples" / "upstroke_lift.py", tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "upstroke lift (lower)" in done.stdout          # the requirement binds


def test_make_fit_data_writes_the_shipped_measurements(tmp_path):
    """The example marches the shipped paper-lock fit's data again, to the byte (its 4 frequencies: the
    12 of fit_synthetic_b take 25 s and run the same code)."""
    out = tmp_path / "fit.csv"
    done = run_script(ROOT / "examples" / "make_fit_data.py", tmp_path, "--problem", "fit_paper_lock_a",
                      "--out", str(out))
    assert done.returncode == 0, done.stderr[-3000:]
    assert out.read_bytes() == (ROOT / "problems" / "data" / "fit_paper_lock_a.csv").read_bytes()


STUDY_BLOCKS = [(name, code) for name, code in blocks("yaml") if code.startswith("study:")]


@pytest.mark.parametrize("page, code", STUDY_BLOCKS, ids=[f"{name}-{i}" for i, (name, _) in enumerate(STUDY_BLOCKS)])
def test_study_block_is_a_valid_study_section(page, code):
    data = yaml.safe_load((ROOT / "problems" / "delaware_case_a.yaml").read_text())
    data["study"] = yaml.safe_load(code)["study"]
    spec = parse_problem(data)
    assert spec.study.kind == data["study"]["kind"]


def test_docs_sweep_summary_is_the_committed_results():
    shown = (ROOT / "docs" / "snippets" / "sweep_case_b.summary.txt").read_text().splitlines()
    document = yaml.safe_load((ROOT / "results" / "sweep_case_b.yaml").read_text())
    assert [line.strip() for line in shown] == summary_lines(document["sweep"], min_jump_of(document))


def test_included_files_exist():
    for page in PAGES:
        for path in re.findall(r'^--8<-- "([^"]+)"', page.read_text(), re.MULTILINE):
            assert (ROOT / path).is_file(), f"{page.name}: {path}"


ARGPARSE_BENCHMARKS = sorted(p.name for p in (ROOT / "benchmarks").glob("*.py") if "argparse" in p.read_text())


@pytest.mark.parametrize("name", ARGPARSE_BENCHMARKS)
def test_benchmark_imports_resolve(name, tmp_path):
    """Each benchmark starts (its imports resolve on the new package paths): `--help` only, no timing."""
    done = run_script(ROOT / "benchmarks" / name, tmp_path, "--help", timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.startswith("usage:")


def test_every_thorax_ocp_import_of_scripts_resolves():
    """Benchmarks and examples import thorax_ocp only by paths and names that exist."""
    import ast
    import importlib
    import importlib.util

    missing = []
    for script in sorted([*(ROOT / "benchmarks").glob("*.py"), *(ROOT / "examples").glob("*.py")]):
        for node in ast.walk(ast.parse(script.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("thorax_ocp"):
                module = importlib.import_module(node.module)
                missing += [f"{script.name}: {node.module}.{a.name}" for a in node.names if not hasattr(module, a.name)
                            and importlib.util.find_spec(f"{node.module}.{a.name}") is None]
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.startswith("thorax_ocp") and importlib.util.find_spec(alias.name) is None:
                        missing.append(f"{script.name}: {alias.name}")
    assert missing == []
