"""Invalid parameters are refused at fmi2ExitInitializationMode with a message naming
the variable (SPEC 8.2, 8.4), and bad calls fail cleanly."""

import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import STOP, Slave

ERROR = 3


@pytest.mark.parametrize(
    "name, value",
    [
        ("charge_mass", 0.0),
        ("charge_mass", -10.0),
        ("body_radius", -1.0),
        ("motor_radius", 0.0),
        ("initial_x", math.nan),
        ("blast_z", math.inf),
        ("air_density", -1.0),
        ("front_speed_exponent", 0.5),
        ("solver_tolerance", 1.0),
    ],
)
def test_refused_at_exit_initialization_mode(unzipdir, md, vr, name, value):
    s = Slave(unzipdir, md)
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
        s.fmu.setReal([vr[name]], [value])  # accepted here, checked when initialization ends
        with pytest.raises(FMICallException) as info:
            s.fmu.exitInitializationMode()
        assert info.value.status == ERROR
        errors = [(cat, m) for st, cat, m in s.messages if st == ERROR]
        assert errors, s.messages
        assert any(name in m for _, m in errors), errors
        assert all(cat for cat, _ in errors), errors
    finally:
        s.fmu.freeInstance()


def test_vehicle_inside_the_charge_is_refused(unzipdir, md, vr):
    """The charge is a point outside the vehicle: a sphere reaching it is refused."""
    s = Slave(unzipdir, md)
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
        s.fmu.setReal([vr["initial_x"], vr["initial_y"], vr["initial_z"]], [0.0, 0.0, 0.01])
        with pytest.raises(FMICallException):
            s.fmu.exitInitializationMode()
        assert any(st == ERROR for st, _, _ in s.messages), s.messages
    finally:
        s.fmu.freeInstance()


def test_wrong_value_references_and_states(unzipdir, md, vr):
    s = Slave(unzipdir, md)
    try:
        s.setup()
        with pytest.raises(FMICallException):
            s.fmu.getReal([999_999])
        assert any("999999" in m for st, _, m in s.messages if st == ERROR), s.messages
        with pytest.raises(FMICallException):  # an output is not settable
            s.fmu.setReal([vr["x"]], [1.0])
        with pytest.raises(FMICallException):  # a fixed parameter after initialization
            s.fmu.setReal([vr["charge_mass"]], [20.0])
        with pytest.raises(FMICallException):  # wrong communication point
            s.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=1e-4)
        with pytest.raises(FMICallException):  # non-positive step
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0)
        with pytest.raises(FMICallException):  # beyond the stop time
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    finally:
        s.fmu.freeInstance()


def test_illegal_call_sequence_is_reported(unzipdir, md):
    s = Slave(unzipdir, md)
    try:
        with pytest.raises(FMICallException):
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
        assert any("Illegal call sequence" in m for st, _, m in s.messages if st == ERROR), s.messages
    finally:
        s.fmu.freeInstance()


def test_tiny_step_ends_exactly_where_asked(unzipdir, md, vr):
    """SPEC 8.4: any h > 0, 1e-13 included."""
    s = Slave(unzipdir, md)
    try:
        s.setup()
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-13)
        s.fmu.doStep(currentCommunicationPoint=1e-13, communicationStepSize=1e-4 - 1e-13)
        from fmpy.fmi2 import fmi2LastSuccessfulTime

        assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(1e-4, rel=1e-15)
    finally:
        s.close()
