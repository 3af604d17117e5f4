"""Geometry: the per-pixel angles of an image row against the pinhole-and-circle geometry of the
row through the optical centre, worked out here from docs/geometry.md's frame conventions."""

import numpy as np
import pytest

import photogonio as pg

LIGHTS = [0.0, -20.0, -40.0]


def expected_row(setup, columns):
    """The central row (no distortion): the ray from the camera C = (0, 0, d_C) through column c
    has direction ((c - c_x)/f, 0, -1); it meets the circle x^2 + z^2 = R^2 at P (nearer hit).
    Local frame: z = n = P/R, x = Y x n, y = Y."""
    cam, r = setup.camera, setup.cylinder_radius_mm
    c = np.array([0.0, 0.0, cam["distance_mm"]])
    d = np.stack([(columns - cam["principal_x_px"]) / cam["focal_px"], np.zeros(len(columns)), -np.ones(len(columns))], axis=1)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    b = d @ c
    disc = b * b - (c @ c - r * r)
    hit = disc > 0.0
    t = -b - np.sqrt(np.where(hit, disc, np.nan))
    p = c + t[:, None] * d
    n = p / r
    tx = np.stack([n[:, 2], np.zeros(len(n)), -n[:, 0]], axis=1)
    ty = np.tile([0.0, 1.0, 0.0], (len(n), 1))

    def local(w):
        w = w / np.linalg.norm(w, axis=1, keepdims=True)
        return np.stack([np.sum(w * tx, 1), np.sum(w * ty, 1), np.sum(w * n, 1)], axis=1)

    v = local(c - p)
    ls = []
    for light in setup.lights:
        th = np.radians(light["theta_deg"])
        pos = light["distance_mm"] * np.array([np.sin(th), 0.0, np.cos(th)])
        ls.append(local(pos - p))
    return hit, np.degrees(np.arctan2(p[:, 0], p[:, 2])), v, np.array(ls)


def test_row_angles_match_the_central_row_geometry():
    setup = pg.Setup.default(LIGHTS)
    row = setup.camera["principal_y_px"]
    g = pg.Setup.row_angles(setup, row, begin=0, end=-1, stride=16)
    columns = g["column"].astype(float)
    hit, theta_s, v, l = expected_row(setup, columns)
    np.testing.assert_array_equal(g["hit"], hit)
    assert hit.sum() > 50
    np.testing.assert_allclose(g["theta_s_deg"][hit], theta_s[hit], atol=1e-9)
    np.testing.assert_allclose(g["v"][hit], v[hit], atol=1e-12)
    np.testing.assert_allclose(g["l"][:, hit], l[:, hit], atol=1e-12)
    np.testing.assert_allclose(g["theta_r_deg"][:, hit], np.degrees(np.arccos(v[hit, 2]))[None, :].repeat(3, 0), atol=1e-9)
    np.testing.assert_allclose(g["inplane_i_deg"][:, hit], np.degrees(np.arctan2(l[:, hit, 0], l[:, hit, 2])), atol=1e-9)
    assert g["light_ids"] == ["L0", "L-20", "L-40"]
    assert np.isnan(g["theta_s_deg"][~hit]).all()


def test_setup_toml_round_trip_and_rows(tmp_path):
    setup = pg.Setup.default(LIGHTS, rows=64)
    assert setup.camera["height_px"] == 64
    path = tmp_path / "setup.toml"
    path.write_text(setup.to_toml())
    back = pg.Setup.read(path)
    assert back.camera == pytest.approx(setup.camera)
    assert back.lights == setup.lights
    assert back.cylinder_radius_mm == 56.0
