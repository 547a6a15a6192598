import pytest

import flightdyn as fd


def test_sea_level_eq_5_48():
    atm = fd.atmosphere(0.0)
    assert atm.density == pytest.approx(0.002377, abs=5e-7)  # Eq. (5.48)
    assert atm.temperature == pytest.approx(518.67)
    assert 0.25 * atm.speed_of_sound == pytest.approx(279.1, abs=0.05)  # u0, Eq. (5.48)


@pytest.mark.parametrize(
    "h, rho, a",
    [  # 1976 U.S. Standard Atmosphere tables (English units)
        (20_000, 1.2673e-3, 1036.9),
        (36_089, 7.0778e-4, 968.3),  # geometric: just below the tropopause,
        (40_000, 5.8727e-4, 968.1),
        (65_000, 1.7766e-4, 968.1),
    ],
)
def test_standard_atmosphere_table(h, rho, a):
    atm = fd.atmosphere(h)
    assert atm.density == pytest.approx(rho, rel=2e-4)
    assert atm.speed_of_sound == pytest.approx(a, abs=0.1)


def test_density_decreases_monotonically():
    rhos = [fd.atmosphere(h).density for h in range(0, 100_001, 5_000)]
    assert all(a > b for a, b in zip(rhos, rhos[1:]))


@pytest.mark.parametrize("h", [-1.0, 2e5, float("nan"), "high"])
def test_outside_the_model_is_a_clear_error(h):
    with pytest.raises(fd.InputError, match="altitude"):
        fd.atmosphere(h)
