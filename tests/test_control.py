"""Tests of flightdyn.control: transfer functions, frequency responses, input responses,
feedback and the gain locus (issue 15).

References are independent of the code under test: numpy eigenvalues, a polynomial
determinant by Laplace expansion (Cramer's rule), direct evaluation of
c (j omega I - A)^-1 b with numpy.linalg.solve, scipy.signal.lsim, closed forms of the
spring-mass-damper (Eq. 5.8) and hand computations from Tables 5.3/5.4 of the notes.
"""

import math

import numpy as np
import pytest
from scipy import signal

import flightdyn as fd
from flightdyn.errors import InputError


def _poly_det(M):
    """Determinant of a square matrix of np.poly1d entries by Laplace expansion."""
    n = len(M)
    if n == 1:
        return M[0][0]
    total = np.poly1d([0.0])
    for j in range(n):
        minor = [row[:j] + row[j + 1:] for row in M[1:]]
        term = M[0][j] * _poly_det(minor)
        total = total + term if j % 2 == 0 else total - term
    return total


def _cramer_numerator(A, b, k):
    """Numerator of x_k(s)/eta(s) by Cramer's rule on (sI - A) x = b eta: det of sI - A
    with column k replaced by b, as a polynomial in s (highest power first)."""
    n = A.shape[0]
    M = [[np.poly1d([1.0, -A[i, j]]) if i == j else np.poly1d([-A[i, j]]) for j in range(n)]
         for i in range(n)]
    for i in range(n):
        M[i][k] = np.poly1d([b[i]])
    return np.trim_zeros(_poly_det(M).coeffs, "f")


def _sorted(z):
    z = np.asarray(z, dtype=complex)
    return z[np.lexsort((z.imag, z.real))]


# -- transfer functions ---------------------------------------------------------------

@pytest.mark.parametrize("axis,inp,out", [
    ("lon", "delta_e", "q"), ("lon", "delta_e", "theta"), ("lon", "delta_e", "u"),
    ("lat", "delta_a", "p"), ("lat", "delta_r", "r"), ("lat", "delta_r", "v"),
])
def test_poles_are_the_eigenvalues_of_A(lon, lat, axis, inp, out):
    plant = lon if axis == "lon" else lat
    tf = fd.transfer_function(plant, inp, out)
    np.testing.assert_allclose(_sorted(tf.poles), _sorted(np.linalg.eigvals(plant.A)),
                               rtol=1e-9, atol=1e-12)
    assert tf.den[0] == 1.0
    np.testing.assert_allclose(tf.den, np.poly(plant.A), rtol=1e-10, atol=1e-14)


def test_q_delta_e_numerator_by_cramers_rule_condition_2(lon):
    """q/delta_e at condition 2: numerator det(sI - A with column q replaced by b)."""
    ref = _cramer_numerator(lon.A, lon.B[:, 0], 2)
    tf = fd.transfer_function(lon, "delta_e", "q")
    # degree 3 with an exact zero at s = 0 (q = s theta): ref[-1] is rounding only
    assert len(ref) == 4 and abs(ref[-1]) < 1e-12 * np.max(np.abs(ref))
    np.testing.assert_allclose(tf.num[:3], ref[:3], rtol=1e-9)
    assert tf.num[3] == 0.0
    # gain: the leading coefficient is the q row of B, M_delta_e (s^3 term of Cramer)
    assert tf.gain == pytest.approx(lon.B[2, 0], rel=1e-12)
    np.testing.assert_allclose(_sorted(tf.zeros), _sorted(np.roots(ref[:3]).tolist() + [0.0]),
                               rtol=1e-8, atol=1e-12)
    assert tf.dc_gain == 0.0 and tf.note == ""
    # theta/delta_e = (q/delta_e)/s: the same zeros without the one at the origin, and
    # its steady-state gain is the Cramer numerator's constant term over det(-A)
    th = fd.transfer_function(lon, "delta_e", "theta")
    np.testing.assert_allclose(th.num, ref[:3], rtol=1e-9)
    ref_th = _cramer_numerator(lon.A, lon.B[:, 0], 3)
    assert th.dc_gain == pytest.approx(ref_th[-1] / np.linalg.det(-lon.A), rel=1e-8)


