"""libcosim (Open Simulation Platform, via libcosimpy) runs both FMUs to 90 ms.

libcosim calls fmi2SetupExperiment without a stop time, so the FMU's integrator is not
told to end a step at 90 ms and the state there comes from its dense output. The fmpy
run it is compared with to 1e-12 is therefore also made without a stop time
(set_stop_time=False); against the default fmpy run (stop time given) the SPEC 6
step-independence tolerance applies (1e-8 relative, 1e-10 absolute floor).
QuadBlastLoads, with its inputs held at their start values, gives in libcosim what it
gives in fmpy on the same grid.
"""

import pytest

from conftest import OUTPUTS, STATE, assert_close, terminal

libcosimpy = pytest.importorskip("libcosimpy")

from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

NS = 1_000_000_000


@pytest.fixture(scope="module")
def cosim_terminal(fmu, vr):
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=100_000)  # 1e-4 s in ns
    slave = CosimLocalSlave(fmu_path=fmu, instance_name="quadblast")
    index = execution.add_local_slave(local_slave=slave)
    assert index >= 0
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    assert execution.simulate_until(target_time=90_000_000)
    status = execution.status()
    assert status.current_time == 90_000_000
    values = observer.last_real_values(slave_index=index, variable_references=[vr[n] for n in OUTPUTS])
    return dict(zip(OUTPUTS, values))


def test_libcosim_matches_fmpy_to_1e_12(cosim_terminal, simulate):
    fmpy_run = simulate(set_stop_time=False)
    assert_close(cosim_terminal, terminal(fmpy_run, OUTPUTS), 1e-12, 1e-14, "libcosim vs fmpy (no stop time)")


def test_libcosim_matches_the_default_run_to_the_spec_tolerance(cosim_terminal, default_run):
    assert_close({n: cosim_terminal[n] for n in STATE}, terminal(default_run), 1e-8, 1e-10, "libcosim vs fmpy")


def test_libcosim_published_figures(cosim_terminal):
    assert cosim_terminal["peak_blast_force"] == pytest.approx(3328.69, abs=0.01)


@pytest.fixture(scope="module")
def cosim_loads_terminal(loads_fmu, loads_md):
    """QuadBlastLoads in libcosim, its inputs at their start values (the vehicle at rest
    at the default position), 90 ms at 1e-4 s."""
    outputs = [v for v in loads_md.modelVariables if v.causality == "output"]
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=100_000)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=loads_fmu, instance_name="loads"))
    assert index >= 0
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    assert execution.simulate_until(target_time=90_000_000)
    values = observer.last_real_values(slave_index=index, variable_references=[v.valueReference for v in outputs])
    return dict(zip([v.name for v in outputs], values))


def test_libcosim_runs_quadblastloads_as_fmpy_does(cosim_loads_terminal, loads_unzipdir, loads_md, loads_vr):
    from conftest import Slave

    s = Slave(loads_unzipdir, loads_md, "fmpy")
    try:
        s.setup(stop=None)
        s.step_to(0.09, 1e-4)
        fmpy_values = s.get(list(cosim_loads_terminal), loads_vr)
    finally:
        s.close()
    assert_close(cosim_loads_terminal, fmpy_values, 1e-12, 1e-12, "libcosim vs fmpy (QuadBlastLoads)")
    # The run saw the pulse: SPEC 6's peak, from the vehicle held at rest.
    assert cosim_loads_terminal["peak_blast_force"] == pytest.approx(3328.70, abs=0.01)
