"""Parameter start values change the result as the physics says (SPEC 3, 4, 8.2)."""

import math

import numpy as np
import pytest

from conftest import IMPULSE, RAY, STOP, Slave

VELOCITY = ["vx", "vy", "vz"]


def along_ray(result, names):
    return sum(result[n] * e for n, e in zip(names, RAY))


def summary(r):
    return {
        "peak_force": float(r["peak_blast_force"][-1]),
        "peak_moment": float(r["peak_blast_moment"][-1]),
        # The positive phase: the largest impulse along the ray away from the charge.
        "positive_impulse": float(np.max(along_ray(r, IMPULSE))),
        "speed_along_ray": float(along_ray(r, VELOCITY)[-1]),
        "final_p": float(r["p"][-1]),
    }


@pytest.fixture(scope="module")
def by_charge(simulate):
    return {w: summary(simulate(start_values={"charge_mass": w})) for w in (5.0, 10.0, 20.0)}


def test_bigger_charge_loads_more(by_charge):
    """Ps grows with W at a fixed distance and so do the force, the moment, the
    positive-phase impulse and the velocity the blast gives."""
    for key in ["peak_force", "peak_moment", "positive_impulse", "speed_along_ray"]:
        values = [by_charge[w][key] for w in (5.0, 10.0, 20.0)]
        assert values[0] < values[1] < values[2], (key, values)
        assert values[0] > 0, (key, values)
    assert by_charge[10.0]["peak_force"] == pytest.approx(3328.69, abs=0.01)
    # Roughly Ps ~ W^(2/3) at S around 2.3: doubling W raises the peak 1.5 to 2.5 times.
    for lo, hi in [(5.0, 10.0), (10.0, 20.0)]:
        ratio = by_charge[hi]["peak_force"] / by_charge[lo]["peak_force"]
        assert 1.5 < ratio < 2.5, ratio


def test_farther_charge_loads_less_and_later(simulate, unzipdir, md, vr):
    """Moving the charge to (0, -2.5, 0): the standoff becomes
    |(0, 2.5, -4.33) - (0, -2.5, 0)| = sqrt(25 + 18.75) = 6.61 m instead of 5 m, so
    the peak drops and the front arrives later."""
    far = simulate(start_values={"blast_y": -2.5})
    near = simulate()
    assert far["peak_blast_force"][-1] < 0.7 * near["peak_blast_force"][-1]
    assert far["peak_blast_moment"][-1] < near["peak_blast_moment"][-1]
    # Nothing happens before the front arrives, and it arrives later.
    def first_load(r):
        return r["time"][np.argmax(np.abs(r["blast_force_y"]) + np.abs(r["blast_force_z"]) > 0)]

    assert first_load(far) > first_load(near) + 1e-3
    s = Slave(unzipdir, md)
    try:
        s.setup(reals={"blast_y": -2.5}, vr=vr)
        calc = s.get(["standoff", "arrival_time", "scaled_distance"], vr)
    finally:
        s.close()
    assert calc["standoff"] == pytest.approx(math.sqrt(25.0 + 18.75), rel=1e-14)
    assert calc["scaled_distance"] == pytest.approx(math.sqrt(43.75) / 10 ** (1 / 3), rel=1e-14)
    assert calc["arrival_time"] > 5.1949260e-3 + 1e-3
    assert first_load(far) == pytest.approx(calc["arrival_time"], abs=0.3e-3)


def test_body_drag_coefficient_changes_the_velocity(simulate, default_run):
    """Without body drag the blast wind pushes the vehicle less: a smaller speed away
    from the charge; the diffractive peak (at 5 ms, before the vehicle has moved) stays."""
    no_drag = summary(simulate(start_values={"body_drag_coefficient": 0.0}))
    base = summary(default_run)
    assert no_drag["speed_along_ray"] < base["speed_along_ray"] - 0.1
    assert no_drag["speed_along_ray"] > 0
    assert no_drag["peak_force"] == pytest.approx(base["peak_force"], rel=1e-6)


def test_no_air_no_wind_force(simulate):
    r = simulate(start_values={"air_density": 0.0}, output_interval=1e-3)
    for n in ["drag_force_x", "drag_force_y", "drag_force_z", "drag_moment_x", "drag_moment_y", "drag_moment_z"]:
        assert np.all(r[n] == 0.0), n
    assert r["peak_blast_force"][-1] == pytest.approx(3328.69, abs=0.01)


def test_blast_disabled_keeps_the_hover(simulate):
    r = simulate(start_values={"blast_enabled": False}, output_interval=1e-3)
    assert r["peak_blast_force"][-1] == 0.0
    assert r["peak_blast_moment"][-1] == 0.0
    for n in VELOCITY + ["p", "q", "r"] + IMPULSE + ["overpressure", "wind_y", "wind_z"]:
        assert np.max(np.abs(r[n])) < 1e-12, n


def test_wind_model_none_removes_the_drift(simulate, default_run):
    """wind_model None (item 1): only the diffractive loads, whose net impulse nearly
    cancels: the vehicle ends almost at rest compared with the default's 2.7 m/s."""
    calm = summary(simulate(start_values={"wind_model": 1}))
    base = summary(default_run)
    assert abs(calm["speed_along_ray"]) < 1e-2 * base["speed_along_ray"]
    assert calm["peak_force"] == pytest.approx(base["peak_force"], rel=1e-9)