def test_transfer_function_of_the_spring_mass_damper_closed_form():
    """x/F = 1 / (m (s^2 + 2 zeta wn s + wn^2)) (Eq. 5.8); dc gain 1/(m wn^2)."""
    zeta, wn, m = 0.3, 2.0, 4.0
    tf = fd.transfer_function(fd.spring_mass_damper(zeta, wn, m), "F", "x")
    np.testing.assert_allclose(tf.num, [1.0 / m], rtol=1e-14)
    np.testing.assert_allclose(tf.den, [1.0, 2 * zeta * wn, wn**2], rtol=1e-14)
    assert tf.zeros.size == 0
    assert tf.dc_gain == pytest.approx(1.0 / (m * wn**2), rel=1e-14)
    assert tf.short_form() == "x/F = 0.2500 / (s² + 1.200 s + 4.000)"
    v = fd.transfer_function(fd.spring_mass_damper(zeta, wn, m), "F", "xdot")
    assert v.short_form() == "xdot/F = 0.2500 s / (s² + 1.200 s + 4.000)"  # s x/F
    assert v.dc_gain == 0.0


def test_short_form_real_roots_and_signs():
    A = np.diag([-0.5, 0.25])  # poles -0.5 and +0.25
    plant = fd.StateSpace(A, [[2.0], [1.0]], ("a", "b"), ("", ""), ("u",), ("",))
    tf = fd.transfer_function(plant, "u", "a")
    assert tf.short_form() == "a/u = 2.000 (s - 0.2500) / (s - 0.2500)(s + 0.5000)"
    assert "unstable" in tf.note and tf.dc_gain == pytest.approx(2.0 / 0.5)


def test_dc_gain_inf_with_a_note_for_a_pole_at_the_origin():
    """x/F = 1/(s (s + 1)) for x'' = -x' + F: a free integrator."""
    plant = fd.StateSpace([[0.0, 1.0], [0.0, -1.0]], [[0.0], [1.0]], ("x", "xdot"),
                          ("", ""), ("F",), ("",))
    tf = fd.transfer_function(plant, "F", "x")
    assert tf.dc_gain == math.inf
    assert "origin" in tf.note
    assert tf.short_form() == "x/F = 1.000 / s(s + 1.000)"
    v = fd.transfer_function(plant, "F", "xdot")  # s/(s (s + 1)): cancels
    assert math.isnan(v.dc_gain) and "cancels" in v.note


def test_step_steady_state_is_the_dc_gain(lat):
    """A long aileron step: every state settles to dc_gain times the amplitude (the
    lateral plant of condition 2 is stable, spiral time constant ~22 s)."""
    t = np.linspace(0.0, 900.0, 1801)
    res = fd.step_response(lat, "delta_a", t, amplitude=0.01)
    for name in ("v", "p", "phi", "r"):
        tf = fd.transfer_function(lat, "delta_a", name)
        assert res.state(name)[-1] == pytest.approx(0.01 * tf.dc_gain, rel=1e-6, abs=1e-12)


def test_bad_names_list_the_valid_ones(lon, lat):
    with pytest.raises(InputError, match=r"input: 'delta_r'.*delta_e, delta_T"):
        fd.transfer_function(lon, "delta_r", "q")
    with pytest.raises(InputError, match=r"output: 'psi'.*v, p, phi, r"):
        fd.transfer_function(lat, "delta_r", "psi")
    with pytest.raises(InputError, match="output"):
        fd.transfer_function(lat, "delta_r", 3)
    with pytest.raises(InputError, match="input: 'elevator'"):
        fd.step_response(lon, "elevator", np.linspace(0, 1, 11))
    with pytest.raises(InputError, match="output: 'x'"):
        fd.feedback(lat, output="x", input="delta_r", gain=1.0)
    with pytest.raises(InputError, match="input: 'delta_e'.*delta_r, delta_a"):
        fd.feedback(lat, output="r", input="delta_e", gain=1.0)
    with pytest.raises(InputError, match="plant"):
        fd.transfer_function(lon.A, "delta_e", "q")
    with pytest.raises(InputError, match="washout"):
        fd.feedback(lat, gain=-1.0, washout=0.0)
    with pytest.raises(InputError, match="gain"):
        fd.feedback(lat, gain="big")


# -- frequency response ---------------------------------------------------------------

