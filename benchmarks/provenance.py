"""Where a benchmark figure came from: the machine, the commit, the date, the machine's speed.

Every benchmark that writes a record writes it through :func:`write_record`, into
``benchmarks/records/`` (git-ignored: records are kept with the issues and on the
``benchmark-records`` branch, not on main), with :func:`provenance` inside the file. One
reference file per release stays in the tree (``benchmarks/reference/<version>.json``,
written by ``benchmarks/reference.py``); the docs' Performance page is rendered from it.
"""

from __future__ import annotations

import datetime as dt
import os
import platform
import re
import subprocess
import time
from pathlib import Path

from stochgram.io import write_json
from stochgram.pipeline.provenance import checkout_version

ROOT = Path(__file__).resolve().parent.parent
#: Where records go: benchmarks/records/ (git-ignored), or $STOCHGRAM_RECORDS if set.
RECORDS = Path(os.environ.get("STOCHGRAM_RECORDS", ROOT / "benchmarks" / "records"))
#: The instruction-set flags that change this code's speed (NumPy's and numba's kernels).
ISA_FLAGS = ("sse4_2", "avx", "avx2", "fma", "avx512f", "avx512dq", "avx512vl")


def cpu() -> dict:
    """CPU model, logical core count and the :data:`ISA_FLAGS` present (Linux ``/proc``;
    on other systems the model is :func:`platform.processor` and the flags are unknown)."""
    info = {"model": platform.processor() or platform.machine(), "cores": os.cpu_count()}
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return {**info, "isa_flags": None}
    model = re.search(r"^model name\s*:\s*(.+)$", text, re.M)
    flags = re.search(r"^flags\s*:\s*(.+)$", text, re.M)
    have = set(flags.group(1).split()) if flags else set()
    return {
        **info,
        "model": model.group(1).strip() if model else info["model"],
        "isa_flags": [f for f in ISA_FLAGS if f in have],
    }


def commit() -> str | None:
    """The checkout's commit (with ``-dirty`` if the work tree differs), or None outside git."""
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--abbrev=12"],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        )
    except (OSError, subprocess.CalledProcessError):
        return None
    return out.stdout.strip()


def version() -> str:
    """This checkout's version (:func:`stochgram.pipeline.provenance.checkout_version`)."""
    return checkout_version(ROOT)


#: The probe: 3e7 additions at module scope (global names, as in a script run by itself).
PROBE = "s = 0\nfor i in range(30_000_000):\n    s += i\n"


def speed_probe_s() -> float:
    """CPU seconds of :data:`PROBE`, a fixed pure-Python loop: the machine's speed at the
    moment (it drifts by 20 % and more between sessions here), so that figures from two
    sessions can be scaled."""
    code = compile(PROBE, "<speed probe>", "exec")
    t = time.process_time()
    exec(code, {})
    return round(time.process_time() - t, 2)


def provenance(probe: bool = True) -> dict:
    """Machine, commit, version and UTC date of a figure (and the speed probe if asked)."""
    out = {
        "version": version(),
        "commit": commit(),
        "date": dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"),
        "cpu": cpu(),
        "python": platform.python_version(),
    }
    if probe:
        out["speed_probe_s"] = speed_probe_s()
    return out


def write_record(stem: str, payload: dict, folder: Path = RECORDS) -> Path:
    """Write ``payload`` with its :func:`provenance` as JSON to
    ``folder/<stem>_<version>_<UTC stamp>.json`` (the folder is git-ignored); return the path."""
    prov = provenance(probe=False)
    stamp = prov["date"].replace(":", "").replace("+0000", "Z")
    path = Path(folder) / f"{stem}_{prov['version']}_{stamp}.json"
    write_json({"provenance": prov, **payload}, path)  # atomic; makes the folder
    return path
