"""The repository stands alone: modules of bounded size, no path outside it, links that resolve,
the README's commands the ones CI runs, C sources as files."""
import re
import subprocess
from pathlib import Path

import pytest
from cases import ROOT

MAX_MODULE_LINES = 600
#: what would point outside the repository: the contract files and the paths around it
OUTSIDE = re.compile("|".join([r"\.\./" + "shared", "shared" + "/spec", r"\bMODEL\.md", r"\bFORMATS\.md"]))


def tracked(*patterns: str) -> list[Path]:
    try:
        names = subprocess.run(["git", "ls-files", *patterns], cwd=ROOT, capture_output=True, text=True,
                               check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return [ROOT / name for name in names if (ROOT / name).is_file()]


def text_files() -> list[Path]:
    return [p for p in tracked() if p.suffix not in {".png", ".so", ".parquet"}]


def test_modules_are_small():
    sizes = {p.relative_to(ROOT).as_posix(): len(p.read_text().splitlines())
             for p in (ROOT / "src" / "thorax_ocp").rglob("*.py")}
    assert {name: n for name, n in sizes.items() if n > MAX_MODULE_LINES} == {}


def test_no_file_points_outside_the_repository():
    offenders = [p.relative_to(ROOT).as_posix() for p in text_files()
                 if p.name != "test_house.py" and OUTSIDE.search(p.read_text(errors="replace"))]
    assert offenders == []


def test_no_development_history_in_files():
    journal = re.compile(r"\bsessions?\b", re.IGNORECASE)
    offenders = [p.relative_to(ROOT).as_posix() for p in text_files()
                 if p.name != "test_house.py" and journal.search(p.read_text(errors="replace"))]
    assert offenders == []


def test_links_of_the_docs_resolve():
    broken = []
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text()):
            if "://" not in target and not (page.parent / target).exists():
                broken.append(f"{page.name}: {target}")
    assert broken == []


def test_readme_is_the_users_document_and_ci_runs_its_commands():
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 250
    blocks = re.findall(r"```bash\n(.*?)\n```", readme, re.DOTALL)
    install, tests = blocks[0].strip(), blocks[1].strip()
    ci = (ROOT / ".ci" / "run").read_text()
    assert "pip install --quiet -e '.[test,docs]'" in ci and "thorax-ocp solve" in install
    assert "mkdocs build --strict" in ci
    assert tests.replace(".venv/bin/", "") in ci.replace(".venv/bin/", "")


def test_c_sources_are_files():
    """Hand-written C lives in .c files of the package, not in Python strings."""
    sources = list((ROOT / "src" / "thorax_ocp").rglob("*.c"))
    assert sources
    in_strings = [p.name for p in (ROOT / "src" / "thorax_ocp").rglob("*.py")
                  if re.search(r"#include <\w+\.h>\s*\n.*\{", p.read_text()) and "batched_source" not in p.read_text()]
    assert in_strings == []