@pytest.mark.parametrize("axis,inp,out", [
    ("lon", "delta_e", "q"), ("lon", "delta_e", "u"), ("lat", "delta_a", "p"),
    ("lat", "delta_r", "r"),
])
def test_frequency_response_against_direct_evaluation(lon, lat, axis, inp, out):
    plant = lon if axis == "lon" else lat
    j, k = plant.inputs.index(inp), plant.states.index(out)
    w = np.logspace(-3, 1.5, 3000)  # dense: the phugoid (zeta 0.013) turns 180 deg fast
    fr = fd.frequency_response(fd.transfer_function(plant, inp, out), w)
    direct = np.array([np.linalg.solve(1j * wi * np.eye(4) - plant.A, plant.B[:, j])[k]
                       for wi in w])  # c (j w I - A)^-1 b
    np.testing.assert_allclose(fr.response, direct, rtol=1e-8)
    np.testing.assert_allclose(fr.magnitude_db, 20 * np.log10(np.abs(direct)), atol=1e-7)
    # phase: the same angle modulo 360 deg, and unwrapped (no jump of 180 deg or more)
    np.testing.assert_allclose(np.exp(1j * np.radians(fr.phase_deg)),
                               direct / np.abs(direct), atol=1e-8)
    assert np.all(np.abs(np.diff(fr.phase_deg)) < 90.0)
    assert -180.0 < fr.phase_deg[0] <= 180.0


def test_frequency_response_asymptotes_of_a_second_order_system():
    """x/F of the spring-mass-damper: 0 dB/decade at low w, -40 dB/decade and -180 deg
    at high w, |G(j wn)| = 1/(2 zeta wn^2 m) and -90 deg at resonance (Eq. 5.8)."""
    zeta, wn = 0.1, 1.0
    tf = fd.transfer_function(fd.spring_mass_damper(zeta, wn), "F", "x")
    fr = fd.frequency_response(tf, np.array([1e-4, 1.0, 1e3, 1e4]))
    assert fr.magnitude_db[0] == pytest.approx(0.0, abs=1e-6)
    assert fr.magnitude_db[1] == pytest.approx(20 * np.log10(1 / (2 * zeta)), abs=1e-9)
    assert fr.phase_deg[1] == pytest.approx(-90.0, abs=1e-9)
    assert fr.magnitude_db[3] - fr.magnitude_db[2] == pytest.approx(-40.0, abs=1e-3)
    assert fr.phase_deg[3] == pytest.approx(-180.0, abs=0.01)


def test_frequency_response_bad_arguments(lon):
    tf = fd.transfer_function(lon, "delta_e", "q")
    for bad in ([], [0.0, 1.0], [1.0, 0.5], [[1.0]], "fast"):
        with pytest.raises(InputError, match="w"):
            fd.frequency_response(tf, bad)
    with pytest.raises(InputError, match="tf"):
        fd.frequency_response(lon, [1.0])


# -- time responses to inputs -----------------------------------------------------------

@pytest.mark.parametrize("shape", ["step", "pulse", "doublet"])
def test_input_responses_against_lsim(lon, lat, shape):
    """Step, pulse and doublet responses equal scipy.signal.lsim (zero-order hold) of
    to_scipy() on the same grid, and the input shapes are the fd.*_input ones."""
    t = np.linspace(0.0, 60.0, 601)
    for plant, inp, amp in ((lon, "delta_e", -0.02), (lat.scaled(), "delta_r", 0.05)):
        j = plant.inputs.index(inp)
        if shape == "step":
            res = fd.step_response(plant, inp, t, amplitude=amp, t0=1.0)
            u = np.where(t >= 1.0 - 1e-9, amp, 0.0)
        elif shape == "pulse":
            res = fd.pulse_response(plant, inp, t, amplitude=amp, width=2.0, t0=1.0)
            u = np.where((t >= 1.0 - 1e-9) & (t < 3.0 - 1e-9), amp, 0.0)
        else:
            res = fd.doublet_response(plant, inp, t, amplitude=amp, width=2.0, t0=1.0)
            u = (np.where((t >= 1 - 1e-9) & (t < 3 - 1e-9), amp, 0.0)
                 - np.where((t >= 3 - 1e-9) & (t < 5 - 1e-9), amp, 0.0))
        U = np.zeros((t.size, plant.B.shape[1]))
        U[:, j] = u
        np.testing.assert_array_equal(res.u, U)
        _, _, x = signal.lsim(plant.to_scipy(), U, t, interp=False)
        scale = np.max(np.abs(x), axis=0)
        np.testing.assert_allclose(res.x / scale, x / scale, atol=1e-9)


# -- interoperability -----------------------------------------------------------------------

