"""Vectorised NumPy evaluations of reflectance models, written from the formulas of
docs/brdf.md and their sources (independent of the library): the tests compare
photogonio.Model.eval with them, scripts/bench-python-eval times them.

Each takes l, v: (N, 3) unit vectors in the local frame (z = normal) and per-channel parameter
arrays of length C, and returns f_r in 1/sr, (N, C); 0 where l_z <= 0 or v_z <= 0.
"""

import numpy as np


def _half(l, v):
    h = l + v
    return h / np.linalg.norm(h, axis=1, keepdims=True)


def _above(l, v):
    return ((l[:, 2] > 0.0) & (v[:, 2] > 0.0))[:, None]


def lambert(l, v, kd):
    """kd / pi [Sole2019, Eq 2.10]."""
    f = np.broadcast_to(np.asarray(kd, float) / np.pi, (len(l), len(kd)))
    return np.where(_above(l, v), f, 0.0)


def ggx(l, v, kd, f0, alpha):
    """kd/pi + D G2 F / (4 cos i cos r): Trowbridge-Reitz D = 1/(pi a^2 (h_x^2/a^2 + h_y^2/a^2 +
    h_z^2)^2) [Heitz2014, Eq 85], height-correlated Smith G2 = 1/(1 + L(l) + L(v)) with
    L(w) = (-1 + sqrt(1 + a^2 (w_x^2 + w_y^2)/w_z^2))/2 [Heitz2014, Eq 86, 99], Schlick
    F = f0 + (1 - f0)(1 - v.h)^5 [Schlick1994, Eq 24]."""
    kd, f0 = np.asarray(kd, float), np.asarray(f0, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = _half(l, v)
        a2 = alpha * alpha
        t = (h[:, 0] ** 2 + h[:, 1] ** 2) / a2 + h[:, 2] ** 2
        d = 1.0 / (np.pi * a2 * t * t)

        def lam(w):
            return 0.5 * (-1.0 + np.sqrt(1.0 + a2 * (w[:, 0] ** 2 + w[:, 1] ** 2) / w[:, 2] ** 2))

        g2 = 1.0 / (1.0 + lam(l) + lam(v))
        c = np.sum(v * h, axis=1)
        fresnel = f0[None, :] + (1.0 - f0[None, :]) * ((1.0 - c) ** 5)[:, None]
        f = kd[None, :] / np.pi + (d * g2 / (4.0 * l[:, 2] * v[:, 2]))[:, None] * fresnel
    return np.where(_above(l, v), f, 0.0)


def ward(l, v, kd, ks, alpha):
    """Isotropic Ward: kd/pi + ks exp(-tan^2 theta_h / a^2) / (4 pi a^2 sqrt(cos i cos r))
    [Ward1992]."""
    kd, ks = np.asarray(kd, float), np.asarray(ks, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = _half(l, v)
        tan2 = (1.0 - h[:, 2] ** 2) / h[:, 2] ** 2
        lobe = np.exp(-tan2 / alpha**2) / (4.0 * np.pi * alpha**2 * np.sqrt(l[:, 2] * v[:, 2]))
        f = kd[None, :] / np.pi + ks[None, :] * lobe[:, None]
    return np.where(_above(l, v), f, 0.0)


def fresnel_unpolarised(c, eta):
    """Exact unpolarised Fresnel reflectance of a dielectric, g^2 = eta^2 + c^2 - 1 [Cook1982]."""
    g = np.sqrt(eta * eta + c * c - 1.0)
    a = (g - c) / (g + c)
    b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0)
    return 0.5 * a * a * (1.0 + b * b)


def abc(l, v, kd, a, b, c, eta):
    """kd/pi + A / (1 + B (1 - n.h))^C F(v.h; eta) G / (pi cos i cos r) [Low2012] with the
    Cook-Torrance G = min(1, 2 (n.h)(n.v)/(v.h), 2 (n.h)(n.l)/(v.h)) [Sole2019, Eq 2.17]."""
    kd, a = np.asarray(kd, float), np.asarray(a, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = _half(l, v)
        nh = h[:, 2]
        vh = np.sum(v * h, axis=1)
        g = np.minimum(1.0, np.minimum(2.0 * nh * v[:, 2] / vh, 2.0 * nh * l[:, 2] / vh))
        lobe = (1.0 + b * (1.0 - nh)) ** (-c) * fresnel_unpolarised(vh, eta) * g / (np.pi * l[:, 2] * v[:, 2])
        f = kd[None, :] / np.pi + a[None, :] * lobe[:, None]
    return np.where(_above(l, v), f, 0.0)


def random_directions(n, seed=1):
    """N pairs of unit vectors, uniform on the upper hemisphere, from a seeded generator."""
    rng = np.random.default_rng(seed)

    def hemisphere():
        w = rng.normal(size=(n, 3))
        w /= np.linalg.norm(w, axis=1, keepdims=True)
        w[:, 2] = np.abs(w[:, 2])
        return w

    return hemisphere(), hemisphere()
