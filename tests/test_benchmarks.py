"""The benchmark tools' own contracts: records carry their provenance, and the comparison's
standard output is only its table (scripts/slurm_smoke.sh parses it)."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from provenance import ISA_FLAGS, provenance, write_record  # noqa: E402


def test_a_record_carries_the_machine_commit_and_date(tmp_path):
    path = write_record("unit", {"figure": 1.5}, folder=tmp_path)
    rec = json.loads(path.read_text())
    prov = rec["provenance"]
    assert rec["figure"] == 1.5 and path.parent == tmp_path and path.name.startswith("unit_")
    assert prov["cpu"]["cores"] >= 1 and prov["date"] and prov["version"]
    assert prov["cpu"]["isa_flags"] is None or set(prov["cpu"]["isa_flags"]) <= set(ISA_FLAGS)
    assert not list(tmp_path.glob("*.tmp"))  # written atomically
    assert provenance(probe=False).keys() <= prov.keys() | {"speed_probe_s"}


def test_the_comparison_prints_only_its_table_on_stdout(tmp_path):
    for name, value in (("old", 1.0), ("new", 1.0 + 1e-3)):
        (tmp_path / name).mkdir()
        pd.DataFrame({"a": [1.0, 2.0]}).to_csv(tmp_path / name / "same.csv", index=False)
        pd.DataFrame({"a": [value, 2.0]}).to_csv(tmp_path / name / "moved.csv", index=False)
    (tmp_path / "old" / "gone.json").write_text('{"x": 1}')
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks/compare_results.py"), "old", "new"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
        env={"PATH": "/usr/bin:/bin", "STOCHGRAM_RECORDS": str(tmp_path / "records")},
    )
    rows = dict(line.split(maxsplit=1) for line in out.stdout.strip().splitlines())
    assert rows == {"gone.json": "missing", "moved.csv": "5.00e-04 a", "same.csv": "equal"}
    assert "record:" in out.stderr and len(list((tmp_path / "records").glob("*.json"))) == 1
