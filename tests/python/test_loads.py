"""QuadBlastLoads (SPEC 12): the check that defines it, and its behaviour as an FMU.

A rigid body written here (QuadBlast's vehicle, its mass, inertia, gravity and hover
thrust read from QuadBlast.fmu itself) is co-simulated with QuadBlastLoads through
fmpy's FMU2Slave in the default scenario. At each communication point t the body's
state is the FMU's input; after fmi2DoStep(t, h) the loads the FMU returns drive the
body over [t, t + h], held constant (one RK4 step of the body: the thrust turns with
the attitude, the loads do not change within the step).

- With the mean loads the terminal state at 90 ms converges to QuadBlast's own run as
  h shrinks, at first order (the loads of a step come from the pose at its start); at
  h = 1e-3 s vy, vz and the roll rate p are within 5 % of QuadBlast.
- Fed the instantaneous loads at the end of each step instead (what a host that
  samples gets), the same body is not, at h = 1e-3 s.
"""

import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import MEANS, POSE, STOP, Slave

H_VALUES = (1e-3, 1e-4, 1e-5)
TERMINAL = ("vy", "vz", "p")
#: Inertial force (blast + drag) and body moment (blast + drag), as the FMU names them.
MEAN_LOADS = ["mean_blast_force_x", "mean_blast_force_y", "mean_blast_force_z",
              "mean_drag_force_x", "mean_drag_force_y", "mean_drag_force_z",
              "mean_blast_moment_x", "mean_blast_moment_y", "mean_blast_moment_z",
              "mean_drag_moment_x", "mean_drag_moment_y", "mean_drag_moment_z"]
INSTANT_LOADS = [n[len("mean_"):] for n in MEAN_LOADS]


class RigidBody:
    """A 6-DOF rigid body: inertial NED position and velocity, body-to-inertial
    Hamilton quaternion, body rates; diagonal inertia; collective thrust along -z body;
    gravity along +z inertial. State: a tuple of 13 floats (x, v, q, Omega)."""

    def __init__(self, mass, inertia, gravity, thrust):
        self.m, (self.ix, self.iy, self.iz), self.g, self.thrust = mass, inertia, gravity, thrust

    def derivative(self, y, force, moment):
        _, _, _, vx, vy, vz, qw, qx, qy, qz, p, q, r = y
        # Thrust -T z_B in inertial axes: -T times the third column of R(q).
        tx = -self.thrust * 2.0 * (qx * qz + qw * qy)
        ty = -self.thrust * 2.0 * (qy * qz - qw * qx)
        tz = -self.thrust * (1.0 - 2.0 * (qx * qx + qy * qy))
        m = self.m
        return (
            vx, vy, vz,
            (force[0] + tx) / m, (force[1] + ty) / m, (force[2] + tz) / m + self.g,
            0.5 * (-qx * p - qy * q - qz * r),
            0.5 * (qw * p + qy * r - qz * q),
            0.5 * (qw * q + qz * p - qx * r),
            0.5 * (qw * r + qx * q - qy * p),
            (moment[0] - (self.iz - self.iy) * q * r) / self.ix,
            (moment[1] - (self.ix - self.iz) * r * p) / self.iy,
            (moment[2] - (self.iy - self.ix) * p * q) / self.iz,
        )

    def step(self, y, h, force, moment):
        """One RK4 step of h with the loads held; the quaternion renormalised."""
        def add(a, k, s):
            return tuple(ai + s * ki for ai, ki in zip(a, k))
        k1 = self.derivative(y, force, moment)
        k2 = self.derivative(add(y, k1, 0.5 * h), force, moment)
        k3 = self.derivative(add(y, k2, 0.5 * h), force, moment)
        k4 = self.derivative(add(y, k3, h), force, moment)
        y = tuple(yi + h / 6.0 * (a + 2.0 * b + 2.0 * c + d) for yi, a, b, c, d in zip(y, k1, k2, k3, k4))
        n = math.sqrt(sum(v * v for v in y[6:10]))
        return y[:6] + tuple(v / n for v in y[6:10]) + y[10:]


def cosimulate(slave, vr, body, y0, h, stop=STOP, loads=MEAN_LOADS):
    """The body from y0 stepped with the FMU's `loads` at h to `stop`; the terminal state."""
    pose = [vr[n] for n in POSE]
    refs = [vr[n] for n in loads]
    y = y0
    for k in range(int(round(stop / h))):
        slave.fmu.setReal(pose, list(y))
        slave.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        f = slave.fmu.getReal(refs)
        force = (f[0] + f[3], f[1] + f[4], f[2] + f[5])
        moment = (f[6] + f[9], f[7] + f[10], f[8] + f[11])
        y = body.step(y, h, force, moment)
    return dict(zip(POSE, y))


