"""MkDocs hooks of the documentation site (mkdocs.yml): the Architecture page's figure is drawn from
the import graph before every build, and the committed figures of `results/` are published with the
pages that show them (a page links `../results/<figure>.png`, which resolves in the repository and,
rewritten here, on the site)."""
from __future__ import annotations

import importlib.util
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]


def on_pre_build(config, **kwargs):
    spec = importlib.util.spec_from_file_location("import_graph", ROOT / "docs" / "import_graph.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.draw()


def on_files(files, config, **kwargs):
    for figure in sorted((ROOT / "results").glob("*.png")):
        files.append(File(f"results/{figure.name}", str(ROOT), config["site_dir"], config["use_directory_urls"]))
    return files


def on_page_markdown(markdown, page, **kwargs):
    return markdown.replace("](../results/", "](results/")