def test_to_scipy_round_trip(lat):
    s = lat.to_scipy()
    assert isinstance(s, signal.StateSpace)
    np.testing.assert_array_equal(s.A, lat.A)
    np.testing.assert_array_equal(s.B, lat.B)
    np.testing.assert_array_equal(s.C, np.eye(4))
    np.testing.assert_array_equal(s.D, np.zeros((4, 2)))
    # scipy's own transfer function of the same plant gives fd's q/delta_e-style numerator
    num, den = signal.ss2tf(s.A, s.B, s.C, s.D, input=1)
    tf = fd.transfer_function(lat, "delta_a", "p")
    np.testing.assert_allclose(np.polyval(num[1], 0.7j) / np.polyval(den, 0.7j), tf(0.7j),
                               rtol=1e-10)


def _control():
    try:
        import control
    except ImportError:
        return None
    return control


def test_to_control_round_trip(lat):
    control = _control()
    if control is None:
        print("python-control is not installed: to_control() round trip not run "
              "(install the optional extra: pip install -e '.[control]')")
        pytest.skip("python-control is not installed: the optional extra 'control' "
                    "(pip install -e '.[control]') runs this test")
    c = lat.scaled().to_control()
    assert list(c.state_labels) == ["beta", "p", "phi", "r"]
    assert list(c.input_labels) == ["delta_r", "delta_a"]
    assert list(c.output_labels) == ["beta", "p", "phi", "r"]
    np.testing.assert_allclose(_sorted(control.poles(c)), _sorted(np.linalg.eigvals(lat.A)),
                               rtol=1e-10)
    t = np.linspace(0.0, 30.0, 301)
    res = fd.step_response(lat.scaled(), "delta_r", t, amplitude=0.01)
    U = np.zeros((2, t.size))
    U[0] = 0.01
    out = control.forced_response(c, t, U)
    np.testing.assert_allclose(np.asarray(out.outputs).T, res.x, rtol=1e-6, atol=1e-10)


def test_to_control_without_the_package_names_it(lat, monkeypatch):
    import builtins

    real = builtins.__import__

    def no_control(name, *args, **kwargs):
        if name == "control":
            raise ImportError("No module named 'control'")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_control)
    with pytest.raises(InputError, match="python-control.*pip install control"):
        lat.to_control()


# -- feedback ------------------------------------------------------------------------------

def test_feedback_with_zero_gain_is_the_open_loop(lat):
    closed = fd.feedback(lat, output="r", input="delta_r", gain=0.0)
    np.testing.assert_array_equal(closed.A, lat.A)
    np.testing.assert_array_equal(closed.B, lat.B)
    assert closed.states == lat.states and closed.axis == lat.axis
    w = fd.feedback(lat, output="r", input="delta_r", gain=0.0, washout=2.0)
    assert w.states == lat.states + ("washout",)
    np.testing.assert_allclose(_sorted(np.linalg.eigvals(w.A)),
                               _sorted(np.append(np.linalg.eigvals(lat.A), -0.5)), rtol=1e-10)
    for o in ("v", "p", "phi", "r"):
        a = fd.transfer_function(lat, "delta_a", o)
        b = fd.transfer_function(w, "delta_a", o)
        s = np.array([0.05j, 0.3 + 0.8j, 2.0j])
        np.testing.assert_allclose(b(s), a(s), rtol=1e-9)


@pytest.mark.parametrize("tau", [None, 1.5])
def test_feedback_closed_loop_is_G_over_1_plus_KHG(lat, tau):
    """r/delta_r of the loop delta_r = cmd - K H(s) r equals G / (1 + K H G), with
    H = 1 or the washout tau s / (tau s + 1); other outputs G_y / (1 + K H G_r)."""
    K = -0.8
    closed = fd.feedback(lat, output="r", input="delta_r", gain=K, washout=tau)
    s = np.array([0.01j, 0.2j, 0.7j, 1.0 + 1.0j, 5.0j])
    H = np.ones_like(s) if tau is None else tau * s / (tau * s + 1.0)
    g_r = fd.transfer_function(lat, "delta_r", "r")(s)
    for o in ("v", "p", "phi", "r"):
        g = fd.transfer_function(lat, "delta_r", o)(s)
        got = fd.transfer_function(closed, "delta_r", o)(s)
        np.testing.assert_allclose(got, g / (1.0 + K * H * g_r), rtol=1e-8)


