"""Tests of flightdyn.flightpath: the physics of the modes' flight paths (issue 16).

References are independent of the code under test: Lanchester's energy exchange
(u0 du = -g0 dh, so |dh|/|du| = u0/g0 with g0 = 32.174 ft/s^2 of the notes), the
notes' Dutch-roll period T = 8.45 s (Eq. 5.96), closed forms for a pure real mode,
eigenvector phasors (fd.phasor, Figs. 5.5/5.10), and a second integration method
(scipy.integrate.solve_ivp of the kinematic ODE written out here, and trapezoid
integrals of the states).
"""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid, solve_ivp

import flightdyn as fd
from flightdyn.errors import InputError

G0_NOTES = 32.174  # ft/s^2, Eq. (5.77)


@pytest.fixture(scope="module")
def fc10(b747):
    return b747.condition(10)


def _fit(t, y, lam):
    """Least-squares y(t) = c + Re(a e^{lam t}): returns (c, complex a)."""
    e = np.exp(lam * t)
    M = np.column_stack([np.ones_like(t), e.real, -e.imag])
    (c, ar, ai), *_ = np.linalg.lstsq(M, y, rcond=None)
    resid = y - M @ np.array([c, ar, ai])
    assert np.max(np.abs(resid)) < 1e-6 * max(1.0, np.max(np.abs(y)))  # a pure mode
    return c, complex(ar, ai)


def _mode(plant, name):
    return next(m for m in fd.modes(plant) if m.name == name)


# -- the undisturbed straight line --------------------------------------------------------

@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
@pytest.mark.parametrize("scaled", [False, True])
def test_zero_initial_condition_is_the_straight_line(fc2, axis, scaled):
    plant = fd.longitudinal(fc2) if axis == "longitudinal" else fd.lateral(fc2)
    plant = plant.scaled() if scaled else plant
    t = np.linspace(0.0, 120.0, 241)
    for x0 in (None, np.zeros(4)):
        fp = fd.flight_path(plant, x0, t)
        for name in ("x", "h", "y", "u", "theta", "alpha", "gamma", "psi", "phi", "beta", "chi"):
            assert np.all(getattr(fp, name) == 0.0), name
        np.testing.assert_allclose(fp.distance, fc2.u0 * t, rtol=1e-15)
        np.testing.assert_allclose(fp.along, fc2.u0 * t, rtol=1e-15)
        assert fp.axis == axis and fp.mode is None


# -- longitudinal: Lanchester's energy exchange ----------------------------------------------

def test_phugoid_exchanges_height_for_speed_lanchester(fc2):
    """|dh|/|du| = u0/g0 within a few per cent at condition 2, nearly in anti-phase."""
    lon = fd.longitudinal(fc2)
    lam = _mode(lon, "phugoid").eigenvalue
    t = np.linspace(0.0, 200.0, 2001)
    fp = fd.flight_path(lon, "phugoid", t, amplitude=1.0)
    assert fp.mode == "phugoid"
    _, a_h = _fit(t, fp.h, lam)
    _, a_u = _fit(t, fp.u, lam)
    ratio = abs(a_h) / abs(a_u)  # [ft per ft/s]
    lanchester = fc2.u0 / G0_NOTES  # energy: u0 du + g0 dh = 0
    assert ratio == pytest.approx(lanchester, rel=0.03)
    phase = np.degrees(np.angle(a_h / a_u)) % 360.0
    assert abs(phase - 180.0) < 10.0  # nearly anti-phase
    # highest when slowest: over the second cycle the height peak and the speed trough
    # are within 5 % of a period of each other
    T = 2 * np.pi / lam.imag
    k = (t >= T) & (t < 2 * T)
    t_hmax, t_umin = t[k][np.argmax(fp.h[k])], t[k][np.argmin(fp.u[k])]
    assert abs(t_hmax - t_umin) < 0.05 * T
    # the energy height h + u0 u / g0 changes far less than either part
    assert np.ptp(fp.energy_height) < 0.1 * np.ptp(fp.h)


