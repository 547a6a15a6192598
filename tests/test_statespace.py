import math

import numpy as np
import pytest

import flightdyn as fd

# Eq. (5.52). Entries (1,2) and (2,2) differ in the 4th figure from the notes
# (262.4845 vs 262.472, -0.5012 vs -0.5015) because the notes used Z_q = -7.674
# and M_q = -0.4381 (see test_derivatives); the tolerance below admits that.
A_552 = np.array([
    [-0.0212, 0.0466, 0.000, -32.174],
    [-0.2229, -0.5839, 262.472, 0.0],
    [0.0001, -0.0018, -0.5015, 0.0],
    [0.0, 0.0, 1.0, 0.0],
])
A_559 = np.array([  # Eq. (5.59)
    [-0.0212, 0.0466, 0.000, -0.1153],
    [-0.2229, -0.5839, 0.9404, 0.0],
    [0.0150, -0.5031, -0.5015, 0.0],
    [0.0, 0.0, 1.0, 0.0],
])
A_591 = np.array([  # Eq. (5.91)
    [-0.0999, 0.0000, 32.174, -279.10],
    [-0.0057, -1.0932, 0.0, 0.2850],
    [0.0, 1.0, 0.0, 0.0],
    [0.0015, -0.0395, 0.0, -0.2454],
])
A_5100 = np.array([  # Eq. (5.100)
    [-0.0999, 0.0000, 0.1153, -1.0000],
    [-1.6038, -1.0932, 0.0, 0.2850],
    [0.0, 1.0, 0.0, 0.0],
    [0.4089, -0.0395, 0.0, -0.2454],
])


def test_longitudinal_plant_eq_5_52(fc2):
    lon = fd.longitudinal(fc2)
    assert lon.states == ("u", "w", "q", "theta")
    assert lon.inputs == ("delta_e", "delta_T")
    np.testing.assert_allclose(lon.A, A_552, rtol=1e-3, atol=6e-5)


def test_scaled_longitudinal_plant_eq_5_59(fc2):
    s = fd.longitudinal(fc2).scaled()
    assert s.states == ("u/u0", "alpha", "q", "theta")
    # (2,0) prints 0.0150 in the notes; the table data give 0.01518
    np.testing.assert_allclose(s.A, A_559, rtol=1.5e-3, atol=2e-4)


def test_lateral_plant_eq_5_91(fc2):
    lat = fd.lateral(fc2)
    assert lat.states == ("v", "p", "phi", "r")
    assert lat.inputs == ("delta_r", "delta_a")
    np.testing.assert_allclose(lat.A, A_591, rtol=5e-4, atol=6e-5)


def test_scaled_lateral_plant_eq_5_100(fc2):
    s = fd.lateral(fc2).scaled()
    assert s.states == ("beta", "p", "phi", "r")
    np.testing.assert_allclose(s.A, A_5100, rtol=5e-4, atol=6e-5)


def test_scaling_is_a_similarity_transform(b747):
    for fc in b747:
        for plant in (fd.longitudinal(fc), fd.lateral(fc)):
            s = plant.scaled()
            np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(s.A)),
                                       np.sort_complex(np.linalg.eigvals(plant.A)), rtol=1e-9)
            np.testing.assert_allclose(s.B, s.scale[:, None] * plant.B)
            assert s.scaled() is s


def test_exact_longitudinal_is_eq_5_44_entry_by_entry(b747):
    for fc in b747:
        d = fd.dimensional_derivatives(fc)
        A = fd.longitudinal(fc).A
        k = 1 - d.Z_wdot
        assert A[1, 0] == pytest.approx(d.Z_u / k)  # Eq. (5.44)
        assert A[1, 2] == pytest.approx((d.u0 + d.Z_q) / k)
        assert A[2, 1] == pytest.approx(d.M_w + d.M_wdot * d.Z_w / k)
        assert A[2, 2] == pytest.approx(d.M_q + (d.u0 + d.Z_q) * d.M_wdot / k)
        B = fd.longitudinal(fc).B
        assert B[2, 0] == pytest.approx(d.M_de + d.M_wdot * d.Z_de / k)


