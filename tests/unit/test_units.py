"""Units at the edges (flighttest.units)."""

import math

import pytest

from flighttest.units import UnitError, from_si, to_si


@pytest.mark.parametrize(
    "text, dimension, expected",
    [
        ("54 t", "mass", 54000.0),
        ("640000 lb", "mass", 640000 * 0.45359237),
        ("150 kt", "speed", 150 * 1852 / 3600),
        ("1.5 s", "time", 1.5),
        ("25 deg", "angle", math.radians(25)),
        ("0.1 1/deg", "per_angle", 0.1 * 180 / math.pi),
        ("50000 lbf", "force", 50000 * 4.4482216152605),
        ("68.5 ft", "length", 68.5 * 0.3048),
        ("5500 ft^2", "area", 5500 * 0.3048**2),
        ("15 degC", "temperature", 288.15),
        ("25 %", "ratio", 0.25),
        (0.3, "ratio", 0.3),
    ],
)
def test_to_si_exact_conversions(text, dimension, expected):
    assert to_si(text, dimension) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    "text, dimension",
    [("54 m", "mass"), (54, "mass"), ("0.1", "per_angle"), ("fast", "speed"), ("nan kg", "mass"), (True, "ratio")],
)
def test_to_si_rejects_wrong_units(text, dimension):
    with pytest.raises(UnitError):
        to_si(text, dimension)


def test_from_si_round_trip():
    assert from_si(to_si("150 kt", "speed"), "kt") == pytest.approx(150.0, rel=1e-12)


@pytest.mark.parametrize("text, dimension", [("0.000805 deg", "per_angle"), ("25 %", "angle"), ("3 deg", "ratio"), ("1 deg/s", "speed")])
def test_angle_units_are_checked_although_pint_calls_them_dimensionless(text, dimension):
    with pytest.raises(UnitError):
        to_si(text, dimension)