def test_short_period_changes_height_far_less_than_phugoid(fc2):
    """Same angle-of-attack amplitude (0.01 rad): the short period hardly climbs."""
    lon_s = fd.longitudinal(fc2).scaled()
    t = np.linspace(0.0, 300.0, 3001)
    sp = fd.flight_path(lon_s, "short period", t, amplitude=0.01, state="alpha")
    ph = fd.flight_path(lon_s, "phugoid", t, amplitude=0.01, state="alpha")
    # the modal alpha amplitude really is 0.01 rad in both
    for fp, name in ((sp, "short period"), (ph, "phugoid")):
        _, a = _fit(t, fp.alpha, _mode(lon_s, name).eigenvalue)
        assert abs(a) == pytest.approx(0.01, rel=1e-9)
    assert np.ptp(sp.h) < 0.05 * np.ptp(ph.h)
    # and the short period's speed change is small too (Fig. 5.5: u/u0 too small to see)
    assert np.ptp(sp.u) < 0.05 * np.ptp(ph.u)


def test_short_period_flight_path_angle_lags_pitch(fc2):
    """gamma = theta - alpha and h' = u0 gamma: the height is the integral of u0 gamma."""
    lon_s = fd.longitudinal(fc2).scaled()
    t = np.linspace(0.0, 20.0, 4001)
    fp = fd.flight_path(lon_s, "short period", t, amplitude=0.01, state="alpha")
    np.testing.assert_allclose(fp.gamma, fp.theta - fp.alpha, atol=1e-15)
    h_trap = cumulative_trapezoid(fc2.u0 * fp.gamma, t, initial=0.0)
    np.testing.assert_allclose(fp.h, h_trap, atol=1e-5 * np.ptp(fp.h))


# -- lateral: spiral ground tracks -------------------------------------------------------

@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_stable_spiral_turns_toward_the_lower_wing_and_straightens(fc2, sign):
    lat = fd.lateral(fc2)
    lam = _mode(lat, "spiral").eigenvalue.real
    assert lam == pytest.approx(-0.04641, abs=5e-5)  # Eq. (5.93)
    t = np.linspace(0.0, 200.0, 401)
    fp = fd.flight_path(lat, "spiral", t, amplitude=sign * 0.1, state="phi")
    assert fp.phi[0] == pytest.approx(sign * 0.1)  # right wing down for sign > 0
    psi_rate = np.diff(fp.psi)
    assert np.all(np.sign(psi_rate) == sign)  # turns toward the lower wing throughout
    assert np.all(np.sign(fp.y[1:]) == sign)  # and drifts that way
    # straightens: turn rate r = r0 e^{lam t} dies out, the heading tends to -r0/lam
    r0 = fp.response.state("r")[0]
    psi_inf = -r0 / lam  # closed form of int_0^inf r0 e^{lam t} dt
    np.testing.assert_allclose(fp.psi, r0 * (np.exp(lam * t) - 1.0) / lam, rtol=1e-9,
                               atol=1e-12)
    assert abs(fp.psi[-1] - psi_inf) < 0.001 * abs(psi_inf)
    assert abs(psi_rate[-1]) < 1e-3 * abs(psi_rate[0])
    # curvature of the ground track, d(chi)/ds, falls to zero
    curvature = np.gradient(fp.chi, fp.distance)
    assert abs(curvature[-1]) < 0.01 * np.max(np.abs(curvature))


def test_unstable_spiral_tightens(fc10):
    lat = fd.lateral(fc10)
    lam = _mode(lat, "spiral").eigenvalue.real
    assert lam > 0
    t = np.linspace(0.0, 300.0, 601)
    fp = fd.flight_path(lat, "spiral", t, amplitude=0.05, state="phi")
    assert "spiral" in fp.response.unstable_modes
    r = fp.response.state("r")
    assert np.all(np.diff(r) > 0) and r[0] > 0  # the turn rate grows
    np.testing.assert_allclose(r, r[0] * np.exp(lam * t), rtol=1e-9)
    assert np.all(np.diff(fp.phi) > 0)  # the bank steepens
    assert np.all(np.diff(fp.psi, 2) > 0)  # heading accelerates: the turn tightens
    assert np.all(fp.y[1:] > 0)  # toward the lower (right) wing


# -- lateral: Dutch roll ---------------------------------------------------------------

