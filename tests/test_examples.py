"""The examples and the README's library snippet run, and their results hold."""

import re
import runpy
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_cantilever_example_chooses_gauges_within_its_certificate():
    example = runpy.run_path(str(ROOT / "examples/cantilever_strain_gauges.py"))
    out = example["main"](builds=12)
    best = out["exhaustive"].cost
    for name, res in out.items():
        assert res.bound is not None and res.bound <= best * (1 + 1e-9), name
        assert res.cost >= best * (1 - 1e-12), name
        assert len(set(res.outputs)) == 3
    assert out["relaxation"].gap < 0.1


@pytest.mark.parametrize("page", ["README.md", "docs/usage.md"])
def test_every_python_block_of_the_readme_and_the_usage_page_runs(page, capsys):
    """All blocks, in order, each in a fresh namespace: a block that needs another's names
    fails here (the quickstart is copied block by block)."""
    text = (ROOT / page).read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 2, page
    for k, code in enumerate(blocks):
        namespace: dict = {}
        exec(compile(code, f"{page}, block {k + 1}", "exec"), namespace)
        assert capsys.readouterr().out.strip(), (page, k)  # each block prints its result


def test_quickstart_gramian_and_selection_hold():
    text = (ROOT / "README.md").read_text()
    first, second = re.findall(r"```python\n(.*?)```", text, flags=re.S)[:2]
    ns: dict = {}
    exec(compile(first, "README.md, block 1", "exec"), ns)
    W = ns["W"]
    assert W.dims == ("build", "row", "col") and np.all(np.isfinite(W.values))
    ns = {}
    exec(compile(second, "README.md, block 2", "exec"), ns)
    res = ns["res"]
    assert len(res.outputs) == 2 and res.bound <= res.cost * (1 + 1e-9) and res.gap < 1e-3