def test_feedback_velocity_feedback_adds_damping_closed_form():
    """Spring-mass-damper with F = -K xdot: c -> c + K, so 2 zeta' wn = 2 zeta wn + K/m."""
    zeta, wn, m, K = 0.1, 2.0, 2.0, 1.2
    closed = fd.feedback(fd.spring_mass_damper(zeta, wn, m), output="xdot", input="F", gain=K)
    lam = np.linalg.eigvals(closed.A)
    np.testing.assert_allclose(np.sort(np.abs(lam)), [wn, wn], rtol=1e-12)
    assert -lam.real[0] == pytest.approx(zeta * wn + K / (2 * m), rel=1e-12)


# -- gain locus, critical gains, the yaw damper ------------------------------------------

def test_gain_locus_roots_are_the_closed_loop_eigenvalues(lat):
    gains = np.linspace(0.0, -3.0, 121)
    for tau in (None, 3.0):
        loc = fd.gain_locus(lat, gains, washout=tau)
        assert loc.parameter == "gain"
        n = 4 if tau is None else 5
        assert loc.eigenvalues.shape == (121, n)
        for i in (0, 40, 120):
            ref = np.linalg.eigvals(fd.feedback(lat, "r", "delta_r", gains[i], tau).A)
            np.testing.assert_allclose(_sorted(loc.eigenvalues[i]), _sorted(ref), rtol=1e-9,
                                       atol=1e-12)
        # named at K = 0 by fd.modes (+ the washout root at -1/tau), continuous columns
        names0 = sorted(m.name for m in fd.modes(lat) for _ in m.roots)
        expect = sorted(names0 + ([] if tau is None else ["washout"]))
        assert sorted(loc.branch_names) == expect
        assert np.max(np.abs(np.diff(loc.eigenvalues, axis=0))) < 0.2
        dr = loc.eigenvalues[0][loc.branch_names == "dutch roll"]
        open_dr = [m for m in fd.modes(lat) if m.name == "dutch roll"][0].eigenvalue
        assert np.min(np.abs(dr - open_dr)) < 1e-10


def test_gain_critical_values_are_where_the_roots_say(b747):
    lat = fd.lateral(b747.condition(9))
    found = fd.gain_critical_values(lat, (0.0, -3.0), washout=3.0)
    kinds = [c.kind for c in found]
    assert "critical damping" in kinds
    for c in found:
        lam = np.linalg.eigvals(fd.feedback(lat, "r", "delta_r", c.value, 3.0).A)
        if c.kind == "critical damping":  # a double real root: two roots meet
            d = np.abs(lam[:, None] - lam[None, :]) + np.eye(5) * 1e9
            assert d.min() < 1e-4
        else:
            assert np.min(np.abs(lam.real)) < 1e-8


def test_gain_critical_values_spiral_boundary_condition_10(b747):
    """At condition 10 the open-loop spiral is unstable; yaw-rate feedback without washout
    stabilises it where det A(K) = 0: det(A - K b c) is affine in K (rank-one update),
    so K = det A / (det A - det(A - b c))."""
    lat = fd.lateral(b747.condition(10))
    found = [c for c in fd.gain_critical_values(lat, (0.0, -1.0)) if c.mode == "spiral"]
    b, c = lat.B[:, 0], np.eye(4)[3]
    d0, d1 = np.linalg.det(lat.A), np.linalg.det(lat.A - np.outer(b, c))
    assert len(found) == 1 and found[0].direction == "becomes stable"
    assert found[0].value == pytest.approx(d0 / (d0 - d1), rel=1e-8)


def test_gain_for_damping_meets_the_level_1_numbers_exactly(b747):
    """The smallest |K| with Dutch roll zeta >= 0.08 and zeta wn >= 0.15 (MIL-F-8785C
    Level 1, Category B): one constraint is active there, both hold, and a slightly
    smaller |K| violates it (checked on numpy eigenvalues of the closed loop)."""
    for cond, tau in (("9", None), ("9", 3.0), ("5", 3.0), ("10", None)):
        lat = fd.lateral(b747.condition(cond))
        K = fd.gain_for_damping(lat, (0.0, -3.0), zeta_min=0.08, zeta_wn_min=0.15,
                                washout=tau)
        assert K < 0

        def dr(gain, lat=lat, tau=tau):
            lam = np.linalg.eigvals(fd.feedback(lat, "r", "delta_r", gain, tau).A)
            pair = lam[lam.imag > 1e-6]
            p = pair[np.argmin(np.abs(pair - 0.9j))]  # the Dutch roll: the pair near 1 rad/s
            return -p.real / abs(p), -p.real

        z, s = dr(K)
        assert min(z - 0.08, s - 0.15) == pytest.approx(0.0, abs=1e-8)
        z2, s2 = dr(K * 0.99)
        assert min(z2 - 0.08, s2 - 0.15) < 0


