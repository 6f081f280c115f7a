"""The public API refuses bad input with an error naming the argument, before any work."""

import numpy as np
import pytest
import xarray as xr

import stochgram.placement as placement
from stochgram import Integration, Noise, empirical_gramian, measures
from stochgram.checks import integer, nonnegative, require, symmetric_psd
from stochgram.fisher import fisher_information
from stochgram.pipeline import provenance


def linear(x, u, t):
    return -x


def first(x):
    return x[..., :1]


def per_output(builds=4, outputs=2, seed=0):
    """Per-output Gramians of a random stable 2-state system, dims (build, output, row, col)."""
    C = np.random.default_rng(seed).standard_normal((outputs, 2))
    return empirical_gramian(
        lambda x, u, t: x @ np.array([[-1.0, 0.3], [-0.2, -0.7]]).T,
        lambda x: x @ C.T,
        [0.5, -0.2],
        np.linspace(0, 2, 41),
        1e-3,
        per_output=True,
        noise=Noise(Q=0.01 * np.eye(2), builds=builds, seed=seed),
    )


# --- placement.select -------------------------------------------------------------------


def test_a_plain_array_is_refused_with_the_expected_axis_order():
    """The shrunk case of the report: 4 builds and 2 outputs as a plain (build, output, ...)
    array used to be read as 4 candidates and returned output [2], which does not exist."""
    W = per_output(builds=4, outputs=2)
    with pytest.raises(ValueError, match=r"axes are ambiguous.*dims="):
        placement.select(W.values, r=1, objective="nu", certify=False)
    by_name = placement.select(W, r=1, objective="nu", method="exhaustive", certify=False)
    assert by_name.outputs[0] in (0, 1)
    named = placement.select(
        W.values,
        r=1,
        objective="nu",
        method="exhaustive",
        certify=False,
        dims=("build", "output", "row", "col"),
    )
    assert named.outputs == by_name.outputs and named.cost == by_name.cost
    # any order of named dims gives the same answer
    swapped = W.transpose("row", "output", "col", "build")
    again = placement.select(swapped, r=1, objective="nu", method="exhaustive", certify=False)
    assert again.outputs == by_name.outputs and again.cost == pytest.approx(by_name.cost)


def test_dims_must_name_a_build_a_candidate_a_row_and_a_column():
    W = per_output()
    bad = xr.DataArray(W.values, dims=("build", "sensor", "row", "col"))
    with pytest.raises(ValueError, match="dims"):
        placement.select(bad, r=1, objective="nu", certify=False)
    with pytest.raises(ValueError, match="a DataArray has its own"):
        placement.select(W, r=1, objective="nu", certify=False, dims=("a", "b", "c", "d"))


@pytest.mark.parametrize("r", [0, 3, -1])
def test_r_must_be_in_one_to_p(r):
    with pytest.raises(ValueError, match=r"r must be in 1\.\.2"):
        placement.select(per_output(), r=r, objective="nu", certify=False)


@pytest.mark.parametrize("r", [1.0, True, "1"])
def test_r_must_be_an_integer(r):
    with pytest.raises(TypeError, match="r must be an integer"):
        placement.select(per_output(), r=r, objective="nu", certify=False)


def test_coords_must_be_one_row_per_candidate():
    W = per_output(outputs=3)
    for coords in (np.zeros((2, 3)), np.zeros(3), np.zeros((3, 1, 1))):
        with pytest.raises(ValueError, match=r"coords must have shape \(p, d\) = \(3, d\)"):
            placement.select(W, r=2, objective="nu", coords=coords, certify=False)
    with pytest.raises(ValueError, match="coords has non-finite"):
        placement.select(W, r=2, objective="nu", coords=np.full((3, 2), np.nan), certify=False)


