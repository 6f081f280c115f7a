"""Sphinx configuration of stochgram's documentation (build: see the README).

Build: ``sphinx-build -W -b html docs docs/_build/html`` (the README's command).

The results pages are rendered by the workflow (rule ``docs_results``) into
``results/docs/``; they and the figures they show are copied into ``docs/results/`` here,
so that the site shows the numbers of the run it was built next to. Without a run, the
results page says how to make them. ``STOCHGRAM_RESULTS`` points at another results folder.
The Performance page's figures are rendered here from the newest release reference,
``benchmarks/reference/<version>.json``.
"""

import json
import os
import re
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT / "workflow"))

project = "stochgram"
from stochgram.pipeline.provenance import checkout_version  # noqa: E402

version = release = checkout_version(ROOT)
author = "the stochgram maintainers"
copyright = "2026, " + author

extensions = [
    "myst_parser",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "sphinx_gallery.gen_gallery",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
myst_enable_extensions = ["dollarmath"]
autosummary_generate = True
# a package documents what it defines; its re-exports are documented in their own modules
autodoc_default_options = {"members": True, "undoc-members": False, "ignore-module-all": True}
autodoc_typehints = "none"  # the numpydoc sections give the types
numpydoc_show_class_members = False
numpydoc_xref_param_type = False
exclude_patterns = ["_build", "results/performance_reference.md"]  # included by performance.md
#: STOCHGRAM_DOCS_NO_API=1 leaves the API reference out (the tests' quick build of the pages
#: rendered from a run; the full build, README and .ci/run, has it).
NO_API = os.environ.get("STOCHGRAM_DOCS_NO_API") == "1"
if NO_API:
    exclude_patterns += ["api.md", "api"]
#: The gallery: every script of examples/ is run at build time and shown with its output and
#: figures (STOCHGRAM_DOCS_NO_API=1 builds it without running them: the tests run them).
sphinx_gallery_conf = {
    "examples_dirs": str(ROOT / "examples"),
    "gallery_dirs": "gallery",
    "filename_pattern": r"\.py$",
    "plot_gallery": "False" if NO_API else "True",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "write_computation_times": False,
}
html_theme = "furo"
html_title = f"stochgram {version}"

RESULTS = Path(os.environ.get("STOCHGRAM_RESULTS", ROOT / "results"))
GENERATED = HERE / "results"


def _performance_reference() -> None:
    """Render the newest ``benchmarks/reference/<version>.json`` for the Performance page."""
    from stochgram.pipeline.docs import newest_reference, performance_page

    newest = newest_reference(ROOT / "benchmarks" / "reference")
    text = (
        performance_page(json.loads(newest.read_text()))
        if newest
        else "No release reference in `benchmarks/reference/` yet.\n"
    )
    (GENERATED / "performance_reference.md").write_text(text)


def _copy_results() -> list[str]:
    """Copy the rendered pages and their figures; return the pages' names."""
    shutil.rmtree(GENERATED, ignore_errors=True)
    (GENERATED / "figures").mkdir(parents=True)
    _performance_reference()
    pages = sorted((RESULTS / "docs").glob("*.md"))
    if not pages:
        return []
    for page in pages:
        text = page.read_text()
        shutil.copy2(page, GENERATED / page.name)
        for name in re.findall(r"figures/([\w.-]+\.png)", text):
            shutil.copy2(RESULTS / "figures" / name, GENERATED / "figures" / name)
    return [p.stem for p in pages]


RESULT_PAGES = _copy_results()


def _results_toc(app, docname, source):
    """The results page lists the rendered pages, or says how to render them."""
    if docname == "index" and NO_API:
        source[0] = source[0].replace("\napi\n", "\n")
    if docname != "results":
        return
    if RESULT_PAGES:
        entries = "\n".join(f"results/{p}" for p in RESULT_PAGES)
        source[0] += f"\n```{{toctree}}\n:maxdepth: 1\n\n{entries}\n```\n"
    else:
        source[0] += (
            "\n```{note}\nNo results next to this checkout yet: `snakemake -j2` (or "
            "`snakemake -j2 --configfile config/quick.yaml` for the tiny variant) renders "
            "them into `results/docs/`, then rebuild the site.\n```\n"
        )


def setup(app):
    app.connect("source-read", _results_toc)