def test_closed_loop_modes_named_along_the_locus(b747):
    lat = fd.lateral(b747.condition(9))
    ms = fd.closed_loop_modes(lat, -0.5, washout=3.0)
    names = [m.name for m in ms]
    assert "dutch roll" in names and "spiral" in names
    lam = np.linalg.eigvals(fd.feedback(lat, "r", "delta_r", -0.5, 3.0).A)
    roots = [r for m in ms for r in m.roots]
    np.testing.assert_allclose(_sorted(roots), _sorted(lam), rtol=1e-9, atol=1e-12)
    # the damper raises the Dutch roll damping above the open loop's 0.0472
    dr = [m for m in ms if m.name == "dutch roll"][0]
    open_dr = [m for m in fd.modes(lat) if m.name == "dutch roll"][0]
    assert dr.zeta > 2 * open_dr.zeta


# -- the input matrix: adverse yaw -------------------------------------------------------

def test_adverse_yaw_sign_change_of_N_delta_a_condition_2(fc2):
    """N_delta_a = Q S b C_n_delta_a / I_z = +0.0141 1/s^2 in the uncoupled B (Eq. 5.86);
    the product of inertia couples in L_delta_a (Eq. 5.85): (N_da + i_z L_da) / (1 - i_x
    i_z) = -0.0017, so the ailerons yaw the airplane away from the turn (adverse yaw).
    Hand computation from Table 5.4 (C_l_da = 0.0461, C_n_da = 0.0064, I_x = 14.3e6,
    I_z = 45.3e6, I_xz = -2.23e6 slug ft^2), u0 = 279.1 ft/s (notes, Eq. 5.91),
    rho = 0.0023769 slug/ft^3 at sea level, S = 5500 ft^2, b = 195.7 ft."""
    Q = 0.5 * 0.0023769 * 279.1**2
    N_da = Q * 5500 * 195.7 * 0.0064 / 45.3e6
    L_da = Q * 5500 * 195.7 * 0.0461 / 14.3e6
    i_x, i_z = -2.23e6 / 14.3e6, -2.23e6 / 45.3e6  # Eq. (5.90): -0.1559, -0.0492
    coupled = (N_da + i_z * L_da) / (1 - i_x * i_z)
    assert N_da == pytest.approx(0.0141, abs=5e-5) and coupled == pytest.approx(-0.0017,
                                                                                 abs=1e-4)
    uncoupled_B = fd.lateral(fc2, exact=False).B
    exact_B = fd.lateral(fc2).B
    j = fd.lateral(fc2).inputs.index("delta_a")
    assert uncoupled_B[3, j] == pytest.approx(N_da, rel=2e-3)
    assert exact_B[3, j] == pytest.approx(coupled, rel=2e-2)
    assert uncoupled_B[3, j] > 0 > exact_B[3, j]
    # the yaw-rate response to the ailerons starts negative (against a right roll)
    tf = fd.transfer_function(fd.lateral(fc2), "delta_a", "r")
    assert tf.gain == pytest.approx(exact_B[3, j], rel=1e-12) and tf.gain < 0


def test_short_period_plant_poles_are_the_approximation(fc2):
    sp = fd.short_period_plant(fc2)
    approx = fd.short_period_approximation(fc2)
    tf = fd.transfer_function(sp, "delta_e", "q")
    pole = tf.poles[tf.poles.imag > 0][0]
    assert pole == pytest.approx(approx.eigenvalue, rel=1e-10)
    # the notes' worked example (Eq. 5.67): wn = 0.897 1/s; zeta = 0.617 with the unrounded
    # M_wdot (the notes' 0.612 uses M_alphadot rounded to -0.056, see test_approximations)
    assert abs(pole) == pytest.approx(0.897, abs=2e-3)
    assert -pole.real / abs(pole) == pytest.approx(0.617, abs=1e-3)
    # q/delta_e of (5.64): M_de (s - Z_w) + M_w Z_de over the quadratic (Cramer, 2 x 2)
    d = fd.dimensional_derivatives(fc2)
    Mde = d.M_de + d.M_wdot * d.Z_de
    Mw = sp.A[1, 0]
    np.testing.assert_allclose(tf.num, [Mde, -Mde * d.Z_w + Mw * d.Z_de], rtol=1e-10)


