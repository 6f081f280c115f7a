"""The version lives in pyproject.toml; the citation and the changelog must agree with it."""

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
