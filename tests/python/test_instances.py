"""Any number of instances in one process, no shared state (SPEC 8.4)."""

import threading

import pytest

from conftest import OUTPUTS, STOP, Slave, fmpy_grid

H = 1e-4


def grid(t_end, h=H):
    """(communication point, step size) pairs of fmpy's grid from 0."""
    points = [0.0, *fmpy_grid(0.0, t_end, h)]
    return [(t, nxt - t) for t, nxt in zip(points, points[1:])]


def run_alone(unzipdir, md, vr, reals=None):
    s = Slave(unzipdir, md)
    try:
        s.setup(reals=reals, vr=vr)
        rows = []
        for t, h in grid(STOP):
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append(tuple(s.fmu.getReal([vr[o] for o in OUTPUTS])))
    finally:
        s.close()
    return rows


@pytest.fixture(scope="module")
def alone(unzipdir, md, vr):
    return run_alone(unzipdir, md, vr)


def test_two_interleaved_instances_are_identical_to_one_alone(unzipdir, md, vr, alone):
    a, b = Slave(unzipdir, md, "a"), Slave(unzipdir, md, "b")
    rows_a, rows_b = [], []
    try:
        a.setup()
        b.setup()
        for t, h in grid(STOP):
            for s, rows in ((a, rows_a), (b, rows_b)):
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                rows.append(tuple(s.fmu.getReal([vr[o] for o in OUTPUTS])))
    finally:
        a.close()
        b.close()
    assert rows_a == alone
    assert rows_b == alone


def test_instances_with_different_parameters_do_not_interfere(unzipdir, md, vr, alone):
    big = run_alone(unzipdir, md, vr, reals={"charge_mass": 20.0})
    a, b = Slave(unzipdir, md, "default"), Slave(unzipdir, md, "big")
    rows_a, rows_b = [], []
    try:
        a.setup()
        b.setup(reals={"charge_mass": 20.0}, vr=vr)
        for t, h in grid(STOP):
            # b steps twice as often as a (two half steps), a once.
            b.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h / 2)
            a.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            b.fmu.doStep(currentCommunicationPoint=t + h / 2, communicationStepSize=(t + h) - (t + h / 2))
            rows_a.append(tuple(a.fmu.getReal([vr[o] for o in OUTPUTS])))
            rows_b.append(tuple(b.fmu.getReal([vr[o] for o in OUTPUTS])))
    finally:
        a.close()
        b.close()
    assert rows_a == alone
    p = OUTPUTS.index("peak_blast_force")
    assert rows_b[-1][p] > 1.5 * alone[-1][p]
    # b took other communication steps: the same run to the SPEC 6 tolerance.
    for x, y in zip(rows_b[-1], big[-1]):
        assert abs(x - y) <= max(1e-8 * max(abs(x), abs(y)), 1e-10)


def test_instances_in_threads(unzipdir, md, vr, alone):
    """Four instances stepped concurrently from four threads."""
    results, errors = {}, []

    def worker(k):
        try:
            results[k] = run_alone(unzipdir, md, vr)
        except Exception as e:  # pragma: no cover - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors, errors
    for k in range(4):
        assert results[k] == alone, k
