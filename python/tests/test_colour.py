"""Colour: CIEDE2000 against Sharma, Wu & Dalal's table, CIELAB and white points."""

import numpy as np
import pytest

import photogonio as pg
from conftest import reference_data


def test_delta_e_2000_reproduces_the_sharma_table():
    rows = np.loadtxt(reference_data("ciede2000_sharma.csv"), delimiter=",", comments="#", skiprows=2)
    assert rows.shape == (34, 7)
    de = pg.delta_e_2000(rows[:, 0:3], rows[:, 3:6])
    assert de.shape == (34,)
    np.testing.assert_allclose(de, rows[:, 6], atol=1e-4, rtol=0.0)
    # Symmetric, and one pair as two triples gives a number.
    np.testing.assert_allclose(pg.delta_e_2000(rows[:, 3:6], rows[:, 0:3]), de, atol=1e-12)
    assert float(pg.delta_e_2000(rows[0, 0:3], rows[0, 3:6])) == pytest.approx(rows[0, 6], abs=1e-4)


def test_white_point_and_lab_of_the_white():
    # D65, CIE 1931 2 deg: X = 95.047, Y = 100, Z = 108.883 (CIE 015:2018, Table 11.3, 5 nm data;
    # the 1 nm sums differ in the third decimal).
    w = pg.white_point("D65", "1931-2")
    np.testing.assert_allclose(w, [95.047, 100.0, 108.883], atol=0.02)
    np.testing.assert_allclose(pg.xyz_to_lab(w, w), [100.0, 0.0, 0.0], atol=1e-12)
    # Y = 18.42 % of the white is L* = 50 (CIE 015:2018, Eq 8.1: 116 (0.1842)^(1/3) - 16).
    grey = pg.xyz_to_lab(np.array([[0.1842 * w[0], 0.1842 * w[1], 0.1842 * w[2]]]), w)
    np.testing.assert_allclose(grey[0], [116.0 * 0.1842 ** (1.0 / 3.0) - 16.0, 0.0, 0.0], atol=1e-9)
    lab = np.array([[50.0, 20.0, -10.0], [70.0, -5.0, 30.0]])
    np.testing.assert_allclose(pg.xyz_to_lab(pg.lab_to_xyz(lab, w), w), lab, atol=1e-10)


def test_camera_to_xyz_from_sensitivities():
    m = pg.camera_to_xyz("generic", white="D65")
    assert m.channels == ["r", "g", "b"] and m.to_xyz.shape == (3, 3)
    assert m.method == "sensitivities+white"
    back = pg.ColourMatrix.from_json(m.to_json())
    np.testing.assert_array_equal(back.to_xyz, m.to_xyz)
    camera = np.array([[0.2, 0.3, 0.4], [1.0, 0.0, 0.5]])
    np.testing.assert_allclose(m.apply(camera), camera @ m.to_xyz.T, rtol=1e-14)
    d200 = pg.camera_to_xyz(str(reference_data("camera_nikon_d200_ssf.csv")))
    assert d200.to_xyz.shape == (3, 3) and d200.method == "sensitivities"
