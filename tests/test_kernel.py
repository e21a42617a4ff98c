"""The M5 quartic spline (docs/pair_sph3d.md): normalisation, gradient, closed form,
support and smoothness. Quadratures are Gauss-Legendre per polynomial piece, so
they are exact up to round-off: tolerance 1e-10 (the issue's) leaves ~1e3 margin."""

import math

import numpy as np
import pytest

import sph3d
from sph_reference import dw as dw_closed  # the piecewise derivative, shared with the pair checks

SIGMA3 = 1.0 / (20.0 * math.pi)
KNOTS = (0.0, 0.5, 1.5, 2.5)


def w_closed(q):
    """Piecewise closed form of the M5 shape, written independently of the C code."""
    if q < 0.5:
        return (2.5 - q) ** 4 - 5 * (1.5 - q) ** 4 + 10 * (0.5 - q) ** 4
    if q < 1.5:
        return (2.5 - q) ** 4 - 5 * (1.5 - q) ** 4
    if q < 2.5:
        return (2.5 - q) ** 4
    return 0.0


def radial_quad(f, h, n=12):
    """integral over R^3 of f(r) (radial) = 4 pi int r^2 f dr, per knot interval."""
    x, wts = np.polynomial.legendre.leggauss(n)
    total = 0.0
    for a, b in zip(KNOTS[:-1], KNOTS[1:]):
        r = 0.5 * (b - a) * h * x + 0.5 * (b + a) * h
        total += 0.5 * (b - a) * h * np.sum(wts * 4 * np.pi * r ** 2 * np.array([f(ri) for ri in r]))
    return total


@pytest.mark.parametrize("h", [0.3, 1.0, 2.7])
def test_normalised(h):
    assert abs(radial_quad(lambda r: sph3d.kernel_W(r, h), h) - 1.0) < 1e-10


@pytest.mark.parametrize("h", [0.3, 1.0])
def test_gradient_integrals(h):
    # int grad W dV = 0: radial part times the angular integral of the unit vector
    x, wts = np.polynomial.legendre.leggauss(16)
    th = 0.5 * np.pi * (x + 1)
    ph = np.pi * (x + 1)
    T, P = np.meshgrid(th, ph, indexing="ij")
    Wt = np.outer(wts, wts) * 0.5 * np.pi * np.pi * np.sin(T)
    ang = np.array([np.sum(Wt * np.sin(T) * np.cos(P)), np.sum(Wt * np.sin(T) * np.sin(P)), np.sum(Wt * np.cos(T))])
    radial = radial_quad(lambda r: sph3d.kernel_dWdr(r, h), h) / (4 * np.pi)
    assert np.all(np.abs(radial * ang) < 1e-10)
    # int x dW/dx dV = -int W dV = -1 (by parts): checks dW/dr against W itself
    xdx = radial_quad(lambda r: r * sph3d.kernel_dWdr(r, h) / 3.0, h)
    assert abs(xdx + 1.0) < 1e-10


def test_closed_form():
    h = 0.8
    for q in np.linspace(0.0, 3.0, 601):
        assert sph3d.kernel_W(q * h, h) == pytest.approx(SIGMA3 * w_closed(q) / h ** 3, rel=1e-13, abs=1e-15)
        assert sph3d.kernel_dWdr(q * h, h) == pytest.approx(SIGMA3 * dw_closed(q) / h ** 4, rel=1e-13, abs=1e-14)
    assert sph3d.kernel_W(0.0, h) == pytest.approx(14.375 * SIGMA3 / h ** 3, rel=1e-15)


def test_numpy_kernel_is_the_library_one():
    # sph3d.analysis's vectorised W and dW/dr (the tools' and the analyses' kernel) against the C kernel the
    # pair style uses, over the support and past it: the same polynomials, so round-off only (1e-13)
    from sph3d import analysis
    h = 0.8
    q = np.linspace(0.0, 3.0, 601)
    np.testing.assert_allclose(analysis.kernel_W(q * h, h), [sph3d.kernel_W(v * h, h) for v in q],
                               rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(analysis.kernel_dWdr(q * h, h), [sph3d.kernel_dWdr(v * h, h) for v in q],
                               rtol=1e-13, atol=1e-14)


def test_compact_support():
    h = 1.3
    for r in (2.5 * h, 2.5 * h * (1 + 1e-12), 3 * h, 10 * h):
        assert sph3d.kernel_W(r, h) == 0.0
        assert sph3d.kernel_dWdr(r, h) == 0.0
    assert sph3d.kernel_W(2.5 * h * (1 - 1e-3), h) > 0.0


@pytest.mark.parametrize("knot", [0.5, 1.5, 2.5])
def test_smooth_at_knots(knot):
    # W, W', W'' continuous: left and right limits agree to O(eps) (eps = 1e-9;
    # the next derivative is at most 240 in these units, so a change < 1e-6 means no jump;
    # a jump of the pieces would be O(1))
    eps = 1e-9
    for f in (sph3d.kernel_w, sph3d.kernel_dw, sph3d.kernel_d2w):
        assert abs(f(knot - eps) - f(knot + eps)) < 1e-6
