"""SampleTable: CSV + sidecar round trip, columns as NumPy views of the table's storage."""

import numpy as np
import pytest

import photogonio as pg

GGX = {"model": "ggx", "channels": ["r", "g", "b"], "params": {"kd": [0.1, 0.2, 0.3], "f0": 0.04, "alpha": 0.2}}


@pytest.fixture
def table():
    return pg.synthetic_samples(pg.Model.from_json(GGX), pg.Setup.default([0.0, -30.0]), columns=40)


def test_round_trip_keeps_every_column(table, tmp_path):
    path = tmp_path / "samples.csv"
    table.write(path)
    assert (tmp_path / "samples.csv.json").exists()
    back = pg.SampleTable.read(str(path))
    assert len(back) == len(table) == 80
    assert back.channels == table.channels == ["r", "g", "b"]
    assert back.quantity == table.quantity
    assert back.light_id == table.light_id
    for name in table.columns():
        if name == "light_id":
            continue
        np.testing.assert_allclose(getattr(back, name), getattr(table, name), rtol=1e-12, atol=1e-12, err_msg=name)
    np.testing.assert_allclose(back.beta, table.beta, rtol=1e-12)
    np.testing.assert_allclose(back.u_beta, table.u_beta, rtol=1e-12)


def test_columns_are_read_only_views_without_copies(table):
    a, b = table.lx, table.lx
    assert np.shares_memory(a, b)
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0] = 1.0
    beta = table.beta
    assert beta.shape == (len(table), 3)
    assert np.shares_memory(beta, table.beta)
    assert table.column.dtype == np.int32 and table.flags.dtype == np.uint32


def test_views_outlive_the_table_object():
    t = pg.synthetic_samples(pg.Model.from_json(GGX), pg.Setup.default([0.0]), columns=10)
    beta = t.beta
    expected = beta.copy()
    del t
    np.testing.assert_array_equal(beta, expected)


def test_beta_is_the_model_radiance_factor(table):
    # A noise-free synthetic table holds beta = pi f_r at each row's own (l, v).
    l, v = table.directions()
    np.testing.assert_allclose(np.linalg.norm(l, axis=1), 1.0, rtol=1e-12)
    f = pg.Model.from_json(GGX).eval(l, v)
    np.testing.assert_allclose(table.beta, np.pi * f, rtol=1e-12)
    np.testing.assert_allclose(table.brdf(), f, rtol=1e-12)


def test_select_and_light_ids(table):
    assert table.light_ids() == ["L0", "L-30"]
    sub = table.select([0, 2, 4])
    assert len(sub) == 3
    np.testing.assert_array_equal(sub.lz, table.lz[[0, 2, 4]])


def test_to_pandas(table):
    pd = pytest.importorskip("pandas")
    frame = table.to_pandas()
    assert isinstance(frame, pd.DataFrame)
    assert len(frame) == len(table)
    np.testing.assert_array_equal(frame["beta_g"].to_numpy(), table.beta[:, 1])