def test_inverse_of_In_eq_5_42_and_5_84(fc2):
    d = fd.dimensional_derivatives(fc2)
    In, _, _ = fd.longitudinal_implicit(fc2)
    k = 1 - d.Z_wdot
    inv = np.array([[1, 0, 0, 0], [0, 1 / k, 0, 0], [0, d.M_wdot / k, 1, 0], [0, 0, 0, 1]])
    np.testing.assert_allclose(np.linalg.inv(In), inv)  # Eq. (5.42)
    In, _, _ = fd.lateral_implicit(fc2)
    e = 1 - d.i_x * d.i_z
    inv = np.array([[1, 0, 0, 0], [0, 1 / e, 0, d.i_x / e], [0, 0, 1, 0], [0, d.i_z / e, 0, 1 / e]])
    np.testing.assert_allclose(np.linalg.inv(In), inv)  # Eq. (5.84)


def test_exact_lateral_is_eq_5_85(fc2):
    d = fd.dimensional_derivatives(fc2)
    A = fd.lateral(fc2).A
    e = 1 - d.i_x * d.i_z
    assert A[1, 1] == pytest.approx((d.L_p + d.i_x * d.N_p) / e)  # Eq. (5.85)
    assert A[3, 0] == pytest.approx((d.N_v + d.i_z * d.L_v) / e)


def test_approximate_forms_eq_5_47_and_5_86(fc2):
    d = fd.dimensional_derivatives(fc2)
    lon = fd.longitudinal(fc2, exact=False)
    assert lon.A[1, 2] == pytest.approx(d.u0)  # Z_q neglected, Eq. (5.47)
    assert lon.A[2, 2] == pytest.approx(d.M_q + d.u0 * d.M_wdot)
    lat = fd.lateral(fc2, exact=False)
    assert lat.A[1, 1] == d.L_p and lat.A[3, 3] == d.N_r  # Eq. (5.86)
    # the approximations move the roots only a little at condition 2
    for exact, approx in ((fd.longitudinal(fc2), lon), (fd.lateral(fc2), lat)):
        e = np.sort_complex(np.linalg.eigvals(exact.A))
        a = np.sort_complex(np.linalg.eigvals(approx.A))
        assert np.max(np.abs(e - a) / np.abs(e)) < 0.15


def test_singular_In_is_a_clear_error(fc2):
    d = fd.dimensional_derivatives(fc2)
    import dataclasses

    with pytest.raises(fd.InputError, match="I_n is singular.*Z_wdot"):
        fd.longitudinal(dataclasses.replace(d, Z_wdot=1.0))
    with pytest.raises(fd.InputError, match="I_n is singular"):
        fd.lateral(dataclasses.replace(d, i_x=2.0, i_z=0.5))


def test_bad_arguments(fc2):
    with pytest.raises(fd.InputError, match="FlightCondition"):
        fd.longitudinal("b747")
    with pytest.raises(fd.InputError, match="square"):
        fd.StateSpace(np.ones((2, 3)), None, ("a", "b"), ("", ""))
    with pytest.raises(fd.InputError, match="B"):
        fd.StateSpace(np.eye(2), np.ones((3, 1)), ("a", "b"), ("", ""))


def test_matrices_are_read_only(fc2):
    lon = fd.longitudinal(fc2)
    with pytest.raises(ValueError):
        lon.A[0, 0] = 1.0


def test_spring_mass_damper_eq_5_29():
    s = fd.spring_mass_damper(zeta=0.3, wn=2.0, m=4.0)
    np.testing.assert_allclose(s.A, [[0, 1], [-4.0, -1.2]])  # Eq. (5.29)
    np.testing.assert_allclose(s.B, [[0], [0.25]])
    with pytest.raises(fd.InputError, match="wn"):
        fd.spring_mass_damper(zeta=0.3, wn=0.0)


