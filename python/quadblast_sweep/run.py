"""One case through the FMU (fmpy FMU2Slave), open loop or closed loop.

A case is a dict ``{"case": k, "columns": {...}, "variables": {FMU variable: value}}``
(:meth:`quadblast_sweep.spec.BoundSweep.cases`). A run returns a row::

    {"case": k, "status": "ok" | "error", "message": "" | the FMU's message,
     "outputs": [value of each recorded output at stop_time (NaN in an error row)],
     "extra": {column: value}}   # closed loop: what the controller's finish() returned

and never raises for a case the FMU refuses or cannot step (or a controller that fails):
that case is a row with status "error".

Sequence (open loop): [fmi2Reset of the worker's instance, or fmi2Instantiate], set the
case's variables (fmi2SetReal/Integer/Boolean), fmi2SetupExperiment(no tolerance, start 0,
stop stop_time), fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2DoStep on the
grid of :func:`fmpy_grid`, fmi2GetReal of the outputs.

Closed loop: the same, with a controller between the steps (the communication step is the
control period ``1 / rate_hz``). The controller protocol:

``controller_factory(case, start) -> controller``
    called once per case after fmi2ExitInitializationMode. ``case`` is the case dict above;
    ``start`` maps the name of every Real variable of the FMU (parameters, calculated
    parameters such as ``mass`` or ``inertia_xx``, outputs) to its value at t = 0.
    The factory must be picklable (a module-level function or class instance) to go to
    Dask workers. It may have an attribute ``columns`` (list of names): the extra columns
    its controllers' ``finish`` returns, so that they exist even in an all-error table.
``controller(t, outputs) -> {input name: value}``
    called at every control time ``t_n = n / rate_hz`` (the fmpy grid, the last step cut
    at stop_time) before the step from ``t_n``; ``outputs`` maps every output of the FMU to
    its value at ``t_n``. The returned inputs (Real) are set and held over the step; an
    empty dict (or None) keeps the previous values.
``controller.finish(t, outputs) -> {column: float}`` (optional)
    called once after the last step with the final time and outputs: extra columns of the
    row (for example a recovery time computed from every sample the controller saw).
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass
from typing import Any, Callable

from . import fmu as fmucache
from .fmu import FmuRef

__all__ = ["fmpy_grid", "RunConfig", "run_open_loop", "run_closed_loop", "run_case", "run_chunk"]


def fmpy_grid(start: float, stop: float, interval: float) -> list:
    """The (t, h) pairs of fmpy's simulate_fmu co-simulation loop (xtask reference.rs
    ``fmpy_grid``): ``t_{n+1} = start + (n + 1) * interval`` until ``t >= stop`` (with
    math.isclose), the last point cut to ``stop`` unless it is already isclose to it."""
    return [(t, nxt - t) for t, nxt in _points(start, stop, interval)]


@functools.lru_cache(maxsize=8)
def _grid(stop: float, interval: float) -> tuple:
    """:func:`fmpy_grid` from 0, computed once per sweep (every case shares it)."""
    return tuple(fmpy_grid(0.0, stop, interval))


def _points(start, stop, interval):
    """(t_n, t_{n+1}) of :func:`fmpy_grid`."""
    pts = []
    t = start
    n = 0
    while not (t > stop or math.isclose(t, stop)):
        nxt = start + (n + 1) * interval
        if nxt > stop and not math.isclose(nxt, stop):
            nxt = stop
        pts.append((t, nxt))
        t = nxt
        n += 1
    return pts


@dataclass(frozen=True)
class RunConfig:
    """What every case of a sweep shares."""

    stop_time: float
    step: float
    outputs: tuple
    controller_factory: Any = None  # None: open loop
    rate_hz: float | None = None

    @property
    def closed_loop(self) -> bool:
        return self.controller_factory is not None


_REFS: dict = {}


def _ref(fmu) -> FmuRef:
    if isinstance(fmu, FmuRef):
        return fmu
    path = os.path.abspath(os.fspath(fmu))
    st = os.stat(path)
    key = (path, st.st_mtime_ns, st.st_size)
    if key not in _REFS:
        _REFS[key] = FmuRef.from_path(path)
    return _REFS[key]


def _error_row(case, outputs, message, extra_columns=()):
    return {"case": case["case"], "status": "error", "message": message,
            "outputs": [math.nan] * len(outputs), "extra": {c: math.nan for c in extra_columns}}


def _set(inst, variables: dict):
    fmu, var, vr = inst.fmu, inst.var, inst.vr
    groups = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
    for name, value in variables.items():
        v = var.get(name)
        if v is None:
            raise KeyError(f"{inst.md.modelName} has no variable {name}")
        kind = "Integer" if v.type == "Enumeration" else v.type
        if kind not in groups:
            raise TypeError(f"{name} is {v.type}: not supported")
        groups[kind][0].append(vr[name])
        groups[kind][1].append(value)
    if groups["Real"][0]:
        fmu.setReal(groups["Real"][0], [float(x) for x in groups["Real"][1]])
    if groups["Integer"][0]:
        fmu.setInteger(groups["Integer"][0], [int(x) for x in groups["Integer"][1]])
    if groups["Boolean"][0]:
        fmu.setBoolean(groups["Boolean"][0], [bool(x) for x in groups["Boolean"][1]])


def _start(inst, variables, stop_time):
    fmu = inst.prepare()
    _set(inst, variables)
    fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def _fmu_message(inst, exc) -> str:
    return inst.last_error() or f"{type(exc).__name__}: {exc}"


def run_open_loop(case: dict, fmu, stop_time: float, step: float, outputs) -> dict:
    """One open-loop case on the calling thread's cached instance of ``fmu`` (an
    :class:`FmuRef` or a path). Returns the row; never raises for an FMU failure."""
    ref = _ref(fmu)
    outputs = list(outputs)
    try:
        inst = fmucache.instance(ref)
    except Exception as e:  # the FMU cannot be loaded here: not a property of the case
        raise RuntimeError(f"cannot load the FMU: {e}") from e
    try:
        f = _start(inst, case["variables"], stop_time)
        # fmi2DoStep straight through ctypes (fmpy's FMU2Slave.doStep, the same function
        # with the same arguments, adds about half the cost of a step here in Python).
        raw = getattr(f, "_functions", {}).get("fmi2DoStep")
        if raw is None:  # another fmpy version: its wrapper
            for t, h in _grid(stop_time, step):
                f.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        else:
            c = f.component
            for t, h in _grid(stop_time, step):
                status = raw(c, t, h, 1)
                if status > 1:  # fmi2Discard, fmi2Error, fmi2Fatal: the logger has the message
                    raise RuntimeError(f"fmi2DoStep at t = {t!r} s returned status {status}")
        values = f.getReal([inst.vr[n] for n in outputs])
    except Exception as e:
        inst.failed()
        return _error_row(case, outputs, _fmu_message(inst, e))
    return {"case": case["case"], "status": "ok", "message": "", "outputs": values, "extra": {}}


class _ControllerError(Exception):
    pass


def run_closed_loop(case: dict, controller_factory: Callable, rate_hz: float, fmu, stop_time: float,
                    outputs) -> dict:
    """One closed-loop case: the controller (protocol in the module docstring) updates the
    inputs at ``rate_hz`` on the grid ``fmpy_grid(0, stop_time, 1.0 / rate_hz)``."""
    ref = _ref(fmu)
    outputs = list(outputs)
    extra_columns = list(getattr(controller_factory, "columns", ()) or ())
    inst = fmucache.instance(ref)
    try:
        f = _start(inst, case["variables"], stop_time)
        md = inst.md
        reals = [v.name for v in md.modelVariables if v.type == "Real"]
        start = dict(zip(reals, f.getReal([inst.vr[n] for n in reals])))
        out_names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        out_vrs = [inst.vr[n] for n in out_names]
        inputs = {v.name: v.valueReference for v in md.modelVariables if v.causality == "input" and v.type == "Real"}
        try:
            ctrl = controller_factory(case, start)
        except Exception as e:
            raise _ControllerError(f"controller factory: {type(e).__name__}: {e}") from e
        get, set_real, do_step = f.getReal, f.setReal, f.doStep
        t_end = 0.0
        for t, t_end in _points(0.0, stop_time, 1.0 / rate_hz):
            h = t_end - t
            o = dict(zip(out_names, get(out_vrs)))
            try:
                cmd = ctrl(t, o)
            except Exception as e:
                raise _ControllerError(f"controller at t = {t!r}: {type(e).__name__}: {e}") from e
            if cmd:
                try:
                    vrs = [inputs[n] for n in cmd]
                except KeyError as e:
                    raise _ControllerError(f"controller at t = {t!r}: {e.args[0]!r} is not a Real input of "
                                           f"{md.modelName}") from None
                set_real(vrs, [float(x) for x in cmd.values()])
            do_step(currentCommunicationPoint=t, communicationStepSize=h)
        values = f.getReal([inst.vr[n] for n in outputs])
        extra = {}
        if hasattr(ctrl, "finish"):
            final = dict(zip(out_names, get(out_vrs)))
            try:
                extra = dict(ctrl.finish(t_end, final) or {})
            except Exception as e:
                raise _ControllerError(f"controller finish: {type(e).__name__}: {e}") from e
    except _ControllerError as e:
        return _error_row(case, outputs, str(e), extra_columns)
    except Exception as e:
        inst.failed()
        return _error_row(case, outputs, _fmu_message(inst, e), extra_columns)
    return {"case": case["case"], "status": "ok", "message": "", "outputs": values,
            "extra": {k: float(v) for k, v in extra.items()}}


_FACTORIES: dict = {}


def controller_of(config: RunConfig):
    """The controller factory of a config: the object itself, or (as the Dask engine sends
    it) cloudpickle bytes, loaded once per process."""
    f = config.controller_factory
    if isinstance(f, (bytes, bytearray)):
        key = hash(bytes(f))
        if key not in _FACTORIES:
            import cloudpickle

            _FACTORIES.clear()
            try:
                _FACTORIES[key] = cloudpickle.loads(f)
            except Exception as e:
                raise RuntimeError(
                    f"worker pid {os.getpid()} cannot load the controller factory: {type(e).__name__}: {e} (install "
                    "its modules on the workers, or register them with cloudpickle.register_pickle_by_value)") from e
        return _FACTORIES[key]
    return f


def run_case(case: dict, fmu, config: RunConfig) -> dict:
    if config.closed_loop:
        return run_closed_loop(case, controller_of(config), config.rate_hz, fmu, config.stop_time,
                               config.outputs)
    return run_open_loop(case, fmu, config.stop_time, config.step, config.outputs)


def run_chunk(fmu: FmuRef, cases: list, config: RunConfig) -> dict:
    """The Dask task: every case of ``cases`` on this worker's instance. Pure: the rows
    depend only on the arguments (a fresh start per case), so a rerun after a lost worker
    gives the same rows."""
    rows = [run_case(c, fmu, config) for c in cases]
    inst = fmucache.instance(_ref(fmu))
    return {"rows": rows, "pid": os.getpid(), "instantiations": inst.instantiations, "resets": inst.resets,
            "process_cases": inst.cases}
