"""Models: eval against closed forms and against NumPy evaluations of the documented formulas."""

import json

import numpy as np
import pytest

import numpy_brdf
import photogonio as pg


def test_lambert_is_kd_over_pi_above_and_zero_below():
    kd = [0.2, 0.5, 0.8]
    m = pg.Model.from_json({"model": "lambert", "channels": ["r", "g", "b"], "params": {"kd": kd}})
    l, v = numpy_brdf.random_directions(1000, seed=3)
    l[:10, 2] *= -1.0  # below the surface
    f = m.eval(l, v)
    assert f.shape == (1000, 3) and f.dtype == np.float64
    np.testing.assert_array_equal(f[:10], 0.0)
    np.testing.assert_allclose(f[10:], np.tile(np.array(kd) / np.pi, (990, 1)), rtol=1e-15)


@pytest.mark.parametrize(
    "description, formula",
    [
        (
            {"model": "ggx", "channels": ["r", "g", "b"], "params": {"kd": [0.1, 0.2, 0.3], "f0": [0.04, 0.5, 0.9], "alpha": 0.25}},
            lambda l, v: numpy_brdf.ggx(l, v, [0.1, 0.2, 0.3], [0.04, 0.5, 0.9], 0.25),
        ),
        (
            {"model": "ward", "channels": ["r", "g", "b"], "params": {"kd": [0.35, 0.2, 0.08], "ks": [0.06, 0.05, 0.04], "alpha": 0.12}},
            lambda l, v: numpy_brdf.ward(l, v, [0.35, 0.2, 0.08], [0.06, 0.05, 0.04], 0.12),
        ),
        (
            {"model": "abc", "channels": ["r", "g"], "params": {"kd": [0.05, 0.1], "A": [2.0, 30.0], "B": 500.0, "C": 0.7, "eta": 1.6}},
            lambda l, v: numpy_brdf.abc(l, v, [0.05, 0.1], [2.0, 30.0], 500.0, 0.7, 1.6),
        ),
    ],
    ids=["ggx", "ward", "abc"],
)
def test_eval_matches_the_documented_formula(description, formula):
    m = pg.Model.from_json(description)
    l, v = numpy_brdf.random_directions(20000, seed=7)
    np.testing.assert_allclose(m.eval(l, v), formula(l, v), rtol=1e-10, atol=0.0)


def test_params_json_round_trip_and_file(tmp_path):
    d = {"model": "ggx", "channels": ["r", "g", "b"], "params": {"kd": [0.1, 0.2, 0.3], "f0": 0.04, "alpha": 0.2}}
    m = pg.Model.from_json(d)
    assert m.name == "ggx" and m.channels == ["r", "g", "b"]
    assert m.params["alpha"] == pytest.approx(0.2)
    assert m.params["kd"] == pytest.approx([0.1, 0.2, 0.3])
    path = tmp_path / "ggx.json"
    path.write_text(json.dumps(m.to_json()))
    back = pg.Model.from_json(path)
    np.testing.assert_array_equal(back.param_vector, m.param_vector)
    changed = m.with_params(m.param_vector * 0.5)
    assert changed.param("alpha") == pytest.approx(0.1)
    assert m.param("alpha") == pytest.approx(0.2)


def test_registry_lists_parameter_specs():
    registry = {entry["name"]: entry for entry in pg.models()}
    assert {"lambert", "ggx", "ward", "abc", "cook-torrance"} <= set(registry)
    alpha = next(p for p in registry["ggx"]["params"] if p["name"] == "alpha")
    assert alpha["unit"] == "1" and alpha["lower"] < alpha["default"] < alpha["upper"]
    kd = next(p for p in registry["lambert"]["params"] if p["name"] == "kd")
    assert kd["per_channel_by_default"] and (kd["lower"], kd["upper"]) == (0.0, 1.0)


def test_eval_refuses_arrays_of_the_wrong_shape():
    m = pg.Model.from_json({"model": "lambert", "params": {"kd": 0.5}})
    with pytest.raises(ValueError, match="N, 3"):
        m.eval(np.zeros((4, 2)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="same number of rows"):
        m.eval(np.zeros((4, 3)), np.zeros((5, 3)))


def test_eval_takes_any_array_like_of_directions():
    m = pg.Model.from_json({"model": "ward", "channels": ["r"], "params": {"kd": [0.3], "ks": [0.05], "alpha": 0.2}})
    l, v = numpy_brdf.random_directions(1000, seed=5)
    expected = numpy_brdf.ward(l, v, [0.3], [0.05], 0.2)
    # Every other row (a strided view), float32 and nested lists are converted.
    np.testing.assert_allclose(m.eval(l[::2], v[::2]), expected[::2], rtol=1e-12)
    np.testing.assert_allclose(m.eval(l.astype(np.float32), v.astype(np.float32)),
                               numpy_brdf.ward(l.astype(np.float32).astype(float), v.astype(np.float32).astype(float), [0.3], [0.05], 0.2), rtol=1e-12)
    np.testing.assert_allclose(m.eval(l[:3].tolist(), v[:3].tolist()), expected[:3], rtol=1e-12)
    assert m.eval(np.zeros((0, 3)), np.zeros((0, 3))).shape == (0, 1)
