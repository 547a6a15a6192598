"""The aircraft dropdown of every aircraft explorer (issue 20, "Explorers and command line").

Each explorer starts on the 747 and is switched, through its ``aircraft`` dropdown, to
every available aircraft (:func:`flightdyn.available_aircraft`) and back. After each
switch: no error, the same figure, the condition dropdown lists that aircraft's
conditions (the old number kept where the new aircraft has it, else its first), the
sliders hold the ranges :mod:`flightdyn.ranges` gives for the new condition with the
slider at the new nominal value, the artists hold roots computed here from the new
condition with :func:`numpy.linalg.eigvals`, and ``summary()`` names the new aircraft.
"""

import dataclasses

import numpy as np
import pytest

import flightdyn as fd
from flightdyn import explorers, ranges
from flightdyn.errors import InputError
from flightdyn.explorers.mode_animation_explorer import ModeShapeExplorer

AIRCRAFT = fd.available_aircraft()

MAKERS = {
    "longitudinal": explorers.longitudinal,
    "lateral": explorers.lateral,
    "root_locus": explorers.root_locus,
    "design_map": explorers.design_map,
    "control_inputs": explorers.control_inputs,
    "yaw_damper": explorers.yaw_damper,
    "mode_animation": explorers.mode_animation,
}


def _values(slider):
    return [v for _, v in slider.options]


def _xy(z):
    z = np.asarray(z, dtype=complex)
    return np.column_stack([z.real, z.imag])


def _same_points(offsets, roots, atol=1e-9):
    """The marker offsets are these roots (as a multiset, any order)."""
    off, want = np.asarray(offsets, dtype=float), _xy(roots)
    assert off.shape == want.shape
    key = lambda a: np.lexsort((np.round(a[:, 1], 7), np.round(a[:, 0], 7)))  # noqa: E731
    np.testing.assert_allclose(off[key(off)], want[key(want)], atol=atol)


def _check_slider(slider, fc, parameter, use="slider"):
    """The slider spans parameter_range (which holds the nominal) and sits on the nominal."""
    v = _values(slider)
    lo, hi = ranges.parameter_range(fc, parameter, use)
    nominal = ranges.nominal_value(fc, parameter)
    assert (v[0], v[-1]) == (pytest.approx(lo, abs=1e-12), pytest.approx(hi, abs=1e-12))
    assert v[0] <= nominal <= v[-1] and nominal in v
    assert slider.value == nominal


