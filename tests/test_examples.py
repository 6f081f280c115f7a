"""The examples and the README's library snippet run, and their results hold."""

import re
import runpy
from pathlib import Path

import numpy as np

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


def test_readme_library_snippet_runs(capsys):
    text = (ROOT / "README.md").read_text()
    section = text.split("## Using the library on your own system", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, flags=re.S).group(1)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    W = namespace["W"]
    assert W.dims == ("build", "row", "col") and np.all(np.isfinite(W.values))
    assert capsys.readouterr().out.strip()
