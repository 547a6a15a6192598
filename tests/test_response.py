"""Tests of flightdyn.response: free (Eq. 5.31), modal (5.34-5.36), forced (5.30) and
spring-mass-damper closed-form (5.11-5.24) responses.

References are independent of the code under test: scipy.linalg.expm evaluated at each
time, scipy.signal.lsim, step-by-step loops, and analytic solutions.
"""

import math
import warnings

import numpy as np
import pytest
import scipy.linalg
from scipy import signal

import flightdyn as fd
from flightdyn.errors import InputError
from flightdyn.response import (
    doublet_input,
    forced_response,
    free_response,
    modal_expansion,
    mode_initial_condition,
    pulse_input,
    simulate,
    spring_mass_damper_family,
    spring_mass_damper_response,
    step_input,
    unit_perturbation,
)


def expm_reference(A, x0, t):
    """x(t) = e^{A (t - t0)} x0, one scipy expm per time (Eq. 5.31)."""
    return np.array([scipy.linalg.expm(A * (tk - t[0])) @ x0 for tk in t])


def rel_err(x, ref):
    return np.max(np.abs(np.asarray(x) - ref)) / np.max(np.abs(ref))


def first_order():
    """x' = -x + F: time constant 1 s."""
    return fd.StateSpace([[-1.0]], [[1.0]], ("x",), ("",), ("F",), ("",))


# --- free response, Eq. (5.31) ---------------------------------------------------

@pytest.mark.parametrize("grid", [
    np.linspace(0.0, 600.0, 2001),        # uniform, the notebooks' grid
    np.linspace(37.0, 637.0, 1201),       # uniform, t0 != 0: rounding jitter in t - t0
    np.geomspace(1e-3, 600.0, 120),       # non-uniform
    np.r_[np.linspace(0, 10, 51), np.linspace(10.5, 400, 60)],  # piecewise uniform
])
def test_free_response_matches_expm_at_each_time(lon, grid):
    x0 = np.array([1.0, 10.0, 0.01, -0.02])
    x = free_response(lon, x0, grid)
    k = np.unique(np.r_[np.arange(0, grid.size, 17), grid.size - 1])  # ~100 of the times
    ref = np.array([scipy.linalg.expm(lon.A * (grid[i] - grid[0])) @ x0 for i in k])
    assert rel_err(x[k], ref) < 1e-10


def test_free_response_accepts_plain_matrix_and_single_time(lon):
    x0 = [0.0, 5.0, 0.0, 0.0]
    t = np.linspace(0, 50, 11)
    np.testing.assert_allclose(free_response(lon.A.tolist(), x0, t), free_response(lon, x0, t),
                               rtol=0, atol=1e-12)
    np.testing.assert_array_equal(free_response(lon, x0, [3.0]), [x0])


def test_free_response_scaled_states_are_scale_times_dimensional(lon, lat):
    # Eqs. (5.59), (5.100): x_scaled = D x, A_s = D A D^-1
    t = np.linspace(0, 100, 201)
    for plant, x0 in ((lon, [2.0, 5.0, 0.01, 0.0]), (lat, [3.0, 0.01, 0.0, 0.0])):
        s = plant.scaled()
        x_dim = free_response(plant, x0, t)
        x_s = free_response(s, s.scale * np.asarray(x0), t)
        np.testing.assert_allclose(x_s, x_dim * s.scale, rtol=1e-10, atol=1e-13)


def test_critically_damped_is_exact():
    # zeta = 1 exactly: a defective plant matrix (Eq. 5.17); Eq. (5.18) with
    # x(0) = 1, x'(0) = 0 gives x = (1 + wn t) e^{-wn t}
    wn = 0.8
    for t in (np.linspace(0, 20, 401), np.geomspace(1e-3, 20, 77)):
        t = t - t[0]
        x = free_response(fd.spring_mass_damper(1.0, wn), [1.0, 0.0], t)
        np.testing.assert_allclose(x[:, 0], (1 + wn * t) * np.exp(-wn * t), rtol=0, atol=1e-13)
        np.testing.assert_allclose(x[:, 1], -wn**2 * t * np.exp(-wn * t), rtol=0, atol=1e-13)


