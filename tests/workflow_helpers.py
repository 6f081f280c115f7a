"""Helpers of the workflow tests: scratch copies of the project, Snakemake as a subprocess,
dry-run plans, and the quick run shared by every test (and every xdist worker) of a
session."""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
QUICK = ("--configfile", "config/quick.yaml")


def copy_project(dest: Path) -> Path:
    """The tracked parts of the project, copied to ``dest`` (a second clone)."""
    dest.mkdir(parents=True, exist_ok=True)
    for item in ("Snakefile", "pyproject.toml", "workflow", "scripts", "config", "profiles"):
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, dest / item)
    return dest


def snakemake_command(*args) -> list[str]:
    return [sys.executable, "-m", "snakemake", "--cores", "2", *args]


def snakemake(cwd, *args, check=True):
    cmd = snakemake_command(*args)
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"{cmd} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def dry_run(cwd, *args) -> str:
    """The output of ``snakemake -n`` in ``cwd``, run in this process.

    A dry run changes no file but the code stamps, so it need not be a subprocess: in
    process it takes 0.3 s instead of 2 s (no interpreter start, Snakemake's imports and the
    library's module parses cached). The working directory, the environment and sys.path,
    which the workflow sets for its jobs, are restored afterwards.
    """
    from snakemake.cli import main

    env, path, here = dict(os.environ), list(sys.path), os.getcwd()
    out = io.StringIO()
    code = 0
    try:
        os.chdir(cwd)
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            try:
                main(["-n", "--cores", "2", *args])
            except SystemExit as exc:
                code = exc.code
    finally:
        os.chdir(here)
        os.environ.clear()
        os.environ.update(env)
        sys.path[:] = path
    if code:
        raise AssertionError(f"snakemake -n {' '.join(args)} failed ({code}):\n{out.getvalue()}")
    return out.getvalue()


def planned(cwd, *args) -> dict[str, int]:
    """Job counts per rule of a dry run ({} when nothing is to be done)."""
    text = dry_run(cwd, *args)
    if "Nothing to be done" in text:
        return {}
    block = text.split("Job stats:", 1)[1]
    counts = {}
    for line in block.splitlines()[3:]:
        m = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if not m:
            break
        counts[m.group(1)] = int(m.group(2))
    counts.pop("total", None)
    return counts


class SharedQuickRun:
    """The quick config run once per test session in a folder that every xdist worker sees.

    The first worker to call :meth:`start` claims the folder (an exclusive create of its
    marker) and starts the run in the background, so that it proceeds while the workers run
    the unit tests; :meth:`result` waits for the run's exit code. Tests must not run
    Snakemake in the shared folder: they copy it first.
    """

    def __init__(self, base: Path):
        self.root = base / "quick_run"
        self.claim = base / "quick_run.claimed"
        self.rc = base / "quick_run.rc"
        self.log = base / "quick_run.log"
        self.proc: subprocess.Popen | None = None

    def start(self) -> None:
        try:
            os.close(os.open(self.claim, os.O_CREAT | os.O_EXCL))
        except FileExistsError:
            return  # another worker runs it
        try:
            copy_project(self.root)
            cmd = " ".join(snakemake_command(*QUICK))
            rc = f"echo $? > {self.rc}.tmp; mv {self.rc}.tmp {self.rc}"
            script = f"{cmd} > {self.log} 2>&1; {rc}"
            self.proc = subprocess.Popen(["sh", "-c", script], cwd=self.root)
        except BaseException as err:  # the waiting workers must not wait for ever
            self.log.write_text(f"the quick run did not start: {err!r}")
            self.rc.write_text("not started")
            raise

    def result(self, timeout: float = 900) -> Path:
        self.start()
        deadline = time.monotonic() + timeout
        while not self.rc.exists():
            if time.monotonic() > deadline:
                raise TimeoutError(f"the shared quick run did not finish in {timeout} s")
            time.sleep(0.2)
        if self.rc.read_text().strip() != "0":
            raise AssertionError(f"the shared quick run failed:\n{self.log.read_text()[-5000:]}")
        return self.root

    def close(self) -> None:
        """Wait for a run this worker started (another worker may still need it)."""
        if self.proc is not None:
            self.proc.wait()