@pytest.mark.parametrize("d", [np.nan, -0.1, np.inf])
def test_min_distance_must_be_finite_and_nonnegative(d):
    """The report's case: NaN or a negative distance turned the spacing rule off."""
    coords = np.column_stack([np.arange(3.0), np.zeros(3)])
    with pytest.raises(ValueError, match="d_allowed must be"):
        placement.select(
            per_output(outputs=3),
            r=2,
            objective="nu",
            coords=coords,
            d_allowed=d,
            certify=False,
        )


def test_asymmetric_or_indefinite_candidates_are_refused():
    W = per_output().transpose("output", "build", "row", "col").values.copy()
    dims = ("candidate", "build", "row", "col")
    asym = W.copy()
    asym[0, 0, 0, 1] *= 1.5
    with pytest.raises(ValueError, match=r"must be symmetric: matrix \(0, 0\)"):
        placement.select(asym, r=1, objective="nu", dims=dims)
    indefinite = W.copy()
    indefinite[1, 2] = np.diag([1.0, -1.0])
    with pytest.raises(ValueError, match=r"positive semi-definite: matrix \(1, 2\)"):
        placement.select(indefinite, r=1, objective="nu", dims=dims)
    # explicitly allowed: the indefinite candidate's builds cost inf, so it is not chosen
    res = placement.select(
        indefinite,
        r=1,
        objective="nu",
        method="exhaustive",
        dims=dims,
        certify=False,
        allow_indefinite=True,
    )
    assert res.outputs == [0]
    with pytest.raises(ValueError, match="must be symmetric"):  # symmetry is always required
        placement.select(asym, r=1, objective="nu", dims=dims, allow_indefinite=True)


def test_float32_storage_round_off_is_not_indefinite():
    """A rank-one Gramian stored in float32 (as the wing ensembles are) passes the check."""
    v = np.array([1.0, 1e-3])
    W = np.outer(v, v).astype(np.float32).astype(float)
    symmetric_psd(W[None], "W")


def test_greedy_and_exhaustive_do_not_import_cvxpy():
    import subprocess
    import sys

    code = (
        "import sys, numpy as np, stochgram.placement as pl\n"
        "W = np.tile(np.eye(2), (3, 2, 1, 1)) * np.arange(1, 4)[:, None, None, None]\n"
        "for m in ('greedy', 'grid', 'exhaustive'):\n"
        "    pl.select(W, r=2, objective='nu', method=m, certify=False,\n"
        "              dims=('candidate', 'build', 'row', 'col'))\n"
        "pl.select(W, r=2, objective='kappa', dims=('candidate', 'build', 'row', 'col'))\n"
        "assert 'cvxpy' not in sys.modules, 'cvxpy imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_a_missing_optional_package_names_its_extra():
    with pytest.raises(ImportError, match=r"pip install 'stochgram\[placement\]'"):
        require("a_module_that_is_not_installed", "placement", "the certificate")


# --- empirical_gramian, fisher_information, measures --------------------------------------


def test_a_one_sample_grid_is_refused():
    """The report's case: one sample used to give dt = 1 and W = [[1, 0], [0, 0]]."""
    with pytest.raises(ValueError, match="at least two output times"):
        empirical_gramian(linear, first, [1.0, 0.0], [0.0], 1e-3)


@pytest.mark.parametrize(
    "kw, match",
    [
        (lambda: {"noise": Noise(builds=4.5)}, "builds must be an integer"),
        (lambda: {"noise": Noise(builds=0)}, r"builds must be in 1\.\."),
        (lambda: {"integration": Integration(substeps=0)}, r"substeps must be in 1\.\."),
        (lambda: {"integration": Integration(substeps=1.5)}, "substeps must be an integer"),
        (lambda: {"noise": Noise(first_build=-1)}, r"first_build must be in 0\.\."),
        (lambda: {"integration": Integration(block=0)}, r"block must be in 1\.\."),
        (lambda: {"integration": Integration(method="rk45")}, "method must be one of"),
        (lambda: {"noise": Noise(paths="shared")}, "paths must be one of"),
        (lambda: {"noise": "common"}, r"noise must be a stochgram.Noise.*Noise\(paths='common'\)"),
        (lambda: {"integration": Integration(quadrature="simpson")}, "quadrature must be"),
    ],
)
def test_empirical_gramian_names_the_bad_argument(kw, match):
    """Each option is checked when it is made (or, for a wrong type, when it is passed)."""
    with pytest.raises((TypeError, ValueError), match=match):
        empirical_gramian(linear, first, [1.0, 0.0], np.linspace(0, 1, 11), 1e-3, **kw())


@pytest.mark.parametrize(
    "t, match",
    [
        ([0.0, 0.1, 0.1], "strictly increasing"),
        ([0.0, 0.1, 0.3], "uniformly spaced"),
        ([0.0, np.nan], "non-finite"),
    ],
)
def test_the_output_grid_must_be_uniform_and_increasing(t, match):
    with pytest.raises(ValueError, match=match):
        empirical_gramian(linear, first, [1.0, 0.0], t, 1e-3)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"R": -1.0}, "R must be a positive definite"),
        ({"R": 1.0, "jacobian_step": 0.0}, "jacobian_step must be > 0"),
        ({"R": 1.0, "integration": Integration(method="rk4")}, "steps by Euler--Maruyama"),
        ({"R": 1.0, "sensitivity": "noisy"}, "sensitivity must be"),
    ],
)
def test_fisher_information_names_the_bad_argument(kw, match):
    with pytest.raises((TypeError, ValueError), match=match):
        fisher_information(linear, first, [1.0, 0.0], np.linspace(0, 1, 11), 1e-3, **kw)