def test_alpha_on_the_dimensional_plant_is_w_over_u0(lon):
    """alpha = w/u0 (Eq. 5.59): alpha/delta_e of the dimensional plant equals that of the
    scaled one and (w/delta_e)/u0."""
    a = fd.transfer_function(lon, "delta_e", "alpha")
    b = fd.transfer_function(lon.scaled(), "delta_e", "alpha")
    w = fd.transfer_function(lon, "delta_e", "w")
    s = np.array([0.01j, 0.5j, 2.0 + 1.0j])
    np.testing.assert_allclose(a(s), b(s), rtol=1e-9)
    np.testing.assert_allclose(a(s), w(s) / lon.u0, rtol=1e-12)
    assert a.output == "alpha" and a.output_unit == "rad" and w.output_unit == "ft/s"


def test_closed_loop_levels_at_zero_gain_are_the_flying_qualities(b747):
    """K = 0: the same lateral Levels as fd.flying_qualities of the condition (its own
    computation from fd.modes of the plant)."""
    for cond in ("5", "7", "9", "10"):
        fc = b747.condition(cond)
        rated = fd.closed_loop_levels(fd.lateral(fc), 0.0, category=fc.category)
        fq = fd.flying_qualities(fc).levels
        for mode in ("dutch roll", "roll", "spiral"):
            assert rated[mode]["mode"] == fq[mode], (cond, mode)


def test_gain_for_level_condition_9(b747):
    """Condition 9 (Category B): the bare Dutch roll is Level 3; the returned gain makes
    it Level 1 and 0.1 % less gain does not. Checked with fd.rate_mode on numpy
    eigenvalues of the closed loop (the Dutch roll: the pair of largest frequency)."""
    lat = fd.lateral(b747.condition(9))
    assert fd.closed_loop_levels(lat, 0.0)["dutch roll"]["mode"] == 3
    K = fd.gain_for_level(lat, (0.0, -3.0), washout=3.0)

    def level(gain):
        A = fd.feedback(lat.scaled(), "r", "delta_r", gain, 3.0).A
        lam, vec = np.linalg.eig(A)
        i = int(np.argmax(np.where(lam.imag > 0, lam.imag, -1)))
        z, wn = -lam[i].real / abs(lam[i]), abs(lam[i])
        phi_beta = abs(vec[2, i]) / abs(vec[0, i])
        return fd.rate_mode("dutch roll", "B", zeta=z, zeta_wn=-lam[i].real, wn=wn,
                            phi_beta=phi_beta)["mode"]

    assert level(K) == 1 and level(0.999 * K) > 1


def test_closed_loop_levels_with_the_modes_given_are_the_same(b747):
    """modes= (what the yaw-damper explorer passes, so the roots are tracked once): the
    same levels as tracking them again, at gains across the slider's range, with and
    without washout, at every cruise condition; another loop's modes are refused."""
    for number in (5, 7, 9, 10):
        plant = fd.lateral(b747.condition(number)).scaled()
        for tau in (None, 1.0, 3.0):
            for K in (0.0, -0.3, -0.7, -1.5, -3.0):
                ms = fd.closed_loop_modes(plant, K, washout=tau)
                assert fd.closed_loop_levels(plant, K, "B", washout=tau, modes=ms) == \
                    fd.closed_loop_levels(plant, K, "B", washout=tau), (number, tau, K)
    plant = fd.lateral(b747.condition(9)).scaled()
    other = fd.closed_loop_modes(plant, -0.5, washout=3.0)
    with pytest.raises(InputError, match=r"^modes: not the modes of this closed loop"):
        fd.closed_loop_levels(plant, -0.7, "B", washout=3.0, modes=other)
    with pytest.raises(InputError, match=r"^modes: not the modes of this closed loop"):
        fd.closed_loop_levels(plant, -0.7, "B", washout=None,
                              modes=fd.closed_loop_modes(plant, -0.7, washout=3.0))
    with pytest.raises(InputError, match=r"^modes\[0\]: expected Mode values"):
        fd.closed_loop_levels(plant, -0.7, "B", modes=[1.0, 2.0])


