import numpy as np
import pytest
import xarray as xr

from stochgram.io import atomic_path, read_arrays, read_netcdf, write_json, write_netcdf


def sample():
    W = xr.DataArray(
        np.arange(12.0).reshape(3, 2, 2) / 7,
        dims=("build", "row", "col"),
        coords={"build": [0, 1, 2], "row": ["a", "b"], "col": ["a", "b"]},
        attrs={
            "units": "m2 s",
            "long_name": "Gramian",
            "eps": np.array([1e-3, 2e-3]),
            "states": ["a", "b"],
            "stochastic": True,
            "Q": "[[1.0]]",
        },
        name="W",
    )
    return W


def test_round_trip_preserves_values_and_attributes(tmp_path):
    W = sample()
    path = tmp_path / "w.nc"
    write_netcdf(W, path, attrs={"seed": 5, "dt": 0.01})
    ds = read_netcdf(path, variables=["W"])
    np.testing.assert_array_equal(ds["W"].values, W.values)
    assert list(ds["row"].values) == ["a", "b"]
    a = ds["W"].attrs
    assert a["units"] == "m2 s" and a["long_name"] == "Gramian" and a["Q"] == "[[1.0]]"
    np.testing.assert_array_equal(a["eps"], [1e-3, 2e-3])
    assert list(a["states"]) == ["a", "b"] and a["stochastic"] == 1
    assert ds.attrs["seed"] == 5 and ds.attrs["dt"] == 0.01


def test_plain_rewrite_of_a_compressed_file_is_plain_and_equal(tmp_path):
    """compress=False stores the values plain even when they were read from a compressed
    file (whose encoding xarray would otherwise carry over), and the values are equal."""
    import netCDF4

    W = sample()
    write_netcdf(W, tmp_path / "z.nc")
    write_netcdf(read_netcdf(tmp_path / "z.nc")["W"], tmp_path / "raw.nc", compress=False)
    for name, zlib in (("z.nc", True), ("raw.nc", False)):
        with netCDF4.Dataset(tmp_path / name) as f:
            assert f["W"].filters()["zlib"] is zlib
    np.testing.assert_array_equal(read_netcdf(tmp_path / "raw.nc")["W"].values, W.values)


def test_failed_write_leaves_nothing(tmp_path):
    path = tmp_path / "out.nc"
    with pytest.raises(RuntimeError), atomic_path(path) as tmp:
        tmp.write_text("partial")
        raise RuntimeError("killed")
    assert list(tmp_path.iterdir()) == []


def test_existing_file_survives_failed_rewrite(tmp_path):
    path = tmp_path / "w.nc"
    write_netcdf(sample(), path)
    before = path.read_bytes()
    bad = sample().rename(None)
    with pytest.raises(ValueError, match="needs a name"):
        write_netcdf(bad, path)
    assert path.read_bytes() == before


def test_corrupt_and_truncated_files_are_named(tmp_path):
    path = tmp_path / "w.nc"
    write_netcdf(sample(), path)
    data = path.read_bytes()
    (tmp_path / "trunc.nc").write_bytes(data[: len(data) // 3])
    with pytest.raises(ValueError, match="trunc.nc is not a readable NetCDF"):
        read_netcdf(tmp_path / "trunc.nc")
    with pytest.raises(ValueError, match="lacks the variable"):
        read_netcdf(path, variables=["nope"])
    with pytest.raises(FileNotFoundError):
        read_netcdf(tmp_path / "missing.nc")


@pytest.mark.parametrize("compress", [False, True])
def test_read_arrays_gives_the_stored_values_mapped_where_plain(tmp_path, compress):
    """The arrays are read_netcdf's values (bit for bit), memory-mapped read-only when the
    file stores them plain, read when compressed; the global attributes are the same."""
    ds = sample().to_dataset()
    ds["big"] = (("build", "t"), np.random.default_rng(0).normal(size=(3, 50)).astype("f4"))
    path = tmp_path / "w.nc"
    write_netcdf(ds, path, attrs={"seed": 5, "dt": 0.01}, compress=compress)
    ref = read_netcdf(path)
    a = read_arrays(path, ["W", "big", "row"])
    for name in ("W", "big"):
        np.testing.assert_array_equal(a.data[name], ref[name].values)
        assert a.data[name].dtype == ref[name].dtype
        assert a.dims[name] == ref[name].dims
        assert isinstance(a.data[name].base, np.memmap) is (not compress)
    assert list(a.data["row"]) == ["a", "b"]
    assert a.attrs["seed"] == ref.attrs["seed"] and a.attrs["dt"] == ref.attrs["dt"]
    np.testing.assert_array_equal(
        a.ordered("W", ("col", "build", "row")), ref["W"].transpose("col", "build", "row").values
    )
    with pytest.raises(ValueError, match="not"):
        a.ordered("W", ("build", "row"))
    if not compress:
        with pytest.raises(ValueError, match="read-only"):
            a.data["big"][0, 0] = 1.0
    read = read_arrays(path, ["big"], mmap=False).data["big"]
    assert not isinstance(read.base, np.memmap)
    np.testing.assert_array_equal(read, ref["big"].values)


def test_read_arrays_reads_netcdf3_without_mapping(tmp_path):
    path = tmp_path / "w3.nc"
    W = sample()
    W.attrs = {"units": W.attrs["units"]}  # NetCDF-3 holds no list attributes
    W.to_dataset().to_netcdf(path, format="NETCDF3_64BIT")
    a = read_arrays(path, ["W"])
    assert not isinstance(a.data["W"].base, np.memmap)
    np.testing.assert_array_equal(a.data["W"], read_netcdf(path)["W"].values)


def test_read_arrays_names_bad_files_and_variables(tmp_path):
    path = tmp_path / "w.nc"
    write_netcdf(sample(), path, compress=False)
    (tmp_path / "trunc.nc").write_bytes(path.read_bytes()[:200])
    with pytest.raises(ValueError, match="trunc.nc is not a readable NetCDF"):
        read_arrays(tmp_path / "trunc.nc", ["W"])
    with pytest.raises(ValueError, match=r"lacks the variable\(s\) \['nope'\]"):
        read_arrays(path, ["W", "nope"])
    with pytest.raises(FileNotFoundError):
        read_arrays(tmp_path / "missing.nc", ["W"])


def test_json_handles_numpy(tmp_path):
    write_json({"a": np.float64(1.5), "b": np.arange(2)}, tmp_path / "x.json")
    assert (tmp_path / "x.json").read_text().split() == [
        "{",
        '"a":',
        "1.5,",
        '"b":',
        "[",
        "0,",
        "1",
        "]",
        "}",
    ]