@pytest.mark.parametrize("rtol", [-1e-3, np.nan])
def test_measures_refuse_a_bad_tolerance(rtol):
    with pytest.raises(ValueError, match="rtol must be"):
        measures.unobservability_index(np.eye(2), rtol=rtol)


def test_integer_and_nonnegative_helpers():
    assert integer(np.int64(3), "k", 1, 5) == 3
    with pytest.raises(TypeError, match="k must be an integer, got 4.0"):
        integer(4.0, "k")
    assert nonnegative(0, "d") == 0.0
    with pytest.raises(TypeError, match="d must be a real number"):
        nonnegative("1", "d")


# --- provenance ---------------------------------------------------------------------------


def test_a_job_stops_when_it_imported_another_checkout(monkeypatch, tmp_path):
    monkeypatch.setenv(provenance.CHECKOUT_ENV, str(tmp_path))
    with pytest.raises(RuntimeError, match=f"tracks the code in {tmp_path}"):
        provenance.check_checkout()
    monkeypatch.delenv(provenance.CHECKOUT_ENV)
    assert (provenance.check_checkout() / "__init__.py").is_file()


# --- io -----------------------------------------------------------------------------------


def test_io_names_what_is_wrong(tmp_path):
    from stochgram import io

    with pytest.raises(TypeError, match="obj must be an xarray Dataset or DataArray"):
        io.write_netcdf(np.zeros(3), tmp_path / "a.nc")
    with pytest.raises(TypeError, match="attrs must be a dict"):
        io.write_netcdf(xr.DataArray([1.0], name="x"), tmp_path / "a.nc", attrs=[("k", 1)])
    with pytest.raises(ValueError, match="needs a name"):
        io.write_netcdf(xr.DataArray([1.0]), tmp_path / "a.nc")
    assert not list(tmp_path.iterdir())  # nothing half-written
    with pytest.raises(FileNotFoundError, match="no such NetCDF file"):
        io.read_netcdf(tmp_path / "missing.nc")
    io.write_netcdf(xr.DataArray([1.0], name="x"), tmp_path / "a.nc")
    with pytest.raises(ValueError, match=r"lacks the variable\(s\) \['y'\]"):
        io.read_arrays(tmp_path / "a.nc", ["y"])
