import numpy as np
import pytest

import flightdyn as fd


def test_no_negative_zero_and_fixed_decimals():
    text = fd.format_matrix(np.array([[-0.0, -1e-9], [2.0, -3.14159]]), decimals=3)
    assert "-0.000" not in text
    assert "-3.142" in text and "2.000" in text


def test_polynomial_text_eq_5_92(fc2):
    # Eq. (5.92): lambda^4 + 1.4385 lambda^3 + 0.8222 lambda^2 + 0.7232 lambda + 0.0319,
    # from the plant (5.91) printed to 4 figures: 2e-4 on top of the printed rounding
    text = fd.format_polynomial(fd.characteristic_polynomial(fd.lateral(fc2)))
    assert text.startswith("lambda^4 + ") and text.endswith(" = 0")
    terms = text.removesuffix(" = 0").split(" + ")
    coeffs = [float(t.split()[0]) for t in terms[1:]]
    assert coeffs == pytest.approx([1.4385, 0.8222, 0.7232, 0.0319], abs=2e-4)
    assert [t.split()[-1] for t in terms[1:4]] == ["lambda^3", "lambda^2", "lambda"]
    assert fd.format_polynomial([1.0, -2.5, 0.0], decimals=1) == "lambda^2 - 2.5 lambda + 0.0 = 0"


def test_mode_table_marks_what_does_not_apply(b747):
    text = fd.format_mode_table(fd.modes(fd.longitudinal(b747.condition(7))))
    phugoid_lines = [line for line in text.splitlines() if line.startswith("phugoid")]
    assert len(phugoid_lines) == 2
    assert all(" - " in line for line in phugoid_lines)


def test_mode_table_object_shows_text_and_html(b747):
    table = fd.ModeTable(fd.modes(fd.lateral(b747.condition(10))), title="condition 10")
    assert repr(table).startswith("condition 10\nmode")
    html = table._repr_html_()
    assert "<table" in html and "color:#b00020" in html  # the unstable spiral is marked


def test_condition_tables(b747):
    text = fd.format_condition_table(b747, ["Cm_alpha", "Cn_da"])
    # Table 5.3: C_m_alpha = -0.629 at condition 7; Table 5.4: C_n_da = -0.0027 at 10
    row = next(line for line in text.splitlines() if line.startswith("Cm_alpha")).split()
    assert float(row[3]) == pytest.approx(-0.629, abs=5e-4)
    row = next(line for line in text.splitlines() if line.startswith("Cn_da")).split()
    assert float(row[5]) == pytest.approx(-0.0027, abs=5e-5)
    # the trim C_L row is W/(QS), the table row the printed 1.11 (Eq. 5.49: 1.108)
    cl = next(line for line in text.splitlines() if line.startswith("CL (trim")).split()
    assert float(cl[3]) == pytest.approx(1.108, abs=5e-4)
    assert text.splitlines()[0].split() == ["condition", "2", "5", "7", "9", "10"]
    modes_text = fd.format_condition_modes(b747, lambda fc: fd.modes(fd.lateral(fc)))
    assert sum(line.startswith("10 ") for line in modes_text.splitlines()) == 3


def test_modes_json_round_trips(fc2):
    import json

    data = json.loads(fd.modes_json(fd.modes(fd.lateral(fc2))))
    assert data[0]["name"] == "dutch roll" and data[0]["stable"] is True
    assert data[1]["period"] is None


@pytest.mark.parametrize("call, arg", [
    (lambda: fd.format_matrix("x"), "A"),
    (lambda: fd.format_matrix([[1.0]], decimals="4"), "decimals"),
    (lambda: fd.format_polynomial(None), "coeffs"),
    (lambda: fd.format_roots("x"), "roots"),
    (lambda: fd.format_mode_table([1, 2]), "modes"),
    (lambda: fd.mode_table_html(3), "modes"),
    (lambda: fd.modes_json(["phugoid"]), "modes"),
    (lambda: fd.format_comparisons([1]), "comparisons"),
    (lambda: fd.format_derivatives(None, ["X_u"]), "derivs"),
    (lambda: fd.format_condition_table([3]), "conditions"),
    (lambda: fd.format_condition_modes([], lambda fc: ()), "conditions"),
    (lambda: fd.ModeTable("modes"), "modes"),
])
def test_bad_arguments_name_the_argument(call, arg):
    with pytest.raises(fd.InputError, match=f"^{arg}"):
        call()
