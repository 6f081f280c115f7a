"""Per-job seeds: the config's root seed spread with ``numpy.random.SeedSequence``.

A job's seed is derived from the root seed and a tuple of *labels* that identify the
job (stage name, wildcard values), never from a job's position in a list, so adding
or reordering jobs does not change the random numbers of the others, and results do
not depend on ``-j`` or on the order in which jobs run.
"""

from __future__ import annotations

import zlib

import numpy as np

__all__ = ["job_seed"]


def _label_key(label) -> int:
    return zlib.crc32(str(label).encode("utf-8"))


def job_seed(root: int, *labels) -> np.random.SeedSequence:
    """SeedSequence for the job identified by ``labels`` under the root seed ``root``.

    Parameters
    ----------
    root : int
        Root seed from the config (non-negative).
    *labels
        Job identity, e.g. ``("uav", "Q=0.05")``; each is hashed with CRC-32 of its
        string form and becomes part of the entropy.

    Examples
    --------
    >>> job_seed(1, "uav", "Q=0.1").entropy == job_seed(1, "uav", "Q=0.1").entropy
    True
    """
    root = int(root)
    if root < 0:
        raise ValueError(f"the root seed must be >= 0, got {root}")
    return np.random.SeedSequence([root, *(_label_key(lab) for lab in labels)])