def _up_crossings(t, y):
    k = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def test_dutch_roll_heading_and_bank_oscillate_with_the_phasor_phase(fc2):
    lat_s = fd.lateral(fc2).scaled()
    ph = fd.phasor(lat_s, "dutch roll")
    t = np.linspace(0.0, 400.0, 40001)
    fp = fd.flight_path(lat_s, "dutch roll", t, amplitude=0.05)
    psi_final = fp.psi[-1]  # the Dutch roll has died out (t_half ~ 8.6 s) by 400 s
    tc = t < 60.0
    up_phi = _up_crossings(t[tc], fp.phi[tc])
    up_psi = _up_crossings(t[tc], fp.psi[tc] - psi_final)
    # both at the Dutch-roll period, T = 8.45 s (Eq. 5.96)
    assert np.mean(np.diff(up_phi)) == pytest.approx(8.45, rel=0.005)
    assert np.mean(np.diff(up_psi)) == pytest.approx(8.45, rel=0.005)
    # phase of psi against phi from the phasor: psi' = r, so psi = r / lambda
    lam = ph.eigenvalue
    v_phi, v_psi = ph.values[ph.index("phi")], ph.values[ph.index("r")] / lam
    expected_lag = np.angle(v_phi / v_psi)  # [rad] psi lags phi by this much
    # up-crossings of a damped cosine are shifted equally, so the time lag gives the phase
    lag = (up_psi[1] - up_phi[1]) * lam.imag
    lag = (lag - expected_lag + np.pi) % (2 * np.pi) - np.pi + expected_lag
    assert np.degrees(lag) == pytest.approx(np.degrees(expected_lag), abs=1.0)
    # the amplitudes follow the phasor magnitudes too
    _, a_phi = _fit(t, fp.phi, lam)
    _, a_psi = _fit(t, fp.psi, lam)
    assert abs(a_psi / a_phi) == pytest.approx(abs(v_psi / v_phi), rel=1e-6)


def test_dutch_roll_track_is_nearly_straight(fc2):
    """The skater: heading swings, the course chi = psi + beta far less (cf. Eq. 5.111)."""
    lat_s = fd.lateral(fc2).scaled()
    t = np.linspace(0.0, 30.0, 601)
    fp = fd.flight_path(lat_s, "dutch roll", t, amplitude=0.05)
    swing = np.ptp(fp.psi - fp.chi[-1])
    assert np.ptp(fp.chi) < 0.5 * np.ptp(fp.psi)
    assert swing > 0
    np.testing.assert_allclose(fp.chi, fp.psi + fp.beta, atol=1e-15)


# -- a second method ---------------------------------------------------------------------

def _ivp_lon(lon, x0, t, de=0.0):
    """solve_ivp of (u, w, q, theta, x, h)' with x' = u, h' = u0 theta - w, dimensional."""
    A, B, u0 = lon.A, lon.B[:, 0], lon.u0

    def f(_, z):
        s = z[:4]
        return np.concatenate([A @ s + B * de, [s[0], u0 * s[3] - s[1]]])

    sol = solve_ivp(f, (t[0], t[-1]), np.concatenate([x0, [0.0, 0.0]]), t_eval=t,
                    method="DOP853", rtol=1e-11, atol=1e-12)
    return sol.y.T


def _ivp_lat(lat, x0, t, da_until=0.0, da=0.0):
    """solve_ivp of (v, p, phi, r, psi, y)' with psi' = r, y' = u0 psi + v, dimensional."""
    A, B, u0 = lat.A, lat.B[:, 1], lat.u0

    def f(tt, z):
        s = z[:4]
        eta = da if tt < da_until else 0.0
        return np.concatenate([A @ s + B * eta, [s[3], u0 * z[4] + s[0]]])

    z0 = np.concatenate([x0, [0.0, 0.0]])
    if da_until > 0.0:  # integrate the pulse and the rest separately (no step inside)
        first = solve_ivp(f, (t[0], da_until), z0, method="DOP853", rtol=1e-11, atol=1e-12)
        z0, t0 = first.y[:, -1], da_until
    else:
        t0 = t[0]
    k = t >= t0
    sol = solve_ivp(f, (t0, t[-1]), z0, t_eval=t[k], method="DOP853", rtol=1e-11, atol=1e-12)
    return k, sol.y.T


#: Column of each FlightPath field in the solve_ivp references: _ivp_lon gives
#: (u, w, q, theta, x, h), _ivp_lat (v, p, phi, r, psi, y).
_REF_COLUMNS = {"u": 0, "theta": 3, "x": 4, "h": 5, "phi": 2, "psi": 4, "y": 5}


def _assert_matches(fp, ref, names, k=slice(None)):
    """fp's ``names`` (at samples k) equal the reference columns to 1e-7 of their range."""
    for name in names:
        col = ref[:, _REF_COLUMNS[name]]
        np.testing.assert_allclose(getattr(fp, name)[k], col, atol=1e-7 * np.ptp(col),
                                   err_msg=name)


