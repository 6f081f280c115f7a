"""Spiking sensors: Bernoulli information and the maximum-likelihood estimator."""

import numpy as np
import pytest
from scipy.special import expit

from stochgram.spikes import bernoulli_information, bernoulli_ml, draw_spikes


def logistic_sensors(T=4000, s=3, seed=0):
    """p_k(theta) = expit(a_k + theta . b_k): firing probabilities of s sensors in T bins,
    about 0.1-0.3, depending on two states; probability and gradient for theta (R, 2)."""
    rng = np.random.default_rng(seed)
    a = rng.uniform(-2.0, -1.0, (T, s))
    B = rng.normal(0, 1, (2, T, s))

    def probability(theta):
        return expit(a + np.einsum("rm,mtk->rtk", theta, B))

    def gradient(theta):
        p = probability(theta)
        return B[None] * (p * (1 - p))[:, None]

    return probability, gradient


def test_information_of_a_logistic_model_is_its_closed_form():
    """For p = expit(a + theta . b), grad p = p (1 - p) b, so F = sum p (1 - p) b b^T."""
    probability, gradient = logistic_sensors(T=50)
    theta = np.array([[0.3, -0.2]])
    p, dp = probability(theta)[0], gradient(theta)[0]
    F = bernoulli_information(p, dp)
    b = dp / (p * (1 - p))
    closed = np.einsum("itk,tk,jtk->ij", b, p * (1 - p), b)
    np.testing.assert_allclose(F, closed, rtol=1e-12)
    per = bernoulli_information(p, dp, per_sensor=True)
    assert per.shape == (3, 2, 2)
    np.testing.assert_allclose(per.sum(axis=0), F, rtol=1e-12)


def test_ml_is_unbiased_and_attains_the_cramer_rao_bound():
    """500 realisations of 3 sensors x 2000 bins (about 1200 spikes each): the mean error is
    within 3 standard errors of 0, and the error variances match the inverse Fisher
    information within 20 % (the Monte Carlo error of a variance from 500 samples is 6.3 %,
    so 20 % is 3.2 of its standard errors; the ML's finite-count excess is smaller)."""
    probability, gradient = logistic_sensors(T=2000)
    truth = np.array([0.4, -0.3])
    rng = np.random.default_rng(1)
    R = 500
    p_true = probability(np.tile(truth, (R, 1)))
    spikes = draw_spikes(p_true, rng)
    assert 800 < spikes[0].sum() < 2000
    out = bernoulli_ml(spikes, probability, gradient, np.zeros(2))
    assert out["converged"].all() and out["iterations"] < 15
    err = out["theta"] - truth
    se = err.std(axis=0, ddof=1) / np.sqrt(R)
    assert np.all(np.abs(err.mean(axis=0)) < 3 * se), (err.mean(axis=0), se)
    crb = np.linalg.inv(bernoulli_information(p_true[0], gradient(truth[None])[0]))
    cov = np.cov(err.T)
    np.testing.assert_allclose(np.diag(cov), np.diag(crb), rtol=0.2)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="p must lie strictly between 0 and 1"):
        bernoulli_information(np.array([[0.0, 0.5]]), np.zeros((1, 1, 2)))
    with pytest.raises(ValueError, match="dp must have shape"):
        bernoulli_information(np.full((4, 2), 0.5), np.zeros((1, 4, 3)))
    probability, gradient = logistic_sensors(T=10)
    with pytest.raises(ValueError, match="spikes must be an"):
        bernoulli_ml(np.full((1, 10, 3), 2.0), probability, gradient, np.zeros(2))


def test_ml_steps_only_the_unconverged_realisations():
    """Each realisation's estimate is its fit alone (the batch does not couple them), and
    one that has converged is not evaluated again: half the realisations start at the
    truth and half far from it, so the rows asked for fall short of every row at every
    call."""
    probability, gradient = logistic_sensors(T=300)
    rng = np.random.default_rng(2)
    R = 12
    truth = np.array([0.4, -0.3])
    spikes = draw_spikes(probability(np.tile(truth, (R, 1))), rng)
    start = np.where(np.arange(R)[:, None] % 2 == 0, truth, [3.0, -3.0])
    asked = []

    def counted(theta):
        asked.append(theta.shape[0])
        return probability(theta)

    out = bernoulli_ml(spikes, counted, gradient, start)
    assert out["converged"].all()
    assert sum(asked) < 0.8 * R * len(asked), asked
    alone = [bernoulli_ml(spikes[i : i + 1], probability, gradient, start[i]) for i in range(R)]
    np.testing.assert_allclose(
        out["theta"], np.vstack([a["theta"] for a in alone]), rtol=1e-12, atol=1e-14
    )
