"""The dam break's figures (sph3d.cases.dambreak) on series whose answer is known:
the impulse against the closed-form integral, the lag measure against a shift put
into the measured H2 series, the level layer's potential energy against its
closed form, the transducer's low-pass against the first-order ramp response. Tolerances: round-off for the integrals (trapezoidal on a linear
series is exact), and the lag's search step (0.005 s) for the shift."""

import numpy as np
import pytest

from sph3d.cases import dambreak as db


def test_impulse_is_the_integral_over_the_window():
    t = np.linspace(0.0, 1.0, 1001)
    # linear between samples: the trapezoidal rule is exact, the window's ends off the samples
    assert db.impulse(t, 3.0 * t + 1.0, 0.3815, 0.5003) == pytest.approx(
        1.5 * (0.5003 ** 2 - 0.3815 ** 2) + (0.5003 - 0.3815), rel=1e-12)
    assert db.impulse(t, t, 0.9, 1.2) is None    # the series ends before the window does
    f = db.pressure_figures(t, np.where((t > 0.4) & (t < 0.45), 1.0e4, 0.0))
    assert f["impulse_0.38_0.5"] == pytest.approx(1.0e4 * 0.05, rel=0.05)    # one sample's width either side


def test_lag_finds_a_shift_put_into_the_measurement():
    te, h2, _ = db.marin_heights()
    ts = np.arange(0.0, 6.0, 0.005)
    for shift in (0.0, 0.1, 0.2):
        hs = np.interp(ts - shift, te, h2)
        lag, rms = db.best_lag(ts, hs, te, h2, 2.5, 6.0)
        assert abs(lag - shift) <= 0.005 + 1e-9 and rms < 1e-3, (shift, lag, rms)


def test_rest_potential_of_a_level_layer():
    # a layer deeper than the box: rho g (A d^2/2 - box footprint x height^2/2), d from the volume
    V, A, foot, bz = 0.6754, 3.22, 0.161 * 0.403, 0.161
    d = (V + foot * bz) / A
    assert db.rest_potential(V) == pytest.approx(1000.0 * 9.81 * (A * d * d / 2 - foot * bz * bz / 2), rel=1e-12)
    # shallower than the box: the layer around it only
    v = 0.1
    d = v / (A - foot)
    assert db.rest_potential(v) == pytest.approx(1000.0 * 9.81 * (A - foot) * d * d / 2, rel=1e-12)


def test_lowpass_is_the_first_order_response():
    # a ramp p = t through y' = (p - y)/tau from y(0) = 0: y = t - tau (1 - exp(-t/tau)); the filter
    # is exact for an input linear between samples (uneven samples here), so to round-off
    tau = 0.004
    t = np.cumsum(np.r_[0.0, np.random.default_rng(5).uniform(2e-4, 1e-3, 400)])
    y = db.lowpass(t, t, tau)
    assert np.allclose(y, t - tau * (1.0 - np.exp(-t / tau)), rtol=0, atol=1e-14)
    # a constant stays itself, and a short pulse loses its peak but keeps its integral (the impulse)
    assert np.allclose(db.lowpass(t, np.full_like(t, 3.0), tau), 3.0, rtol=0, atol=1e-13)
    tt = np.linspace(0.0, 1.0, 10001)
    p = np.where((tt > 0.40) & (tt < 0.405), 1.0e4, 0.0)
    y = db.lowpass(tt, p, tau)
    assert y.max() < 0.75 * p.max()
    assert db.impulse(tt, y, 0.38, 0.5) == pytest.approx(db.impulse(tt, p, 0.38, 0.5), rel=1e-6)
