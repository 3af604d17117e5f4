"""Jobs: simulate a noiseless capture of a known Lambertian sheet and extract it (the jobs of
`photogonio simulate` and `photogonio extract`); a noiseless capture extracts to 0.5 %
(docs/fit.md)."""

import numpy as np
import pytest

import photogonio as pg

# A 200 x 24 px sensor on [Sole2019]'s distances, two lights.
SMALL_SETUP = """
[cylinder]
radius_mm = 56.0

[camera]
distance_mm = 630.0
focal_px = 900.0
width_px = 200
height_px = 24

[[light]]
id = "L0"
theta_deg = 0.0
distance_mm = 1922.0

[[light]]
id = "L-30"
theta_deg = -30.0
distance_mm = 1922.0
"""

KD = [0.3, 0.5, 0.7]


def test_simulate_then_extract_gives_the_radiance_factor(tmp_path):
    model = pg.Model.from_json({"model": "lambert", "channels": ["r", "g", "b"], "params": {"kd": KD}})
    setup = pg.Setup.from_toml(SMALL_SETUP, "small setup")
    manifest = pg.simulate(model, tmp_path / "cap", setup=setup, camera="rgb", noise="none", seed=3)
    assert manifest == str(tmp_path / "cap" / "manifest.toml")
    table = pg.extract(manifest)
    assert table.channels == ["r", "g", "b"] and table.quantity == "radiance_factor"
    assert table.light_ids() == ["L0", "L-30"]
    good = table.flags == 0
    assert good.sum() > 100
    # A Lambertian sheet: beta = pi f_r = kd at every angle.
    np.testing.assert_allclose(table.beta[good], np.tile(KD, (good.sum(), 1)), rtol=0.005)
    assert table.metadata["provenance"]["command"] == "python: photogonio.extract"

    with pytest.raises(pg.InputError, match="force"):
        pg.simulate(model, tmp_path / "cap", setup=setup, camera="rgb", noise="none")


def test_extract_names_a_missing_manifest(tmp_path):
    with pytest.raises(pg.InputError, match="manifest.toml"):
        pg.extract(tmp_path / "manifest.toml")