def test_closed_loop_levels_coupled_roll_spiral_by_3_3_1_4(b747):
    """Condition 9, K = -1.2 s without washout: numpy finds two complex pairs (the Dutch
    roll -0.3106 +/- 0.8036i and a coupled roll-spiral oscillation -0.3115 +/- 0.0380i).
    MIL-F-8785C 3.3.1.4, Category B: zeta_RS omega_RS = 0.3115 rad/s exceeds 0.3 (Level 2)
    but not 0.5 (Level 1), so roll and spiral are Level 2; in Category A the mode is not
    permitted (beyond Level 3)."""
    lat = fd.lateral(b747.condition(9))
    lam = np.linalg.eigvals(fd.feedback(lat, "r", "delta_r", -1.2).A)
    assert np.sum(lam.imag > 1e-6) == 2 and np.all(lam.real < 0)
    rs = min((x for x in lam if x.imag > 1e-6), key=lambda x: x.imag)  # the slower pair
    assert -rs.real == pytest.approx(0.3115, abs=1e-4) and 0.3 < -rs.real <= 0.5
    rated = fd.closed_loop_levels(lat, -1.2)
    assert rated["roll"]["mode"] == 2 and rated["spiral"]["mode"] == 2
    assert rated["dutch roll"]["mode"] == 1
    cat_a = fd.closed_loop_levels(lat, -1.2, category="A")
    assert cat_a["roll"]["mode"] == cat_a["spiral"]["mode"] == fd.BEYOND_LEVEL_3


def test_gain_locus_names_follow_the_loci_rule(b747):
    """Condition 9, tau = 3 s: the roll and washout roots meet on the real axis and form
    a pair between the critical gains (K ~ -0.25 s and -2.55 s, notebook 07): by the
    naming rule of flightdyn.loci it carries both names, 'roll-washout'; without the
    washout the roll and spiral roots form the 'roll-spiral' pair beyond K ~ -1.18 s."""
    lat9 = fd.lateral(b747.condition(9))
    gains = np.linspace(0.0, -3.0, 301)
    loc = fd.gain_locus(lat9, gains, washout=3.0)
    i = int(np.argmin(np.abs(gains + 1.0)))  # K = -1 s
    cols = np.flatnonzero(loc.mode_names[i] == "roll-washout")
    assert sorted(loc.branch_names[cols]) == ["roll", "washout"]
    # an independent check that these two columns are a complex pair of the loop there
    lam = np.linalg.eigvals(fd.feedback(lat9, gain=gains[i], washout=3.0).A)
    pair = loc.eigenvalues[i, cols]
    assert abs(pair[0] - np.conj(pair[1])) < 1e-9 and abs(pair[0].imag) > 1e-3
    assert min(np.abs(lam - pair[0])) < 1e-9
    # beyond the second critical gain the pair splits and both real roots keep the name
    assert set(loc.mode_names[-1, cols]) == {"roll-washout"}
    assert np.all(loc.eigenvalues[-1, cols].imag == 0)
    loc = fd.gain_locus(lat9, gains)
    cols = np.flatnonzero(loc.mode_names[-1] == "roll-spiral")
    assert sorted(loc.branch_names[cols]) == ["roll", "spiral"]


@pytest.mark.parametrize("condition", [5, 9, 10])
def test_closed_loop_modes_list_a_formed_pair_where_its_first_parent_was(b747, condition):
    # K = -1.2 s, tau = 3 s: roll and washout have formed a pair; it is listed where the
    # roll was (open-loop order dutch roll, roll, spiral, + washout), whichever of its two
    # columns holds the root with Im > 0 (a tie where two real roots form a pair)
    lat = fd.lateral(b747.condition(condition))
    ms = fd.closed_loop_modes(lat, -1.2, washout=3.0)
    assert [m.name for m in ms] == ["dutch roll", "roll-washout", "spiral"]
    lam = np.linalg.eigvals(fd.feedback(lat, gain=-1.2, washout=3.0).A)
    for m in ms:
        assert np.min(np.abs(lam - m.eigenvalue)) < 1e-9 and m.eigenvalue.imag >= 0


def test_input_responses_take_amplitude_and_width_by_keyword_only(b747):
    # fd.pulse_input(t, width, amplitude) has the width first: a positional
    # pulse_response(plant, input, t, 2.0, 0.1) would have swapped them silently
    lat = fd.lateral(b747.condition(2))
    t = np.linspace(0.0, 5.0, 51)
    for f in (fd.pulse_response, fd.doublet_response):
        with pytest.raises(TypeError):
            f(lat, "delta_a", t, 0.02, 2.0)
        kw = f(lat, "delta_a", t, width=2.0, amplitude=0.02)
        np.testing.assert_array_equal(kw.x, f(lat, "delta_a", t, amplitude=0.02, width=2.0).x)
    with pytest.raises(TypeError):
        fd.step_response(lat, "delta_a", t, 0.02)