@pytest.fixture(scope="module")
def vehicle(unzipdir, md, vr):
    """QuadBlast's vehicle and start, as QuadBlast.fmu itself gives them."""
    s = Slave(unzipdir, md, "vehicle")
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
        names = ["mass", "inertia_xx", "inertia_yy", "inertia_zz", "gravity", "thrust_1", "thrust_2", "thrust_3",
                 "thrust_4", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"]
        v = s.get(names, vr)
    finally:
        s.close()
    body = RigidBody(v["mass"], (v["inertia_xx"], v["inertia_yy"], v["inertia_zz"]), v["gravity"],
                     sum(v[f"thrust_{i}"] for i in range(1, 5)))
    return body, tuple(v[n] for n in POSE)


@pytest.fixture(scope="module")
def quadblast_terminal(default_run):
    """QuadBlast.fmu's own run of the default experiment, at 90 ms."""
    return {n: float(default_run[n][-1]) for n in TERMINAL}


@pytest.fixture(scope="module")
def runs(loads_unzipdir, loads_md, loads_vr, vehicle):
    """Terminal states of the co-simulations: {("mean" | "naive", h): state}."""
    body, y0 = vehicle
    out = {}
    for kind, loads in (("mean", MEAN_LOADS), ("naive", INSTANT_LOADS)):
        for h in H_VALUES:
            s = Slave(loads_unzipdir, loads_md, f"{kind} {h}")
            try:
                s.setup(stop=None)
                out[(kind, h)] = cosimulate(s, loads_vr, body, y0, h, loads=loads)
            finally:
                s.close()
    return out


def relative_errors(state, reference):
    return {n: abs(state[n] - reference[n]) / abs(reference[n]) for n in TERMINAL}


def test_the_host_s_body_is_quadblast_s_vehicle_hovering(vehicle, vr, loads_md):
    body, y0 = vehicle
    # SPEC 2: 2.0 kg, diag(0.01875, 0.01875, 0.0365) kg m^2; SPEC 5: hover thrust m g.
    assert (body.m, body.ix, body.iy, body.iz) == pytest.approx((2.0, 0.01875, 0.01875, 0.0365), rel=1e-12)
    assert body.thrust == pytest.approx(body.m * body.g, rel=1e-12)
    # QuadBlastLoads starts from the same pose (SPEC 12: the default scenario at rest).
    starts = {v.name: float(v.start) for v in loads_md.modelVariables if v.causality == "input"}
    assert tuple(starts[n] for n in POSE) == pytest.approx(y0, abs=1e-15)
    # Without loads the body hovers (a wrong 6-DOF would drift).
    y = y0
    for _ in range(100):
        y = body.step(y, 1e-3, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert max(abs(a - b) for a, b in zip(y, y0)) < 1e-12


def test_mean_loads_converge_to_quadblast_at_first_order(runs, quadblast_terminal):
    errors = {h: relative_errors(runs[("mean", h)], quadblast_terminal) for h in H_VALUES}
    table = "\n".join(f"  h = {h:g}: " + ", ".join(f"{n} {errors[h][n]:.2e}" for n in TERMINAL) for h in H_VALUES)
    # At h = 1e-3 s within 5 %.
    for n in TERMINAL:
        assert errors[1e-3][n] < 0.05, f"{n} at h = 1e-3:\n{table}"
    # First order: the observed order log10(e(h) / e(h / 10)) near 1 on every decade
    # (the roll rate's error also has a part in h^2, which shows at the coarse steps),
    # closest to 1 on the finest.
    decades = list(zip(H_VALUES, H_VALUES[1:]))
    for k, (big, small) in enumerate(decades):
        for n in TERMINAL:
            order = math.log10(errors[big][n] / errors[small][n])
            high = 1.3 if k == len(decades) - 1 else 1.45
            assert 0.8 < order < high, f"{n}: observed order {order:.2f} from h = {big:g} to {small:g}\n{table}"


def test_naive_sampling_does_not_converge_at_a_millisecond(runs, quadblast_terminal):
    mean = relative_errors(runs[("mean", 1e-3)], quadblast_terminal)
    naive = relative_errors(runs[("naive", 1e-3)], quadblast_terminal)
    missed = [n for n in TERMINAL if naive[n] > 0.05]
    assert missed, f"the sampled loads gave {naive} at h = 1e-3 (the means {mean})"
    # And far worse than the means on each.
    for n in TERMINAL:
        assert naive[n] > 3.0 * mean[n], f"{n}: naive {naive[n]:.3e}, mean {mean[n]:.3e}"


def test_outputs_are_zero_until_the_first_step_then_describe_it(loads_unzipdir, loads_md, loads_vr):
    outputs = [v.name for v in loads_md.modelVariables if v.causality == "output"]
    s = Slave(loads_unzipdir, loads_md, "zero")
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        assert set(s.get(outputs, loads_vr).values()) == {0.0}
        s.fmu.exitInitializationMode()
        assert set(s.get(outputs, loads_vr).values()) == {0.0}
        # A step across the front's arrival at G (5.19 ms): loads, impulse, peaks.
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=6e-3)
        o = s.get(outputs, loads_vr)
        assert o["peak_blast_force"] > 1000.0 and o["blast_impulse_y"] != 0.0
        assert o["blast_impulse_y"] == pytest.approx(6e-3 * o["mean_blast_force_y"], rel=1e-12)
        # Level and at rest the body axes are the inertial ones.
        for a in "xyz":
            total = o[f"mean_blast_force_{a}"] + o[f"mean_drag_force_{a}"]
            assert o[f"mean_force_body_{a}"] == pytest.approx(total, rel=1e-12, abs=1e-9)
        # Setting the inputs changes no output (no direct feedthrough).
        s.fmu.setReal([loads_vr["vy"]], [3.0])
        assert s.get(outputs, loads_vr) == o
    finally:
        s.close()


def test_bad_inputs_are_refused_with_a_message(loads_unzipdir, loads_md, loads_vr):
    s = Slave(loads_unzipdir, loads_md, "bad", logging_on=True)
    try:
        s.setup(stop=None)
        with pytest.raises(FMICallException):
            s.fmu.setReal([loads_vr["vz"]], [float("nan")])
        assert any(st == 3 and "vz" in m and "finite" in m for st, _, m in s.messages), s.messages
        s.fmu.setReal([loads_vr[n] for n in ("qw", "qx", "qy", "qz")], [0.0, 0.0, 1e-9, 0.0])
        with pytest.raises(FMICallException):
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
        assert any(st == 3 and "qw, qx, qy, qz" in m and "1e-6" in m for st, _, m in s.messages), s.messages
        # Refused, nothing changed: with a usable attitude the step goes ahead.
        s.fmu.setReal([loads_vr["qw"]], [2.0])
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
    finally:
        s.close()


def test_a_serialized_state_continues_bit_for_bit(loads_unzipdir, loads_md, loads_vr):
    outputs = [loads_vr[v.name] for v in loads_md.modelVariables if v.causality == "output"]
    pose = [loads_vr[n] for n in POSE]

    def moving(t):
        return [0.1 * t, 2.5 + 1.4 * t, -4.33 - 2.3 * t, 0.1, 1.4, -2.3, 0.99, 0.1, 0.0, 0.0, 3.0, -1.0, 0.5]

    a, b = Slave(loads_unzipdir, loads_md, "a"), Slave(loads_unzipdir, loads_md, "b")
    try:
        a.setup(stop=None)
        b.setup(stop=None)
        h = 2e-4
        for k in range(25):
            a.fmu.setReal(pose, moving(k * h))
            a.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        st = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(st)
        a.fmu.freeFMUstate(st)
        restored = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(restored)
        b.fmu.freeFMUstate(restored)
        assert b.fmu.getReal(outputs) == a.fmu.getReal(outputs)
        for k in range(25, 40):
            for s in (a, b):
                s.fmu.setReal(pose, moving(k * h))
                s.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            assert a.fmu.getReal(outputs) == b.fmu.getReal(outputs), k
        assert a.fmu.getReal([loads_vr["peak_blast_force"]])[0] > 1000.0
    finally:
        a.close()
        b.close()


def test_identity_and_interface(loads_md, md):
    """SPEC 12: its own name, identifier and GUID; the pose in, the means out; the blast's
    and the spheres' parameters, none of the rigid body's, with QuadBlast's references."""
    assert (loads_md.modelName, loads_md.coSimulation.modelIdentifier) == ("QuadBlastLoads", "QuadBlastLoads")
    assert loads_md.guid != md.guid
    v = {x.name: x for x in loads_md.modelVariables}
    assert [x.name for x in loads_md.modelVariables if x.causality == "input"] == POSE
    for n in MEANS + [f"{t}_{a}" for t in ("blast_force", "blast_moment", "blast_impulse", "wind") for a in "xyz"] + [
            "peak_blast_force", "peak_blast_moment", "overpressure"]:
        assert (v[n].causality, v[n].variability, v[n].type) == ("output", "continuous", "Real"), n
    quadblast = {x.name: x for x in md.modelVariables}
    for x in loads_md.modelVariables:
        if x.causality == "parameter":
            if x.name != "quadrature_tolerance":
                assert quadblast[x.name].valueReference == x.valueReference, x.name
    for n in ("body_mass", "motor_mass", "arm_mass", "gravity", "max_thrust", "initial_x", "solver", "solver_tolerance"):
        assert n not in v, n
    for n in ("charge_mass", "blast_model", "burst_type", "friedlander_decay", "wave_geometry", "wind_model",
              "body_radius", "motor_radius", "arm_length", "air_density", "body_drag_coefficient"):
        assert v[n].causality == "parameter", n
    assert float(v["quadrature_tolerance"].start) == 1e-10
