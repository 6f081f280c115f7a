"""The opt-in compiled path (numba) gives the plain path's Gramians.

Tolerance: the compiled stepper performs the same floating-point operations in the same
order and consumes the same noise increments, so on one machine the results agree bit for
bit (checked on the UAV). Elsewhere numba's libm sin/cos may differ from NumPy's by an ulp,
so the generic comparisons allow 1e-12 relative.
"""

import numba
import numpy as np
import pytest
from conftest import pendulum

from stochgram import Integration, Noise, compiled, empirical_gramian
from stochgram.models.uav import model as uav

X0 = {"x_E": 0.0, "y_N": 0.0, "theta": np.pi / 6, "W_x": 0.35, "W_y": -0.15}
UAV = dict(airspeed=10.0, eps=1e-3, dt=0.01, x0=X0, states_of_interest=["theta", "W_x", "W_y"])


pendulum_f, pendulum_h, pendulum_plain, pendulum_output = pendulum()
F, H = compiled.dynamics(pendulum_f), compiled.output(pendulum_h, 2)
T = np.linspace(0.0, 3.0, 301)
U = 0.2 * np.sin(T)
PEND_NOISE = dict(G=[[0.0], [1.0]], Q=[[0.05]], seed=7)


def pend(block: int = 256, **noise) -> dict:
    """The pendulum's input, noise (with ``noise``'s extra fields) and 3 substeps."""
    integration = Integration(substeps=3, block=block)
    return dict(u=U, noise=Noise(**PEND_NOISE, **noise), integration=integration)


@pytest.mark.parametrize(
    "kw", [{}, {"heading_noise": 0.01}, {"noise": "common", "heading_noise": 0.01}]
)
def test_uav_compiled_gramians_equal_the_plain_ones_bit_for_bit(kw):
    plain = uav.gramian_ensemble(0.1, builds=5, t1=5.0, seed=3, **UAV, **kw)
    fast = uav.gramian_ensemble(0.1, builds=5, t1=5.0, seed=3, compiled=True, **UAV, **kw)
    np.testing.assert_array_equal(fast.values, plain.values)
    np.testing.assert_array_equal(fast.attrs.get("noise_floor"), plain.attrs.get("noise_floor"))


@pytest.mark.parametrize("noise", ["independent", "common"])
def test_user_model_with_input_and_substeps_matches_the_plain_path(noise):
    args = ([0.4, 0.0], T, 1e-3)
    plain = empirical_gramian(
        pendulum_plain, pendulum_output, *args, **pend(builds=4, paths=noise)
    )
    fast = empirical_gramian(F, H, *args, **pend(builds=4, paths=noise))
    np.testing.assert_allclose(fast.values, plain.values, rtol=1e-12, atol=0)


def test_compiled_chunks_give_the_whole_ensemble():
    args = ([0.4, 0.0], T, 1e-3)
    whole = empirical_gramian(F, H, *args, **pend(64, builds=6))
    parts = [empirical_gramian(F, H, *args, **pend(64, builds=3, first_build=b)) for b in (0, 3)]
    np.testing.assert_array_equal(np.concatenate([p.values for p in parts]), whole.values)


def test_wrappers_are_plain_vectorised_models_and_serve_rk4():
    x = np.random.default_rng(0).normal(size=(3, 4, 2))
    np.testing.assert_allclose(F(x, 0.1, 0.0), pendulum_plain(x, 0.1, 0.0), rtol=1e-14)
    np.testing.assert_allclose(H(x), pendulum_output(x), rtol=1e-14)
    args = ([0.4, 0.0], T, 1e-3)
    plain = empirical_gramian(
        pendulum_plain, pendulum_output, *args, integration=Integration(method="rk4")
    )
    fast = empirical_gramian(
        F, H, *args, integration=Integration(method="rk4")
    )  # not fused: the wrappers are stepped
    np.testing.assert_allclose(fast.values, plain.values, rtol=1e-12)


def test_bad_compiled_models_are_refused_with_a_message():
    with pytest.raises(TypeError, match="@njit"):
        compiled.dynamics(pendulum_plain)
    with pytest.raises(ValueError, match="outputs p"):
        compiled.output(pendulum_h, 0)
    with pytest.raises(ValueError, match="one input vector"):
        F(np.zeros((2, 2)), np.zeros((2, 2)), 0.0)
    with pytest.raises(ValueError, match="one row per output time"):
        empirical_gramian(F, H, [0.4, 0.0], T, 1e-3, u=U[:-1])


def test_non_finite_compiled_trajectory_names_the_build():
    @numba.njit
    def blow_up(x, u, t, dx):
        dx[0] = x[0] * x[0] * 1e6
        dx[1] = 0.0

    with pytest.raises(FloatingPointError, match="build 0"):
        empirical_gramian(compiled.dynamics(blow_up), H, [1.0, 0.0], T, 1e-3)
