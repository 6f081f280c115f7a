"""Which library a workflow job runs: the checkout whose code Snakemake tracks.

Snakemake reruns a job when the code stamps of the checkout's modules change
(:mod:`stochgram.pipeline.deps`), so the job must import that checkout's library, not one
that the environment happens to have installed (an editable install of another clone, say).
The workflow calls :func:`use_checkout`, which puts its checkout first on ``PYTHONPATH`` (the
jobs inherit the environment, also on a cluster, where each job parses the workflow again)
and names it in the environment variable :data:`CHECKOUT_ENV`; :func:`check_checkout`
stops a job whose ``stochgram`` came from anywhere else.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

__all__ = ["CHECKOUT_ENV", "check_checkout", "checkout_version", "use_checkout"]

#: Environment variable naming the package directory the workflow's jobs must import.
CHECKOUT_ENV = "STOCHGRAM_CHECKOUT"


def checkout_version(root: str | Path) -> str:
    """The version of the checkout at ``root``: the ``version`` in its ``pyproject.toml``
    (the one place it is kept), whatever version is installed."""
    text = (Path(root) / "pyproject.toml").read_text()
    found = re.search(r'^version\s*=\s*"([^"]+)"', text, flags=re.M)
    if found is None:
        raise ValueError(f"{Path(root) / 'pyproject.toml'} names no version")
    return found.group(1)


def use_checkout(package: str | Path) -> None:
    """Make the processes started from here import the library in ``package``.

    Parameters
    ----------
    package : path
        The package directory (``<checkout>/workflow/stochgram``). Its parent goes first on
        ``PYTHONPATH``, ahead of site-packages and any editable install (other entries are
        kept, without repeats), and the package is named in :data:`CHECKOUT_ENV`.
    """
    package = Path(package).resolve()
    paths = [
        str(package.parent),
        *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep)),
    ]
    os.environ["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(paths))
    os.environ[CHECKOUT_ENV] = str(package)


def check_checkout() -> Path:
    """The directory of the imported ``stochgram``, after checking it is the workflow's.

    Returns
    -------
    Path
        The package directory in use.

    Raises
    ------
    RuntimeError
        If :data:`CHECKOUT_ENV` is set and names another directory: the job would run code
        that Snakemake does not track. Outside the workflow (the variable unset) any
        install is accepted.
    """
    import stochgram

    here = Path(stochgram.__file__).resolve().parent
    expected = os.environ.get(CHECKOUT_ENV)
    if expected and Path(expected).resolve() != here:
        raise RuntimeError(
            f"this job imported stochgram from {here}, but the workflow tracks the code in "
            f"{Path(expected).resolve()}; put that checkout first on PYTHONPATH (the "
            f"workflow's common.smk does), or run the workflow of the checkout you installed"
        )
    return here
