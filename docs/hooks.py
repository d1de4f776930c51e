"""MkDocs hooks of the documentation site (mkdocs.yml): the Architecture page's figure is drawn from
the import graph before every build, the sweep summaries a page shows are written from the committed
results, and the committed figures of `results/` are published with the
pages that show them (a page links `../results/<figure>.png`, which resolves in the repository and,
rewritten here, on the site)."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import yaml
from mkdocs.structure.files import File

from thorax_ocp.output.sweep_summary import min_jump_of, summary_lines

ROOT = Path(__file__).resolve().parents[1]
#: sweep results whose command-line summary a page shows (docs/snippets/<name>.summary.txt)
SUMMARIES = ("sweep_case_b",)


def on_pre_build(config, **kwargs):
    spec = importlib.util.spec_from_file_location("import_graph", ROOT / "docs" / "import_graph.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.draw()
    for name in SUMMARIES:
        document = yaml.safe_load((ROOT / "results" / f"{name}.yaml").read_text())
        text = "".join(f"  {line}\n" for line in summary_lines(document["sweep"], min_jump_of(document)))
        path = ROOT / "docs" / "snippets" / f"{name}.summary.txt"
        if not path.exists() or path.read_text() != text:
            path.write_text(text)


def on_files(files, config, **kwargs):
    for figure in sorted((ROOT / "results").glob("*.png")):
        files.append(File(f"results/{figure.name}", str(ROOT), config["site_dir"], config["use_directory_urls"]))
    return files


def on_page_markdown(markdown, page, **kwargs):
    return markdown.replace("](../results/", "](results/")