@pytest.mark.parametrize("t", [np.linspace(0, 30, 301), np.geomspace(1e-4, 30, 64) - 1e-4])
def test_jordan_block_is_exact(t):
    # x' = [[-1, 1], [0, -1]] x, x0 = (1, 1): x1 = (1 + t) e^{-t}, x2 = e^{-t}
    x = free_response([[-1.0, 1.0], [0.0, -1.0]], [1.0, 1.0], t)
    np.testing.assert_allclose(x[:, 0], (1 + t) * np.exp(-t), rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(x[:, 1], np.exp(-t), rtol=1e-13, atol=1e-15)


def test_free_response_of_a_coalescing_locus_point(fc2):
    # near the static margin where the short-period roots meet on the real axis
    # (Fig. 5.7, about 0.0158): nearly defective, still exact
    A = fd.longitudinal(fc2.with_static_margin(0.0158)).scaled().A
    t = np.linspace(0, 60, 241)
    x0 = np.array([0.0, 0.02, 0.0, 0.0])
    assert rel_err(free_response(A, x0, t), expm_reference(A, x0, t)) < 1e-10


# --- spring-mass-damper closed forms, Eqs. (5.11)-(5.24) ------------------------------

@pytest.mark.parametrize("zeta", [0.1, 0.5, 1.0, 2.0, 5.0, 0.0, 1 - 1e-9, 1 + 1e-9,
                                  1 + 1e-15, 1 + 1e-3, 1 + 1.0001e-3])
@pytest.mark.parametrize("x0, xdot0", [(1.0, 0.0), (0.0, 1.0), (0.7, -0.4)])
def test_closed_forms_match_free_response(zeta, x0, xdot0):
    wn = 1.7
    t = np.linspace(0, 15, 301)
    x, xd = spring_mass_damper_response(zeta, wn, t, x0, xdot0)
    ref = free_response(fd.spring_mass_damper(zeta, wn), [x0, xdot0], t)  # Eq. (5.29)
    np.testing.assert_allclose(x, ref[:, 0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(xd, ref[:, 1], rtol=0, atol=1e-9)


def test_closed_form_is_continuous_through_critical_damping():
    # the overdamped (5.14) and underdamped (5.24) coefficient matrices become singular /
    # ill-conditioned at zeta = 1; the response itself is smooth in zeta
    t = np.linspace(0, 40, 801)
    x1, v1 = spring_mass_damper_response(1.0, 1.0, t, 0.0, 1.0)
    for zeta in (1 - 1e-9, 1 + 1e-9, 1 - 1e-14, 1 + 1e-14):
        x, v = spring_mass_damper_response(zeta, 1.0, t, 0.0, 1.0)
        assert np.all(np.isfinite(x)) and np.all(np.isfinite(v))
        assert np.max(np.abs(x - x1)) < 1e-7
        assert np.max(np.abs(v - v1)) < 1e-7


def test_dimensionless_time_eq_5_15():
    # with wn = 1 the response depends on t_hat = wn t only (Eq. 5.16)
    t_hat = np.linspace(0, 12, 121)
    for zeta in (0.3, 1.0, 3.0):
        x_hat, _ = spring_mass_damper_response(zeta, 1.0, t_hat)
        x, _ = spring_mass_damper_response(zeta, 2.5, t_hat / 2.5)
        np.testing.assert_allclose(x, x_hat, rtol=0, atol=1e-13)


def test_family_figures_5_2_and_5_3():
    t_hat = np.linspace(0, 20, 2001)
    over = [1.0, 1.5, 2.0, 4.0]
    under = [0.05, 0.1, 0.25, 0.5]
    d_over = spring_mass_damper_family(over, t_hat, "displacement")
    v_over = spring_mass_damper_family(over, t_hat, "velocity")
    d_under = spring_mass_damper_family(under, t_hat)
    assert d_over.shape == (4, 2001) and v_over.shape == (4, 2001)
    # initial conditions of the two panels
    np.testing.assert_allclose(d_over[:, 0], 1.0)
    np.testing.assert_allclose(v_over[:, 0], 0.0, atol=1e-15)
    # Taylor series of Eq. (5.16) with x(0) = 0, x'(0) = 1: x''(0) = -2 zeta,
    # x'''(0) = 4 zeta^2 - 1
    h, z = t_hat[1], np.array(over)
    np.testing.assert_allclose(v_over[:, 1], h - z * h**2 + (4 * z**2 - 1) * h**3 / 6,
                               rtol=0, atol=1e-6)
    # overdamped and critically damped: no overshoot (sum of decaying exponentials)
    assert np.all(d_over > 0) and np.all(v_over[:, 1:] > 0)
    # more damping, slower return (Fig. 5.2a): x at t_hat = 10 increases with zeta
    assert np.all(np.diff(d_over[:, 1000]) > 0)
    # underdamped: zero crossings every half damped period, T/2 = pi / sqrt(1-zeta^2)
    for row, zeta in zip(d_under, under):
        s = np.flatnonzero(np.sign(row[1:]) != np.sign(row[:-1]))
        crossings = t_hat[s] - row[s] * (t_hat[s + 1] - t_hat[s]) / (row[s + 1] - row[s])
        np.testing.assert_allclose(np.diff(crossings), math.pi / math.sqrt(1 - zeta**2),
                                   rtol=1e-4)  # Eq. (5.25) with wn = 1
    # amplitude decays as e^{-zeta t_hat} (Eq. 5.22): peaks one period apart
    zeta = 0.1
    x = spring_mass_damper_family([zeta], t_hat)[0]
    T = 2 * math.pi / math.sqrt(1 - zeta**2)
    i0, i1 = (np.argmax(np.where((t_hat > k * T - 1) & (t_hat < k * T + 1), x, -9))
              for k in (1, 2))
    assert x[i1] / x[i0] == pytest.approx(math.exp(-zeta * T), rel=1e-3)


def test_closed_form_bad_input():
    t = np.linspace(0, 1, 5)
    with pytest.raises(InputError, match="^zeta"):
        spring_mass_damper_response(-0.1, 1.0, t)
    with pytest.raises(InputError, match="^wn"):
        spring_mass_damper_response(0.5, 0.0, t)
    with pytest.raises(InputError, match="^zeta"):
        spring_mass_damper_response(float("nan"), 1.0, t)
    with pytest.raises(InputError, match="^t"):
        spring_mass_damper_response(0.5, 1.0, [[0.0, 1.0]])
    with pytest.raises(InputError, match="^perturbation"):
        spring_mass_damper_family([0.5], t, "impulse")
    with pytest.raises(InputError, match="^zetas"):
        spring_mass_damper_family([], t)


# --- modal expansion, Eqs. (5.34)-(5.36) -----------------------------------------

@pytest.mark.parametrize("axis", ["lon", "lat"])
def test_modal_expansion_equals_free_response(lon, lat, axis):
    plant = (lon if axis == "lon" else lat).scaled()
    x0 = np.array([0.01, 0.02, -0.01, 0.03])
    t = np.linspace(0, 200, 401)
    me = modal_expansion(plant, x0, t)
    np.testing.assert_allclose(me.Q @ me.a, x0, atol=1e-14)  # Eq. (5.36)
    assert me.contributions.shape == (4, t.size, 4)
    assert np.isrealobj(me.contributions)
    ref = free_response(plant, x0, t)
    assert rel_err(me.x, ref) < 1e-9  # Eq. (5.34)
    assert rel_err(me.contributions.sum(axis=0), ref) < 1e-9
    # each column of Q is an eigenvector: A x_i = lambda_i x_i (Eq. 5.33)
    np.testing.assert_allclose(plant.A @ me.Q, me.Q * me.eigenvalues, atol=1e-12)
    # a mode's contribution decays as e^{Re(lambda) t}
    for i, lam in enumerate(me.eigenvalues):
        c = np.linalg.norm(me.a[i] * me.Q[:, i]) * np.exp(lam.real * t)
        assert np.all(np.linalg.norm(me.contributions[i], axis=1) <= c * (1 + 1e-9) + 1e-15)
    # the named modes add up to the whole response
    names = sorted(set(me.mode_names))
    assert len(names) == (2 if axis == "lon" else 3)
    total = sum(me.mode_contribution(n) for n in names)
    assert rel_err(total, ref) < 1e-9


@pytest.mark.parametrize("A", [
    [[-1.0, 1.0], [0.0, -1.0]],                  # Jordan block
    fd.spring_mass_damper(1.0, 2.0).A,           # zeta = 1 (Eq. 5.17)
])
def test_modal_expansion_refuses_defective_matrix(A):
    with pytest.raises(InputError, match="defective.*free_response"):
        modal_expansion(A, [1.0, 0.0], np.linspace(0, 1, 3))


# --- single-mode and unit initial conditions (Figs. 5.4, 5.6, 5.8, 5.9) --------------

def in_span(x, basis):
    """Largest residual of the rows of x off span(basis columns), relative to |x|."""
    coef, *_ = np.linalg.lstsq(basis, x.T, rcond=None)
    return np.max(np.abs(x.T - basis @ coef)) / np.max(np.abs(x))


@pytest.mark.parametrize("axis, name", [("lon", "short period"), ("lon", "phugoid"),
                                        ("lat", "dutch roll"), ("lat", "roll"),
                                        ("lat", "spiral")])
def test_mode_initial_condition_excites_only_that_mode(lon, lat, axis, name):
    plant = (lon if axis == "lon" else lat).scaled()
    mode = next(m for m in fd.modes(plant) if m.name == name)
    x0 = mode_initial_condition(plant, name)
    assert np.max(np.abs(x0)) == 1.0  # unit amplitude in the largest component
    t = np.linspace(0, 120, 481)
    x = free_response(plant, x0, t)
    lam, vec = np.linalg.eig(plant.A)
    v = vec[:, np.argmin(np.abs(lam - mode.eigenvalue))]
    if mode.oscillatory:
        assert in_span(x, np.column_stack([v.real, v.imag])) < 1e-10
    else:
        assert in_span(x, v.real[:, None]) < 1e-10
        # and it simply decays (or grows) as e^{lambda t}
        np.testing.assert_allclose(x, np.outer(np.exp(mode.eigenvalue.real * t), x0),
                                   atol=1e-12)
    # all other modal coefficients vanish (Eq. 5.36)
    me = modal_expansion(plant, x0, t[:2])
    others = [i for i, n in enumerate(me.mode_names) if n != name]
    assert np.max(np.abs(me.a[others])) < 1e-10


def test_mode_initial_condition_accepts_mode_of_other_units(lon):
    # a Mode of the dimensional plant used with the scaled one (Fig. 5.4 is scaled)
    sp = fd.modes(lon)[0]
    x0 = mode_initial_condition(lon.scaled(), sp)
    assert np.array_equal(x0, mode_initial_condition(lon.scaled(), "short period"))
    # the largest component of the short-period eigenvector is alpha (Fig. 5.4a)
    assert x0[1] == 1.0


def test_mode_initial_condition_bad_mode(lon, lat):
    with pytest.raises(InputError, match="^mode.*dutch roll"):
        mode_initial_condition(lon, "dutch roll")
    with pytest.raises(InputError, match="^mode"):
        mode_initial_condition(lon, fd.modes(lat)[0])
    with pytest.raises(InputError, match="^mode"):
        mode_initial_condition(lon, 3)


def test_unit_perturbation(lon, lat):
    np.testing.assert_array_equal(unit_perturbation(lon.scaled(), "alpha"), [0, 1, 0, 0])
    np.testing.assert_array_equal(unit_perturbation(lat.scaled(), "p"), [0, 1, 0, 0])
    np.testing.assert_array_equal(unit_perturbation(lon, "w"), [0, 1, 0, 0])  # 1 ft/s
    with pytest.raises(InputError, match="^state"):
        unit_perturbation(lat, "theta")


def test_unit_alpha_on_the_dimensional_plant_is_one_radian(lon, lat):
    # issue 10 item 4: alpha = w/u0 (Eq. 5.59), so 1 rad of alpha is w = u0 [ft/s]
    u0 = lon.u0
    np.testing.assert_allclose(unit_perturbation(lon, "alpha"), [0, u0, 0, 0], rtol=1e-15)
    np.testing.assert_allclose(unit_perturbation(lat, "beta"), [u0, 0, 0, 0], rtol=1e-15)
    # 1 ft/s of w on the scaled plant is alpha = 1/u0
    np.testing.assert_allclose(unit_perturbation(lon.scaled(), "w"), [0, 1 / u0, 0, 0])
    # the same physical motion from either plant: D x_dimensional = x_scaled
    t = np.linspace(0.0, 20.0, 201)
    xd = fd.simulate(lon, t, unit_perturbation(lon, "alpha"))
    xs = fd.simulate(lon.scaled(), t, unit_perturbation(lon.scaled(), "alpha"))
    np.testing.assert_allclose(xd.state("alpha"), xs.state("alpha"), atol=1e-12)
    np.testing.assert_allclose(xd.state("w"), u0 * xs.state("alpha"), atol=1e-9)
    np.testing.assert_allclose(xs.state("u"), xd.state("u"), atol=1e-9)  # u = u0 (u/u0)
    np.testing.assert_allclose(xd.state("u/u0"), xd.state("u") / u0, rtol=1e-15)
    assert xd.state("alpha")[0] == pytest.approx(1.0)


def test_angle_names_need_u0_or_the_plants_own_state(lon):
    with pytest.raises(InputError, match="^state.*'alpha'"):
        lon.state_index("alpha")  # an index alone cannot carry the factor 1/u0
    generic = fd.spring_mass_damper(0.5, 1.0)
    with pytest.raises(InputError, match="^state"):
        unit_perturbation(generic, "alpha")
    with pytest.raises(InputError, match="^state"):
        unit_perturbation(lon, 3)


def test_unit_alpha_excites_both_longitudinal_modes(lon):
    # Fig. 5.6: an arbitrary perturbation excites both modes; the short period is
    # gone after ~5 t_half, leaving the phugoid
    s = lon.scaled()
    me = modal_expansion(s, unit_perturbation(s, "alpha"), np.linspace(0, 600, 1201))
    sp, ph = me.mode_contribution("short period"), me.mode_contribution("phugoid")
    assert np.max(np.abs(sp[:20])) > 0.1 and np.max(np.abs(ph)) > 0.01
    assert np.max(np.abs(sp[100:])) < 1e-3 * np.max(np.abs(ph[100:]))


# --- forced response, zero-order hold ---------------------------------------------------

@pytest.mark.parametrize("t", [np.linspace(0, 8, 81), np.geomspace(1e-3, 8, 50) - 1e-3])
def test_zoh_step_first_order_is_exact(t):
    r = forced_response(first_order(), t, {"F": step_input(t)})
    np.testing.assert_allclose(r.x[:, 0], 1 - np.exp(-t), rtol=0, atol=1e-14)
    r2 = forced_response(first_order(), t, step_input(t)[:, None])  # (N, m) array
    np.testing.assert_allclose(r2.x, r.x, atol=1e-15)


def test_zoh_delayed_step_pulse_and_doublet_first_order():
    t = np.linspace(0, 10, 1001)
    sys = first_order()
    t0, w = 1.0, 0.5
    x = forced_response(sys, t, {"F": step_input(t, 2.0, t0=t0)}).x[:, 0]
    np.testing.assert_allclose(x, np.where(t >= t0, 2 * (1 - np.exp(-(t - t0))), 0), atol=1e-13)
    x = forced_response(sys, t, {"F": pulse_input(t, w, t0=t0)}).x[:, 0]
    on, after = (t >= t0) & (t < t0 + w), t >= t0 + w
    ref = np.where(on, 1 - np.exp(-(t - t0)), 0)
    ref = np.where(after, (1 - np.exp(-w)) * np.exp(-(t - t0 - w)), ref)
    np.testing.assert_allclose(x, ref, atol=1e-13)
    x = forced_response(sys, t, {"F": doublet_input(t, w, t0=t0)}).x[:, 0]
    k = np.searchsorted(t, t0 + 2 * w - 1e-9)
    assert x[k] == pytest.approx(-(1 - np.exp(-w)) ** 2, abs=1e-13)


def test_input_builders_on_the_grid():
    t = np.linspace(0, 10, 101)  # t[3] is 0.30000000000000004
    assert np.flatnonzero(step_input(t, t0=0.3))[0] == 3
    p = pulse_input(t, width=0.5, amplitude=2.0, t0=0.3)
    assert np.flatnonzero(p).tolist() == [3, 4, 5, 6, 7] and p.max() == 2.0
    d = doublet_input(t, width=0.2, amplitude=0.01, t0=1.0)
    assert d[10:12].tolist() == [0.01, 0.01] and d[12:14].tolist() == [-0.01, -0.01]
    assert d.sum() == 0.0
    with pytest.raises(InputError, match="^width"):
        pulse_input(t, width=0.0)
    with pytest.raises(InputError, match="^amplitude"):
        step_input(t, amplitude=float("inf"))


def test_forced_747_matches_lsim_zoh(lon):
    t = np.linspace(0, 120, 1201)
    de = doublet_input(t, width=2.0, amplitude=np.radians(1.0), t0=1.0)
    x0 = np.array([0.0, 2.0, 0.0, 0.0])
    r = forced_response(lon, t, {"delta_e": de}, x0=x0)
    U = np.column_stack([de, np.zeros_like(de)])
    _, _, xl = signal.lsim((lon.A, lon.B, np.eye(4), np.zeros((4, 2))), U, t, X0=x0,
                           interp=False)
    assert rel_err(r.x, xl) < 1e-10
    np.testing.assert_array_equal(r.u, U)
    assert r.inputs == ("delta_e", "delta_T")


def test_forced_nonuniform_grid_matches_stepwise_loop(lat):
    t = np.r_[0.0, np.cumsum(np.random.default_rng(1).uniform(0.01, 0.4, 150))]
    da = pulse_input(t, width=1.0, amplitude=0.02, t0=0.5)
    dr = step_input(t, amplitude=-0.01, t0=3.0)
    r = forced_response(lat, t, {"delta_a": da, "delta_r": dr}, x0=[1.0, 0, 0, 0])
    n, m = lat.B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = lat.A, lat.B
    x = np.zeros((t.size, n))
    x[0] = [1.0, 0, 0, 0]
    for k in range(t.size - 1):  # x_k+1 = Phi x_k + Gamma u_k, one expm per step
        E = scipy.linalg.expm(M * (t[k + 1] - t[k]))
        x[k + 1] = E[:n, :n] @ x[k] + E[:n, n:] @ np.array([dr[k], da[k]])
    assert rel_err(r.x, x) < 1e-10


def test_forced_response_is_time_invariant(lon):
    # the same inputs on a shifted grid (rounding jitter in t - t0) give the same states
    t = np.linspace(0, 300, 1501)
    de = pulse_input(t, width=3.0, amplitude=-0.02, t0=2.0)
    x0 = [1.0, 0.0, 0.0, 0.01]
    a = forced_response(lon, t, {"delta_e": de}, x0=x0).x
    b = simulate(lon, t + 1234.5, x0=x0, u={"delta_e": de}).x
    assert rel_err(b, a) < 1e-10


def test_elevator_step_tends_to_steady_state(lon):
    # for a stable plant a held step delta settles at x_ss = -A^-1 B delta (Eq. 5.30 with
    # x' = 0); with ZOH the response is exactly x_ss + e^{At} (x0 - x_ss) at every time
    delta = np.radians(-1.0)
    x_ss = -np.linalg.solve(lon.A, lon.B[:, 0] * delta)
    assert x_ss[2] == pytest.approx(0.0, abs=1e-15)  # theta' = q = 0 (last row of 5.44)
    t = np.linspace(0, 6000, 4001)  # ~15 phugoid half-lives (t_half ~ 390 s)
    r = forced_response(lon, t, {"delta_e": step_input(t, delta)})
    ref = x_ss + expm_reference(lon.A, -x_ss, t[::200])
    assert rel_err(r.x[::200], ref) < 1e-9
    np.testing.assert_allclose(r.x[-1], x_ss, rtol=0, atol=1e-3 * np.max(np.abs(x_ss)))
    assert r.stable and r.message == "stable"


# --- stability flag ------------------------------------------------------------------

def test_unstable_spiral_condition_10(b747):
    lat10 = fd.lateral(b747.condition(10))
    spiral = next(m for m in fd.modes(lat10) if m.name == "spiral")
    assert spiral.eigenvalue.real > 0
    t = np.linspace(0, 600, 2001)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow warnings
        r = simulate(lat10.scaled(), t, x0=mode_initial_condition(lat10.scaled(), "spiral"))
    assert not r.stable and r.unstable_modes == ("spiral",)
    t2 = math.log(2) / spiral.eigenvalue.real
    assert r.message == f"unstable: spiral, t_double = {t2:.3g} s"
    assert np.all(np.isfinite(r.x))
    # the pure spiral grows as e^{lambda t}: doubled after t2
    k = np.searchsorted(t, t2)
    assert np.max(np.abs(r.x[k])) == pytest.approx(2 ** (t[k] / t2), rel=1e-9)


def test_unstable_negative_static_margin(fc2):
    # Fig. 5.7: at static margin -0.05 one phugoid root is on the positive real axis
    sys = fd.longitudinal(fc2.with_static_margin(-0.05))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = simulate(sys, np.linspace(0, 600, 2001), x0=[0, 1.0, 0, 0])
    assert not r.stable and "phugoid" in r.unstable_modes
    assert r.message.startswith("unstable: phugoid, t_double = ")
    assert np.all(np.isfinite(r.x))
    with pytest.raises(InputError, match="^t: .*overflow"):
        simulate(sys, np.linspace(0, 1e4, 101), x0=[0, 1.0, 0, 0])


def test_simulate_free_response_fields(lon):
    t = np.linspace(0, 10, 11)
    r = simulate(lon, t, x0=[0, 1.0, 0, 0])
    assert r.u is None and r.states == lon.states and r.state_units == lon.state_units
    assert r.x.shape == (11, 4) and r.stable
    np.testing.assert_array_equal(r.state("w"), r.x[:, 1])
    np.testing.assert_allclose(r.state("alpha"), r.x[:, 1] / lon.u0, rtol=1e-15)  # Eq. (5.59)
    with pytest.raises(ValueError):
        r.x[0, 0] = 1.0  # read-only
    np.testing.assert_array_equal(simulate(lon, t).x, 0.0)


# --- bad input -------------------------------------------------------------------------

def test_bad_input_names_the_argument(lon):
    t = np.linspace(0, 1, 11)
    x0 = [0.0, 1.0, 0.0, 0.0]
    cases = [
        (lambda: free_response([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]], [1, 0], t), "^system"),
        (lambda: free_response([[1.0, np.nan], [0.0, 1.0]], [1, 0], t), "^system"),
        (lambda: free_response(lon, [1.0, 2.0, 3.0], t), "^x0.*4 values"),
        (lambda: free_response(lon, [np.inf, 0, 0, 0], t), "^x0.*non-finite"),
        (lambda: free_response(lon, x0, np.ones((3, 2))), "^t.*1-D"),
        (lambda: free_response(lon, x0, [0.0, 2.0, 1.0]), "^t.*increasing"),
        (lambda: free_response(lon, x0, [0.0, 1.0, 1.0]), "^t.*increasing"),
        (lambda: free_response(lon, x0, []), "^t.*empty"),
        (lambda: free_response(lon, x0, [0.0, np.nan]), "^t.*non-finite"),
        (lambda: forced_response(lon, t, {"delta_e": np.ones(10)}), r"^inputs\['delta_e'\]"),
        (lambda: forced_response(lon, t, {"delta_a": np.ones(11)}), "^inputs.*unknown"),
        (lambda: forced_response(lon, t, {"delta_e": np.full(11, np.nan)}), "non-finite"),
        (lambda: forced_response(lon, t, np.ones((11, 3))), r"^inputs.*\(11, 2\)"),
        (lambda: forced_response(lon.A, t, np.ones((11, 1))), "^inputs.*no inputs"),
        (lambda: forced_response(lon, t, None), "^inputs"),
        (lambda: simulate(lon, t, x0=[1.0]), "^x0"),
    ]
    for call, pattern in cases:
        with pytest.raises(InputError, match=pattern):
            call()


def test_free_response_clip_cuts_an_overflowing_response_where_the_fastest_growth_says(fc2):
    """clip=True (what an explorer's figure of an unstable plant draws): at SM = -0.5 over
    1e4 s the response would overflow; with clip the samples up to t0 + 600 / max Re(lambda)
    (numpy's eigenvalues) equal scipy's expm of A t times x0, the later ones are NaN; a
    response that fits is the same as without clip; bad input is still an InputError."""

    plant = fd.longitudinal(fc2.with_static_margin(-0.5)).scaled()
    t = np.linspace(0.0, 1e4, 2001)
    x0 = np.array([0.0, 0.01, 0.0, 0.0])
    with pytest.raises(InputError, match="overflow"):
        free_response(plant, x0, t)
    x = free_response(plant, x0, t, clip=True)
    growth = np.max(np.linalg.eigvals(np.asarray(plant.A)).real)
    keep = t <= 600.0 / growth
    assert 0 < keep.sum() < t.size and np.all(np.isnan(x[~keep]))
    for k in np.flatnonzero(keep)[:: max(1, keep.sum() // 7)]:
        ref = scipy.linalg.expm(np.asarray(plant.A) * t[k]) @ x0
        np.testing.assert_allclose(x[k], ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
    stable = fd.longitudinal(fc2).scaled()
    t2 = np.linspace(0.0, 100.0, 201)
    np.testing.assert_array_equal(free_response(stable, x0, t2, clip=True),
                                  free_response(stable, x0, t2))
    with pytest.raises(InputError):
        free_response(plant, [1.0, 2.0], t, clip=True)
