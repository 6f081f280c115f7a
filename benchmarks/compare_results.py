"""Compare two results trees file by file: the largest relative difference of each file.

For every JSON, CSV and NetCDF file under the first tree (benchmarks and logs excluded) it
prints the largest difference of a numeric value from the second tree's, relative to the
largest magnitude of that field in the first, and the field where it occurs; ``equal`` where
every value is the same, ``missing`` where the second tree lacks the file. The table is also
written, with the machine, commit and date, to the git-ignored ``benchmarks/records/``. Run times
(fields and columns whose names contain ``runtime`` or end in ``_s``) are skipped. A changed
string or flag counts as an infinite difference.

Run:  python benchmarks/compare_results.py OLD_RESULTS NEW_RESULTS
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
from provenance import write_record


def timing(name: str) -> bool:
    return "runtime" in name or name.endswith("_s")


def leaves(x, path=""):
    """(path, value) of every leaf of a JSON value; numeric lists as arrays."""
    if isinstance(x, dict):
        for k, v in x.items():
            yield from leaves(v, f"{path}.{k}")
    elif (
        isinstance(x, list)
        and x
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in x)
    ):
        yield path, np.asarray(x, dtype=float)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from leaves(v, f"{path}[{i}]")
    elif isinstance(x, (int, float)) and not isinstance(x, bool):
        yield path, np.asarray(float(x))
    else:
        yield path, x


def relative(a, b) -> float:
    """Largest |a - b| over the largest |a| (NaN in both places counts as equal)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return np.inf
    if a.size == 0:
        return 0.0
    both_nan = np.isnan(a) & np.isnan(b)
    same = (a == b) | both_nan
    if same.all():
        return 0.0
    with np.errstate(invalid="ignore"):
        d = np.where(same, 0.0, np.abs(a - b))
    finite = np.abs(a[np.isfinite(a)])
    scale = finite.max() if finite.size and finite.max() > 0 else 1.0
    return float(np.nanmax(np.where(np.isnan(d), np.inf, d)) / scale)


def fields(path: Path) -> dict:
    """Name -> value (array or other) of the comparable fields of one file."""
    if path.suffix == ".json":
        return dict(leaves(json.loads(path.read_text())))
    if path.suffix == ".csv":
        df = pd.read_csv(path)
        return {
            c: (df[c].to_numpy(float) if df[c].dtype.kind in "fi" else list(df[c])) for c in df
        }
    with xr.open_dataset(path) as ds:
        return {v: ds[v].values for v in ds.data_vars if ds[v].dtype.kind in "fi"}


def compare(old: Path, new: Path) -> str:
    a, b = fields(old), fields(new)
    worst, where = 0.0, ""
    for name, va in a.items():
        if timing(name.rsplit(".", 1)[-1]):
            continue
        vb = b.get(name)
        if isinstance(va, np.ndarray):
            r = relative(va, vb) if isinstance(vb, np.ndarray) else np.inf
        else:
            r = 0.0 if va == vb else np.inf
        if r > worst:
            worst, where = r, name
    return "equal" if worst == 0 else f"{worst:.2e} {where}"


def main(old: str, new: str) -> None:
    old_root, new_root = Path(old), Path(new)
    table = {}
    for path in sorted(old_root.rglob("*")):
        rel = path.relative_to(old_root)
        if rel.parts[0] in ("benchmarks", "logs") or path.suffix not in (".json", ".csv", ".nc"):
            continue
        other = new_root / rel
        table[str(rel)] = compare(path, other) if other.exists() else "missing"
        print(f"{str(rel):55s} {table[str(rel)]}")
    paths = {"old": str(old_root.resolve()), "new": str(new_root.resolve())}
    record = write_record("compare_results", {**paths, "files": table})
    print(f"record: {record}", file=sys.stderr)  # stdout stays the table (scripts parse it)


if __name__ == "__main__":
    main(*sys.argv[1:3])
