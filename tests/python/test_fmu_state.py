"""FMU state get/set/serialize/deserialize and reset, through fmpy's FMU2Slave (SPEC 8.4)."""


import pytest
from fmpy.fmi1 import FMICallException

from conftest import OUTPUTS, STOP, X0, Slave, fmpy_grid

H = 1e-4
T_SNAPSHOT = 0.005  # just before the front arrives (5.19 ms): the hard part follows


def trajectory(slave, vr, t_end, h=H):
    """Outputs after every step on the grid from slave.t to t_end."""
    rows = []
    refs = [vr[o] for o in OUTPUTS]
    slave.step_to(t_end, h, after_step=lambda: rows.append(tuple(slave.fmu.getReal(refs))))
    return rows


def assert_identical(a, b, what):
    assert len(a) == len(b), what
    for i, (ra, rb) in enumerate(zip(a, b)):
        if ra != rb:
            diffs = [f"{n}: {x!r} vs {y!r}" for n, x, y in zip(OUTPUTS, ra, rb) if x != y]
            pytest.fail(f"{what}: step {i + 1} differs: " + "; ".join(diffs[:6]))


@pytest.fixture(scope="module")
def uninterrupted(unzipdir, md, vr):
    s = Slave(unzipdir, md, "uninterrupted")
    try:
        s.setup()
        before = trajectory(s, vr, T_SNAPSHOT)
        after = trajectory(s, vr, STOP)
    finally:
        s.close()
    return before, after


def test_serialized_state_continues_bit_for_bit_in_another_instance(unzipdir, md, vr, uninterrupted):
    before_ref, after_ref = uninterrupted
    a = Slave(unzipdir, md, "a")
    b = Slave(unzipdir, md, "b")
    try:
        a.setup()
        before = trajectory(a, vr, T_SNAPSHOT)
        assert_identical(before, before_ref, "run up to the snapshot")
        state = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(state)
        a.fmu.freeFMUstate(state)
        assert len(blob) > 16

        b.setup()
        restored = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(restored)
        b.fmu.freeFMUstate(restored)
        b.t = a.t
        assert tuple(b.fmu.getReal([vr[o] for o in OUTPUTS])) == before[-1]

        # Continue both, interleaved step by step.
        rows_a, rows_b = [], []
        for nxt in fmpy_grid(a.t, STOP, H):
            for s, rows in ((a, rows_a), (b, rows_b)):
                s.fmu.doStep(currentCommunicationPoint=s.t, communicationStepSize=nxt - s.t)
                s.t = nxt
                rows.append(tuple(s.fmu.getReal([vr[o] for o in OUTPUTS])))
    finally:
        a.close()
        b.close()
    assert_identical(rows_a, after_ref, "the instance that was snapshotted")
    assert_identical(rows_b, after_ref, "the instance restored from the serialized state")


def test_set_state_rewinds_the_same_instance(unzipdir, md, vr, uninterrupted):
    _, after_ref = uninterrupted
    s = Slave(unzipdir, md)
    try:
        s.setup()
        trajectory(s, vr, T_SNAPSHOT)
        t_snap = s.t
        state = s.fmu.getFMUstate()
        trajectory(s, vr, 0.02)
        s.fmu.setFMUstate(state)
        s.t = t_snap
        again = trajectory(s, vr, STOP)
        s.fmu.freeFMUstate(state)
    finally:
        s.close()
    assert_identical(again, after_ref, "continuation after rewinding")


def test_serialized_state_is_validated(unzipdir, md, vr):
    """SPEC 8.4: magic, format version and GUID, validated on load: a damaged or
    truncated blob is refused with fmi2Error, not a crash."""
    a = Slave(unzipdir, md, "a")
    b = Slave(unzipdir, md, "b")
    try:
        a.setup()
        trajectory(a, vr, 0.001)
        st = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(st)
        a.fmu.freeFMUstate(st)
        b.setup()
        guid_bare = md.guid.strip("{}").encode()
        assert md.guid.encode() in blob or guid_bare in blob or bytes.fromhex(
            md.guid.strip("{}").replace("-", "")
        ) in blob, "the serialized state does not carry the GUID"
        for bad in (b"\0" * len(blob), blob[: len(blob) // 2], bytes([blob[0] ^ 0xFF]) + blob[1:]):
            with pytest.raises(FMICallException):
                b.fmu.deSerializeFMUstate(bad)
        assert any(status >= 3 for status, _, _ in b.messages), b.messages
    finally:
        a.close()
        b.close()


def test_reset_returns_to_the_start_values(unzipdir, md, vr, uninterrupted):
    before_ref, after_ref = uninterrupted
    s = Slave(unzipdir, md)
    try:
        s.setup(reals={"charge_mass": 20.0, "thrust_1": 6.0}, vr=vr)
        trajectory(s, vr, 0.01)
        s.fmu.reset()
        # FMI 2.0 allows fmi2GetReal from initialization mode on (not when just instantiated).
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
        assert s.fmu.getReal([vr["charge_mass"], vr["thrust_1"]]) == [10.0, 4.905]
        s.fmu.exitInitializationMode()
        s.t = 0.0
        assert tuple(s.get(["x", "y", "z", "p", "qw", "peak_blast_force"], vr).values()) == (
            *X0,
            0.0,
            1.0,
            0.0,
        )
        rows = trajectory(s, vr, T_SNAPSHOT) + trajectory(s, vr, STOP)
    finally:
        s.close()
    assert_identical(rows, before_ref + after_ref, "a run after reset")


def test_state_survives_a_byte_copy(unzipdir, md, vr):
    """Serialized states are plain little-endian bytes: the same blob deserializes twice."""
    s = Slave(unzipdir, md)
    try:
        s.setup()
        trajectory(s, vr, 0.002)
        st = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(st)
        s.fmu.freeFMUstate(st)
        copy = bytes(bytearray(blob))
        for _ in range(2):
            st2 = s.fmu.deSerializeFMUstate(copy)
            assert s.fmu.serializeFMUstate(st2) == blob
            s.fmu.freeFMUstate(st2)
    finally:
        s.close()
