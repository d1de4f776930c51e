"""The package's shape: no import circles between modules or packages (every import, those inside
functions included), a light top-level import, and a docstring for every public name and every
field of the result types (the API reference is generated from them)."""
import ast
import dataclasses
import importlib.util
import inspect
import subprocess
import sys

import pytest
from cases import ROOT

import thorax_ocp

SPEC = importlib.util.spec_from_file_location("import_graph", ROOT / "docs" / "import_graph.py")
import_graph = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(import_graph)
RESULT_TYPES = ("StudyOutcome", "OrbitResult", "SweepResult", "CodesignResult", "FitResult")


def test_the_graph_reads_imports_inside_functions(tmp_path):
    package = tmp_path / "thorax_ocp"
    (package / "inner").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "inner" / "__init__.py").write_text("")
    (package / "a.py").write_text("def f():\n    from thorax_ocp.inner import b\n")
    (package / "inner" / "b.py").write_text("from .. import a\n")
    graph = import_graph.module_imports(package)
    assert graph["thorax_ocp.a"] == {"thorax_ocp.inner", "thorax_ocp.inner.b"}
    assert graph["thorax_ocp.inner.b"] == {"thorax_ocp.a"}
    assert import_graph.cycles(graph) == [["thorax_ocp.a", "thorax_ocp.inner.b"]]


def test_no_module_imports_itself_through_others():
    graph = import_graph.module_imports()
    assert len(graph) > 40
    assert import_graph.cycles(graph) == []


def test_no_package_imports_itself_through_others():
    packages = import_graph.package_graph()
    assert {"problem", "model", "orbit", "continuation", "design", "calibration", "ensembles", "output",
            "studies"} <= set(packages)
    assert import_graph.cycles(packages) == []
    depth = import_graph.layers(packages)
    assert depth["model"] < depth["problem"] < depth["orbit"] < depth["continuation"] < depth["studies"]
    assert depth["studies"] < depth["api"] < depth["cli"]


def test_import_loads_neither_dask_nor_matplotlib():
    code = ("import sys, thorax_ocp; from thorax_ocp import Problem, StudyOutcome, ProblemError; "
            "print(' '.join(m for m in ('dask', 'distributed', 'matplotlib', 'pyarrow', 'yaml') if m in sys.modules))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert [m for m in loaded if m in ("dask", "distributed", "matplotlib")] == []


def test_public_names_resolve_and_have_docstrings():
    assert len(thorax_ocp.__all__) == len(set(thorax_ocp.__all__))
    missing = [name for name in thorax_ocp.__all__ if not inspect.getdoc(getattr(thorax_ocp, name))]
    assert missing == []
    with pytest.raises(AttributeError):
        thorax_ocp.no_such_name


def attribute_docstrings(cls) -> dict[str, str]:
    """Field -> the string literal right after its annotated assignment in the class body."""
    tree = ast.parse(inspect.getsource(cls))
    body = tree.body[0].body
    docs = {}
    for statement, following in zip(body, body[1:]):
        if (isinstance(statement, ast.AnnAssign) and isinstance(following, ast.Expr)
                and isinstance(following.value, ast.Constant) and isinstance(following.value.value, str)):
            docs[statement.target.id] = following.value.value.strip()
    return docs


@pytest.mark.parametrize("name", RESULT_TYPES)
def test_every_field_of_a_result_type_has_a_docstring(name):
    cls = getattr(thorax_ocp, name)
    fields = [f.name for f in dataclasses.fields(cls)]
    assert {"success"} <= set(fields) and inspect.getdoc(cls)
    documented = attribute_docstrings(cls)
    assert [f for f in fields if not documented.get(f)] == []
    for prop in ("status", "message"):
        assert prop in fields or isinstance(getattr(cls, prop, None), property)
    assert cls.__dataclass_params__.frozen
