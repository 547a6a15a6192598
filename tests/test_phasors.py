"""Tests of flightdyn.phasors against the notes' statements on the mode shapes of the
Boeing 747, condition 2 (Section 5.2.1, Fig. 5.5; Section 5.3.1, Fig. 5.10)."""

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.errors import InputError
from flightdyn.phasors import Phasor, lag_deg, phasor


def mag(ph, state):
    return ph.magnitude[ph.index(state)]


# --- the notes' qualitative statements -----------------------------------------------

def test_short_period(lon):
    ph = phasor(lon, "short period")
    assert ph.states == ("u/u0", "alpha", "q", "theta")
    # "the airspeed variation in the short period mode is, indeed, negligibly small"
    assert np.argmin(ph.magnitude) == ph.index("u/u0")
    assert mag(ph, "u/u0") < 0.1
    # "theta lags the pitch rate q by substantially more than 90 degrees"
    assert lag_deg(ph, "theta", "q") > 110.0


def test_phugoid(lon):
    ph = phasor(lon, "phugoid")
    # "consist primarily of perturbations in airspeed and pitch angle"
    for big in ("u/u0", "theta"):
        for small in ("alpha", "q"):
            assert mag(ph, big) > mag(ph, small)
    # "theta lags the pitch rate q by almost exactly 90 degrees"
    assert lag_deg(ph, "theta", "q") == pytest.approx(90.0, abs=2.0)


def test_dutch_roll(lat):
    ph = phasor(lat, "dutch roll")
    assert ph.states == ("beta", "p", "phi", "r")
    # "all four state variables participate with significant amplitudes"
    assert np.all(ph.magnitude > 0.1)
    # "phi lags the roll rate p by almost exactly 90 degrees"
    assert lag_deg(ph, "phi", "p") == pytest.approx(90.0, abs=10.0)


def test_rolling_mode(lat):
    ph = phasor(lat, "roll")
    # "dominated by perturbations in bank angle phi and roll rate p, with a very small
    # amount of sideslip and negligible yaw rate"
    assert mag(ph, "beta") < 0.1 and mag(ph, "r") < 0.1
    assert max(mag(ph, "p"), mag(ph, "phi")) == 1.0 and min(mag(ph, "p"), mag(ph, "phi")) > 0.5


def test_spiral_mode(lat):
    ph = phasor(lat, "spiral")
    # "dominated by changes in bank angle ... the yaw rate is almost 2.5 times the roll rate"
    assert np.argmax(ph.magnitude) == ph.index("phi")
    assert 2.0 < mag(ph, "r") / mag(ph, "p") < 3.0


@pytest.mark.parametrize("name", ["roll", "spiral"])
def test_real_roots_have_phases_0_or_180(lat, name):
    ph = phasor(lat, name)
    assert set(ph.phase_deg.tolist()) <= {0.0, 180.0}
    assert np.all(ph.values.imag == 0.0)
    assert lag_deg(ph, "phi", "p") in (0.0, 180.0)


# --- exact relations from the kinematic rows of A ---------------------------------------

@pytest.mark.parametrize("axis, name, a, b", [
    ("lon", "short period", "theta", "q"), ("lon", "phugoid", "theta", "q"),
    ("lat", "dutch roll", "phi", "p"),
])
def test_integral_lags_its_rate_by_arg_lambda(lon, lat, axis, name, a, b):
    # theta' = q (last row of Eq. 5.44), phi' = p (third row of Eq. 5.85): in a mode
    # q = lambda theta, so theta lags q by arg(lambda), and |q| = |lambda| |theta|
    ph = phasor(lon if axis == "lon" else lat, name)
    lam = ph.eigenvalue
    assert lag_deg(ph, a, b) == pytest.approx(np.degrees(np.angle(lam)), abs=1e-9)
    assert mag(ph, b) == pytest.approx(abs(lam) * mag(ph, a), rel=1e-9)


def test_normalisation_and_reference(lon, lat):
    for plant in (lon, lat):
        for m in fd.modes(plant):
            ph = phasor(plant, m)
            assert isinstance(ph, Phasor) and ph.mode == m.name
            assert np.max(ph.magnitude) == pytest.approx(1.0, abs=1e-15)
            np.testing.assert_allclose(ph.magnitude, np.abs(ph.values), rtol=1e-15)
            assert ph.phase_deg[ph.index(ph.reference)] == 0.0
            assert np.all((ph.phase_deg > -180.0) & (ph.phase_deg <= 180.0))
            # the values are an eigenvector of the scaled plant (Eq. 5.33)
            s = plant.scaled()
            np.testing.assert_allclose(s.A @ ph.values, m.eigenvalue * ph.values, atol=1e-12)
    assert phasor(lon, "phugoid").reference == "q"
    assert phasor(lat, "dutch roll").reference == "p"


def test_dimensional_and_scaled_plants_agree(lon, lat):
    for plant in (lon, lat):
        for m in fd.modes(plant):
            a, b = phasor(plant, m.name), phasor(plant.scaled(), m.name)
            assert a.states == b.states
            np.testing.assert_allclose(a.values, b.values, atol=1e-12)


def test_other_reference_rotates_phases(lon):
    q_ref = phasor(lon, "short period")
    t_ref = phasor(lon, "short period", reference="theta")
    np.testing.assert_allclose(t_ref.magnitude, q_ref.magnitude, rtol=1e-12)
    assert lag_deg(t_ref, "theta", "q") == pytest.approx(lag_deg(q_ref, "theta", "q"), abs=1e-9)
    assert t_ref.phase_deg[t_ref.index("q")] == pytest.approx(lag_deg(q_ref, "theta", "q"))


def test_lag_range_and_antisymmetry(lon):
    ph = phasor(lon, "short period")
    for a in ph.states:
        for b in ph.states:
            d = lag_deg(ph, a, b)
            assert -180.0 < d <= 180.0
            if abs(d) < 179.999:
                assert lag_deg(ph, b, a) == pytest.approx(-d, abs=1e-9)


def test_generic_plant_uses_largest_component():
    smd = fd.spring_mass_damper(0.2, 3.0)  # states x, xdot; |xdot| = wn |x| in the mode
    ph = phasor(smd, "oscillatory")
    assert ph.states == ("x", "xdot") and ph.reference == "xdot"
    assert mag(ph, "x") == pytest.approx(1 / 3.0, rel=1e-12)
    # x lags xdot by arg(lambda) = 90 + asin(zeta) degrees
    assert lag_deg(ph, "x", "xdot") == pytest.approx(90 + np.degrees(np.arcsin(0.2)), abs=1e-9)


def test_bad_input(lon, lat):
    with pytest.raises(InputError, match="^mode"):
        phasor(lon, "spiral")
    with pytest.raises(InputError, match="^state"):
        phasor(lon, "phugoid", reference="p")
    with pytest.raises(InputError, match="^reference"):
        phasor(lon, "phugoid", reference=2)
    with pytest.raises(InputError, match="^state"):
        lag_deg(phasor(lat, "roll"), "theta", "p")
    with pytest.raises(InputError, match="^phasor"):
        lag_deg("roll", "phi", "p")