def test_climb_angle_enters_the_plant_eq_5_41_5_82(fc2):
    # issue 10 item 10: Theta0 = 3 deg climb. Hand computation of the entries that
    # carry Theta0 (Eq. 5.41 solved by Eq. 5.44; Eq. 5.85), with C_L = W cos(Theta0)/(QS)
    th = math.radians(3.0)
    fc = fc2.replace(theta0=th)
    d = fd.dimensional_derivatives(fc)
    assert d.theta0 == th
    A = fd.longitudinal(fc).A
    g = 32.174
    k = 1.0 - d.Z_wdot
    assert A[0, 3] == pytest.approx(-g * math.cos(th), rel=1e-12)
    assert A[1, 3] == pytest.approx(-g * math.sin(th) / k, rel=1e-12)
    assert A[2, 3] == pytest.approx(d.M_wdot * (-g * math.sin(th)) / k, rel=1e-12)
    # Z_u = -(QS/(m u0)) 2 C_L (Eq. 5.74, C_L_M = 0) with the climb C_L
    QS = fc.Q * fc.S
    assert d.Z_u == pytest.approx(-QS / (fc.mass * fc.u0) * 2 * 564032.0 * math.cos(th) / QS)
    # level flight: the sin terms vanish
    assert fd.longitudinal(fc2).A[1, 3] == 0.0
    assert fd.lateral(fc).A[0, 2] == pytest.approx(g * math.cos(th), rel=1e-12)  # Eq. (5.85)
    # phi' = p + r tan(Theta0) (the Euler-angle rate), in both forms; level flight: p
    for exact in (True, False):
        np.testing.assert_allclose(fd.lateral(fc, exact).A[2], [0, 1, 0, math.tan(th)],
                                   atol=1e-15)
        np.testing.assert_array_equal(fd.lateral(fc2, exact).A[2], [0, 1, 0, 0])
    # the approximate form (5.47) carries the same Theta0 terms (M row: -M_wdot g sin)
    Aa = fd.longitudinal(fc, exact=False).A
    assert Aa[1, 3] == pytest.approx(-g * math.sin(th))
    assert Aa[2, 3] == pytest.approx(-d.M_wdot * g * math.sin(th))


@pytest.mark.parametrize("call, arg", [
    (lambda: fd.spring_mass_damper("a", 1), "zeta"),
    (lambda: fd.spring_mass_damper(0.5, 0), "wn"),
    (lambda: fd.spring_mass_damper(0.5, 1.0, m=None), "m"),
    (lambda: fd.StateSpace("A", None, ("x",), ("",)), "A"),
    (lambda: fd.StateSpace([[1.0]], "B", ("x",), ("",)), "B"),
    (lambda: fd.as_state_space("A"), "system"),
    (lambda: fd.as_state_space([[1.0, float("inf")], [0.0, 1.0]]), "system"),
    # StateSpace and as_state_space share one square-matrix check
    (lambda: fd.StateSpace(None, None, ("x",), ("",)), "A: expected a square matrix"),
    (lambda: fd.StateSpace([[1.0, float("nan")], [0.0, 1.0]], None, ("a", "b"), ("", "")),
     "A: contains a non-finite"),
    (lambda: fd.as_state_space(np.ones((2, 3))), "system: expected a non-empty square"),
    (lambda: fd.as_state_space(None, name="plant"), "plant: expected a StateSpace"),
    (lambda: fd.state_conversion(3, "q"), "states"),
    (lambda: fd.longitudinal("fc"), "fc"),
    (lambda: fd.lateral_implicit(None), "fc"),
    # exact: a bool (the string 'False' once built the exact plant, None the approximate)
    (lambda: fd.lateral(fd.load_aircraft("b747").condition(2), exact="False"), "exact"),
    (lambda: fd.longitudinal(fd.load_aircraft("b747").condition(2), exact=None), "exact"),
    (lambda: fd.longitudinal(fd.load_aircraft("b747").condition(2), exact=0.0), "exact"),
])
def test_bad_arguments_name_the_argument(call, arg):
    # issue 10 item 5: InputError naming the argument, never a TypeError/ValueError
    with pytest.raises(fd.InputError, match=f"^{arg}"):
        call()


def test_state_conversion_is_the_one_alias_table(fc2):
    lon, lat = fd.longitudinal(fc2), fd.lateral(fc2)
    u0 = fc2.u0
    assert fd.state_conversion(lon.states, "alpha", u0) == (1, pytest.approx(1 / u0))
    assert fd.state_conversion(lon.scaled().states, "w", u0) == (1, pytest.approx(u0))
    assert fd.state_conversion(lat.states, "beta", u0) == (0, pytest.approx(1 / u0))
    assert fd.state_conversion(lon.states, "q", u0) == (2, 1.0)
    assert fd.STATE_ALIASES == {"alpha": "w", "beta": "v", "u/u0": "u"}
    with pytest.raises(fd.InputError, match="no trim speed"):
        fd.state_conversion(lon.states, "alpha")