def test_free_longitudinal_path_matches_solve_ivp_on_both_plants(fc2, lon):
    x0 = np.array([5.0, -3.0, 0.01, 0.02])  # ft/s, ft/s, rad/s, rad
    t = np.linspace(0.0, 100.0, 501)
    ref = _ivp_lon(lon, x0, t)
    for plant, x in ((lon, x0), (lon.scaled(), lon.scaled().scale * x0)):
        fp = fd.flight_path(plant, x, t)
        _assert_matches(fp, ref, ("u", "x", "h", "theta"))
        np.testing.assert_allclose(fp.alpha, ref[:, 1] / fc2.u0, atol=1e-9)


def test_free_lateral_path_matches_solve_ivp_on_both_plants(fc10):
    lat = fd.lateral(fc10)
    x0 = np.array([4.0, 0.02, 0.05, -0.01])  # ft/s, rad/s, rad, rad/s
    t = np.linspace(0.0, 80.0, 401)
    _, ref = _ivp_lat(lat, x0, t)
    for plant, x in ((lat, x0), (lat.scaled(), lat.scaled().scale * x0)):
        fp = fd.flight_path(plant, x, t)
        _assert_matches(fp, ref, ("psi", "y", "phi"))
        np.testing.assert_allclose(fp.beta, ref[:, 0] / fc10.u0, atol=1e-9)


def test_elevator_step_path_matches_solve_ivp(lon):
    t = np.linspace(0.0, 120.0, 601)
    fp = fd.flight_path(lon, None, t, inputs={"delta_e": fd.step_input(t, -0.01)})
    ref = _ivp_lon(lon, np.zeros(4), t, de=-0.01)
    _assert_matches(fp, ref, ("h", "x"))
    assert fp.response.u is not None and fp.response.u[0, 0] == -0.01
    assert fp.h[40] > 0  # trailing edge up: the nose comes up and it climbs at first


def test_aileron_pulse_path_matches_solve_ivp(lat):
    t = np.linspace(0.0, 60.0, 601)  # dt = 0.1 s, the pulse ends on a grid time
    fp = fd.flight_path(lat, None, t, inputs={"delta_a": fd.pulse_input(t, 2.0, 0.02)})
    k, ref = _ivp_lat(lat, np.zeros(4), t, da_until=2.0, da=0.02)
    _assert_matches(fp, ref, ("psi", "y", "phi"), k)


def test_kinematics_are_integrals_of_the_states(fc2):
    """Trapezoid integrals of x' = u and y' = u0 psi + v agree with the exact path."""
    lon_s, lat_s = fd.longitudinal(fc2).scaled(), fd.lateral(fc2).scaled()
    t = np.linspace(0.0, 60.0, 12001)
    fp = fd.flight_path(lon_s, "phugoid", t, amplitude=0.1)
    np.testing.assert_allclose(fp.x, cumulative_trapezoid(fp.u, t, initial=0.0),
                               atol=1e-5 * np.ptp(fp.x))
    fp = fd.flight_path(lat_s, "dutch roll", t, amplitude=0.05)
    r = fp.response.state("r")
    np.testing.assert_allclose(fp.psi, cumulative_trapezoid(r, t, initial=0.0),
                               atol=1e-5 * np.ptp(fp.psi))
    np.testing.assert_allclose(fp.y, cumulative_trapezoid(fc2.u0 * fp.chi, t, initial=0.0),
                               atol=1e-5 * np.ptp(fp.y))


# -- mode initial conditions and amplitudes ------------------------------------------------

def test_mode_initial_condition_and_amplitude(fc2):
    lat_s = fd.lateral(fc2).scaled()
    t = np.linspace(0.0, 10.0, 11)
    fp = fd.flight_path(lat_s, "roll", t, amplitude=0.2)
    np.testing.assert_allclose(fp.response.x[0], 0.2 * fd.mode_initial_condition(lat_s, "roll"))
    # a Mode of the dimensional plant selects the same mode of the scaled one
    m = _mode(fd.lateral(fc2), "roll")
    fp2 = fd.flight_path(lat_s, m, t, amplitude=0.2)
    np.testing.assert_allclose(fp2.phi, fp.phi, rtol=1e-9)
    # state= on the dimensional plant converts: 'beta' is v/u0 there
    lat = fd.lateral(fc2)
    fp3 = fd.flight_path(lat, "dutch roll", t, amplitude=0.01, state="beta")
    _, a = _fit(t, fp3.beta, _mode(lat, "dutch roll").eigenvalue)
    assert abs(a) == pytest.approx(0.01, rel=1e-9)  # 0.01 rad of sideslip, not 0.01 ft/s
    fp4 = fd.flight_path(lat, "dutch roll", t, amplitude=0.01 * fc2.u0, state="v")
    np.testing.assert_allclose(fp4.beta, fp3.beta, rtol=1e-12, atol=1e-15)