def _check_explorer(kind, ex, fc):
    """What each explorer must show for the nominal condition ``fc`` of a new aircraft."""
    c = ex.controls
    if kind == "longitudinal":
        _check_slider(c["static_margin"], fc, "static_margin")
        _same_points(ex.locus_plot.current.get_offsets(),
                     np.linalg.eigvals(fd.longitudinal(fc).A), atol=1e-9)
    elif kind == "lateral":
        _check_slider(c["Cl_beta"], fc, "Cl_beta")
        _check_slider(c["Cn_beta"], fc, "Cn_beta")
        for lp in ex.locus_plots.values():
            _same_points(lp.current.get_offsets(), np.linalg.eigvals(fd.lateral(fc).A),
                         atol=1e-9)
    elif kind == "root_locus":
        p = c["parameter"].value
        lo, hi = sorted(ranges.default_sweep(fc, p))
        assert c["range"].value == (pytest.approx(lo, abs=1e-12), pytest.approx(hi, abs=1e-12))
        b0, b1 = ranges.locus_bounds(p, fc)
        rv = _values(c["range"])
        assert rv[0] == pytest.approx(b0, abs=1e-12) and rv[-1] == pytest.approx(b1, abs=1e-12)
        # the nominal, clipped to the sweep (the 747's Fig. 5.7 ends at 0.22 < 0.2210)
        v = min(max(ranges.nominal_value(fc, p), lo), hi)
        assert c["value"].value == pytest.approx(v, abs=5e-4) and lo <= c["value"].value <= hi
        _same_points(ex.locus_plot.current.get_offsets(), np.linalg.eigvals(
            fd.longitudinal(fc.with_static_margin(c["value"].value)).A), atol=1e-9)
    elif kind == "design_map":
        _check_slider(c["Cl_beta"], fc, "Cl_beta", "map")
        _check_slider(c["Cn_beta"], fc, "Cn_beta", "map")
        assert c["category"].value == fc.category
        _same_points(np.column_stack(ex.point_plot.point.get_data()),
                     [complex(fc["Cl_beta"], fc["Cn_beta"])])
        want = fd.flying_qualities(fc, fc.category).levels
        assert ex.state.levels == {m: want[m] for m in ("dutch roll", "roll", "spiral")}
    elif kind == "control_inputs":  # the elevator doublet drives the new plant
        plant = fd.longitudinal(fc).scaled()
        assert np.allclose(ex.state.plant.A, plant.A, atol=1e-12)
    elif kind == "yaw_damper":
        plant = fd.lateral(fc).scaled()
        K = c["gain"].value
        ms = fd.control.closed_loop_modes(plant, K, washout=c["washout"].value or None)
        _same_points(ex.locus_plot.current.get_offsets(), fd.mode_roots(ms)[0], atol=1e-9)
    elif kind == "mode_animation":
        names = list(dict.fromkeys(m.name for m in fd.modes(fd.longitudinal(fc).scaled())))
        assert list(c["mode"].options) == names and c["mode"].value in names
        assert ex.state.path.t[-1] > 0 and c["time"].value == 0.0


def _two_condition_747():
    """A 747 with conditions 9 and 5 only (in that order): not an available aircraft."""
    b747 = fd.load_aircraft("b747")
    return dataclasses.replace(b747, name="747 (two conditions)",
                               conditions={"9": b747.condition(9), "5": b747.condition(5)})


@pytest.mark.parametrize("kind", list(MAKERS))
def test_the_dropdown_lists_every_available_aircraft(kind):
    ex = MAKERS[kind](backend="image")
    try:
        w = ex.controls["aircraft"]
        classes = w.get_state("_dom_classes")["_dom_classes"]  # the synced CSS classes
        assert w.description == "aircraft" and "flightdyn-control-aircraft" in classes
        assert [v for _, v in w.options] == list(AIRCRAFT) and w.value == "b747"
        assert [label for label, _ in w.options] == [fd.load_aircraft(n).name for n in AIRCRAFT]
        # beside the condition dropdown, in the first row of the box
        assert list(ex.widget.children[0].children) == [w, ex.controls["condition"]]
    finally:
        ex.close()


@pytest.mark.parametrize("kind", list(MAKERS))
def test_switching_to_every_aircraft_redraws_in_place(kind):
    """From an Aircraft object of the notebook (so there is a switch to make even where
    the 747 is the only data file) to every available aircraft and back."""
    own = _two_condition_747()
    ex = MAKERS[kind](own, backend="image")
    fig = ex.figure
    choices = {**{n: fd.load_aircraft(n) for n in AIRCRAFT}, own.name: own}
    assert [v for _, v in ex.controls["aircraft"].options] == list(choices)
    assert ex.controls["condition"].value == "9"  # no condition 2 (yaw damper: 9): the first
    for name, ac in [*choices.items()]:
        before = ex.controls["condition"].value
        updates = ex.updates
        ex.controls["aircraft"].value = name
        assert ex.last_error is None, f"{kind}, {name}: {ex.last_error}"
        assert ex.updates == updates + 1  # one update for the aircraft and its resets
        numbers = [c.number for c in ac]
        cond = ex.controls["condition"]
        assert [v for _, v in cond.options] == numbers
        want = before if before in numbers else numbers[0]
        assert cond.value == want
        fc = ac.condition(want)
        assert ex.aircraft == ac and ex.fc == fc and ex.state.params.fc == fc
        # the summary names the aircraft (the data file's name; the copy keeps the 747's)
        assert fc.aircraft == (ac.name if name in AIRCRAFT else "Boeing 747")
        assert f"{fc.aircraft}, condition {want} " in ex.summary()
        _check_explorer(kind, ex, fc)
        assert ex.figure is fig
    ex.close()


