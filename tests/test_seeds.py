import numpy as np
import pytest

from stochgram.seeds import job_seed


def test_job_seeds_are_stable_and_distinct():
    a = np.random.default_rng(job_seed(1, "uav", "Q=0.1")).random(3)
    b = np.random.default_rng(job_seed(1, "uav", "Q=0.1")).random(3)
    c = np.random.default_rng(job_seed(1, "uav", "Q=0.2")).random(3)
    d = np.random.default_rng(job_seed(2, "uav", "Q=0.1")).random(3)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c) and not np.allclose(a, d)


def test_negative_root_is_rejected():
    with pytest.raises(ValueError, match="root seed"):
        job_seed(-1, "x")
