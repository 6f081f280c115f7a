"""The version lives in pyproject.toml; the citation and the changelog must agree with it."""

import json
import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def test_citation_and_changelog_carry_the_pyproject_version():
    pyproject = (ROOT / "pyproject.toml").read_text()  # tomllib needs Python 3.11
    version = re.search(r'^version = "([^"]+)"', pyproject, flags=re.M).group(1)
    citation = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert str(citation["version"]) == version
    assert citation["license"] == "MIT" and (ROOT / "LICENSE").read_text().startswith("MIT")
    first = re.search(r"^## (\S+)", (ROOT / "CHANGELOG.md").read_text(), flags=re.M)
    assert first and first.group(1) == version, first


def test_release_references_carry_their_provenance_and_render_against_the_budget():
    """One reference file per release (benchmarks/reference/<version>.json) with the machine,
    commit and date the Performance page cites; the page says whether the run met the
    budget, from the file's numbers."""
    from stochgram.pipeline.docs import performance_page

    refs = sorted((ROOT / "benchmarks/reference").glob("*.json"))
    assert refs, "no release reference on main"
    for path in refs:
        ref = json.loads(path.read_text())
        assert ref["version"] == path.stem, path
        assert ref["cpu"]["model"] and ref["cpu"]["cores"] >= 1, path
        assert isinstance(ref["cpu"]["isa_flags"], list) and ref["commit"] and ref["date"]
        run = ref["workflow"]
        assert run["commit"] and run["jobs"] == sum(v["jobs"] for v in run["rules"].values())
        assert ref["suite"] and all(e["value"] > 0 for e in ref["suite"].values()), path
        page = performance_page(ref)
        verdict = "met" if run["wall_s"] <= 600 and run["job_wall_s"] <= 1000 else "not met"
        assert f"**{verdict}**" in page and f"{run['job_wall_s']:.0f} job wall-s" in page
    fast = {**ref, "workflow": {**run, "wall_s": 300.0, "job_wall_s": 500.0}}
    assert "**met**" in performance_page(fast)