def test_an_aircraft_object_joins_the_dropdown_and_the_condition_is_kept():
    own = _two_condition_747()
    ex = explorers.longitudinal(own, condition=5, backend="image")
    try:
        w = ex.controls["aircraft"]
        assert [v for _, v in w.options] == [*AIRCRAFT, own.name]
        assert w.value == own.name
        w.value = "b747"  # the 747 has condition 5: kept (not its first, 2)
        assert ex.controls["condition"].value == "5" and ex.last_error is None
        _check_explorer("longitudinal", ex, fd.load_aircraft("b747").condition(5))
        ex.controls["condition"].value = "2"
        w.value = own.name  # no condition 2 there: its first, 9
        assert ex.controls["condition"].value == "9"
        assert [v for _, v in ex.controls["condition"].options] == ["9", "5"]
        _check_explorer("longitudinal", ex, own.condition(9))
    finally:
        ex.close()


def test_the_loaded_747_object_is_the_b747_entry():
    ex = explorers.lateral(fd.load_aircraft("b747"), backend="image")
    try:
        assert [v for _, v in ex.controls["aircraft"].options] == list(AIRCRAFT)
        assert ex.controls["aircraft"].value == "b747"
    finally:
        ex.close()


def test_a_new_aircraft_with_the_same_condition_number_redraws_its_regions():
    """The explorers know a new condition by the condition itself, not by its number:
    a copy of the 747 whose condition 2 has another C_n_beta (an aircraft of its own)."""
    b747 = fd.load_aircraft("b747")
    fc2 = b747.condition(2)
    other = dataclasses.replace(b747, name="747 weak fin",
                                conditions={"2": fc2.replace(Cn_beta=0.5 * fc2["Cn_beta"])})
    ex = explorers.lateral(other, condition=2, backend="image")
    try:
        ex.controls["aircraft"].value = "b747"
        assert ex.controls["condition"].value == "2"
        _check_explorer("lateral", ex, fc2)
        ex.controls["aircraft"].value = other.name
        _check_explorer("lateral", ex, other.condition(2))
    finally:
        ex.close()


@pytest.mark.parametrize("kind", list(MAKERS))
def test_unknown_aircraft_name_is_an_input_error(kind):
    with pytest.raises(InputError, match="aircraft: unknown aircraft 'no_such_plane'; "
                                         "available: b747"):
        MAKERS[kind]("no_such_plane", backend="image")


@pytest.mark.parametrize("kind", list(MAKERS))
@pytest.mark.skipif("navion" not in AIRCRAFT,
                    reason="the Navion's data file (data/navion.toml) is not in this checkout")
def test_constructed_for_the_navion(kind):
    navion = fd.load_aircraft("navion")
    ex = MAKERS[kind]("navion", backend="image")
    try:
        first = next(iter(navion))
        assert ex.controls["aircraft"].value == "navion"
        assert ex.controls["condition"].value == first.number  # the default: its first
        assert ex.last_error is None and ex.state.params.fc == first
        assert f"{navion.name}, condition {first.number} " in ex.summary()
        _check_explorer(kind, ex, first)
    finally:
        ex.close()


def test_the_lateral_mode_animation_follows_the_aircraft():
    ex = ModeShapeExplorer("b747", axis="lateral", mode="spiral", backend="image")
    try:
        for name in AIRCRAFT:
            ex.controls["aircraft"].value = name
            fc = ex.fc
            names = list(dict.fromkeys(m.name for m in fd.modes(fd.lateral(fc).scaled())))
            assert list(ex.controls["mode"].options) == names
            assert ex.last_error is None and fd.load_aircraft(name).name in ex.summary()
    finally:
        ex.close()