def test_response_holds_the_plant_states(fc2):
    """fp.response is the plant's own response: it converts like fd.simulate's."""
    lon = fd.longitudinal(fc2)
    t = np.linspace(0.0, 30.0, 61)
    x0 = fd.mode_initial_condition(lon, "short period")
    fp = fd.flight_path(lon, x0, t)
    ref = fd.simulate(lon, t, x0)
    np.testing.assert_allclose(fp.response.x, ref.x, rtol=1e-9, atol=1e-12 * np.abs(ref.x).max())
    np.testing.assert_allclose(fp.response.state("alpha"), fp.alpha, rtol=1e-12)
    assert fp.response.states == lon.states and fp.response.message == ref.message


def test_flight_path_plant_rows(fc2):
    """The appended rows, by hand: h' = u0 theta - w becomes u0 (theta - alpha) scaled."""
    lon_s = fd.longitudinal(fc2).scaled()
    aug = fd.flight_path_plant(lon_s)
    assert aug.states == ("u/u0", "alpha", "q", "theta", "x", "h")
    u0 = fc2.u0
    np.testing.assert_allclose(aug.A[4], [u0, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(aug.A[5], [0, -u0, 0, u0, 0, 0])
    lat = fd.lateral(fc2)
    aug = fd.flight_path_plant(lat)
    assert aug.states == ("v", "p", "phi", "r", "psi", "y")
    np.testing.assert_allclose(aug.A[4], [0, 0, 0, 1, 0, 0])
    np.testing.assert_allclose(aug.A[5], [1, 0, 0, 0, u0, 0])
    np.testing.assert_array_equal(aug.A[:4, :4], lat.A)
    np.testing.assert_array_equal(aug.B[4:], 0.0)


# -- bad input ---------------------------------------------------------------------------

def test_bad_input_raises_input_error(fc2):
    lon = fd.longitudinal(fc2)
    t = np.linspace(0.0, 10.0, 11)
    bad = [
        (lambda: fd.flight_path(lon.A, None, t), "plant"),
        (lambda: fd.flight_path(fd.spring_mass_damper(0.1, 1.0), None, t), "plant"),
        (lambda: fd.flight_path(lon, [1.0, 2.0], t), "x0"),
        (lambda: fd.flight_path(lon, [1.0, 2.0, np.nan, 0.0], t), "x0"),
        (lambda: fd.flight_path(lon, "dutch roll", t), "x0"),
        (lambda: fd.flight_path(lon, {"u": 1}, t), "x0"),
        (lambda: fd.flight_path(lon, "phugoid", t, amplitude=np.inf), "amplitude"),
        (lambda: fd.flight_path(lon, "phugoid", t, amplitude="big"), "amplitude"),
        (lambda: fd.flight_path(lon, np.zeros(4), t, state="alpha"), "state"),
        (lambda: fd.flight_path(lon, "phugoid", t, state="beta"), "state"),
        (lambda: fd.flight_path(lon, "phugoid", t[::-1]), "t"),
        (lambda: fd.flight_path(lon, None, t, inputs={"delta_a": np.zeros(11)}), "inputs"),
        (lambda: fd.flight_path(lon, None, t, inputs={"delta_e": np.zeros(3)}), "inputs"),
    ]
    for call, word in bad:
        with pytest.raises(InputError, match=word):
            call()


def test_climbing_trim_is_refused(fc2):
    climbing = dataclasses.replace(fc2, theta0=0.1)
    for plant in (fd.longitudinal(climbing), fd.lateral(climbing),
                  fd.longitudinal(climbing).scaled()):
        with pytest.raises(InputError, match="level trim"):
            fd.flight_path(plant, None, [0.0, 1.0])


def test_result_is_frozen_and_read_only(fc2):
    fp = fd.flight_path(fd.longitudinal(fc2), "phugoid", np.linspace(0.0, 10.0, 11))
    with pytest.raises(dataclasses.FrozenInstanceError):
        fp.h = None
    with pytest.raises(ValueError):
        fp.h[0] = 1.0