def test_one_copy_of_the_shared_logic():
    # issue 10 item 7: one alias table, one coercion, no private helper imported across
    # modules (the shared helpers are public in the lowest module that needs them)
    import ast
    from pathlib import Path

    root = Path(fd.__file__).parent
    for path in sorted(root.glob("*.py")):
        text = path.read_text()
        tree = ast.parse(text)
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                private = [a.name for a in node.names if a.name.startswith("_")]
                assert not private, f"{path.name} imports {private} from .{node.module}"
        if path.name != "statespace.py":
            assert '"alpha": "w"' not in text and '"w": "alpha"' not in text, path.name
        assert 'hasattr(fc, "X_u")' not in text, path.name


def test_with_entry_sets_one_entry_of_A_or_B(fc2):
    """A what-if on the plant: one entry changed, everything else (and the original) kept."""
    lat = fd.lateral(fc2).scaled()
    d = fd.dimensional_derivatives(fc2)
    # the entry switched off is Eq. (5.85)'s N_p' = (N_p + i_z L_p)/(1 - i_x i_z), by hand
    assert lat.A[3, 1] == pytest.approx((d.N_p + d.i_z * d.L_p) / (1 - d.i_x * d.i_z))
    no_np = lat.with_entry("A", "r", "p", 0.0)
    expected = np.array(lat.A)
    expected[3, 1] = 0.0
    np.testing.assert_array_equal(no_np.A, expected)
    np.testing.assert_array_equal(no_np.B, lat.B)
    assert lat.A[3, 1] != 0.0  # the original is untouched
    assert (no_np.states, no_np.inputs, no_np.u0, no_np.axis) == (lat.states, lat.inputs,
                                                                  lat.u0, lat.axis)
    np.testing.assert_array_equal(no_np.scale, lat.scale)
    no_nda = lat.with_entry("B", "r", "delta_a", 0.0)
    assert no_nda.B[3, 1] == 0.0 and no_nda.B[3, 0] == lat.B[3, 0]
    np.testing.assert_array_equal(no_nda.A, lat.A)
    with pytest.raises(ValueError):
        no_nda.B[0, 0] = 1.0  # read-only like every plant
    # the changed plant has the changed eigenvalues (a second method: numpy on the matrix)
    assert sorted(np.linalg.eigvals(expected).real) == pytest.approx(
        sorted(r.real for m in fd.modes(no_np) for r in m.roots))


@pytest.mark.parametrize("args, arg", [
    (("C", "r", "p", 0.0), "matrix"),
    (("A", "w", "p", 0.0), "row"),
    (("A", "r", "delta_a", 0.0), "column"),
    (("B", "r", "p", 0.0), "column"),
    (("A", "r", "p", float("nan")), "value"),
    (("A", "r", "p", "zero"), "value"),
])
def test_with_entry_bad_arguments_name_the_argument(fc2, args, arg):
    with pytest.raises(fd.InputError, match=f"^{arg}"):
        fd.lateral(fc2).scaled().with_entry(*args)


def test_lateral_climb_and_descent_differ_by_the_euler_rate(fc2):
    """phi' = p + r tan(Theta0): the plant at +Theta0 and -Theta0 differ (their roots
    did not), and each equals I_n^-1 A_n built here by hand from the derivatives (Eq.
    5.82 with that phi row; Eq. 5.84's inverse)."""
    roots = {}
    for th in (0.1, -0.1):
        fc = fc2.replace(theta0=th)
        d = fd.dimensional_derivatives(fc)
        An = np.array([[d.Y_v, d.Y_p, 32.174 * math.cos(th), d.Y_r - d.u0],
                       [d.L_v, d.L_p, 0.0, d.L_r],
                       [0.0, 1.0, 0.0, math.tan(th)],
                       [d.N_v, d.N_p, 0.0, d.N_r]])
        ix, iz = d.i_x, d.i_z
        Inv = np.array([[1, 0, 0, 0], [0, 1, 0, ix], [0, 0, 1, 0], [0, iz, 0, 1]]) / np.array(
            [[1], [1 - ix * iz], [1], [1 - ix * iz]])  # Eq. (5.84)
        np.testing.assert_allclose(fd.lateral(fc).A, Inv @ An, rtol=1e-12, atol=1e-14)
        roots[th] = np.sort_complex(np.linalg.eigvals(fd.lateral(fc).A))
    assert not np.allclose(roots[0.1], roots[-0.1], rtol=1e-3)
