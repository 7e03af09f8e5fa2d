"""How much of fmpy's simulate_fmu wall time is spent inside the FMU (run by
`cargo xtask bench`; not a test).

Method. fmpy (0.3.x) calls every FMI function through one table per instance,
``FMU2Slave._functions`` (name -> ctypes function), from ``_FMU._call``. After fmpy
has loaded that table we replace each entry with a thin wrapper that reads
``time.perf_counter_ns()`` before and after the ctypes call and adds the difference
to a counter. "Inside the FMU" is that sum over every FMI call of the run
(fmi2Instantiate ... fmi2FreeInstance, 900 fmi2DoStep, the fmi2GetReal of the
recorder, ...). It includes the ctypes argument conversion of each call (well under
a microsecond), so it is an upper bound of the time in QuadBlast's own code; the
wrapper's two clock reads (~0.1 us) add to the wall time, which is why the
uninstrumented wall time is reported next to it. The share is inside / wall of the
same instrumented run, median over the runs. Two settings:

* ``full``: ``simulate_fmu("QuadBlast.fmu", output_interval=1e-4)`` as a user calls
  it: extraction of the zip, reading and validating the model description, the
  simulation loop, the result array;
* ``loop_only``: the FMU extracted and its model description read once beforehand,
  ``validate=False``: what a host pays per run once the FMU is loaded.
"""

import argparse
import json
import shutil
import statistics
import tempfile
import time

import fmpy
import fmpy.fmi2

_original_load = fmpy.fmi2.FMU2Slave._loadFunctions
_counter = {"ns": 0, "calls": 0, "enabled": False, "by_function": {}}


class _Timed:
    __slots__ = ("f", "name", "argnames", "argtypes", "restype")

    def __init__(self, name, f):
        self.f = f
        self.name = name
        self.argnames = getattr(f, "argnames", None)
        self.argtypes = f.argtypes
        self.restype = f.restype

    def __call__(self, *args):
        t0 = time.perf_counter_ns()
        result = self.f(*args)
        dt = time.perf_counter_ns() - t0
        _counter["ns"] += dt
        _counter["calls"] += 1
        by = _counter["by_function"]
        by[self.name] = by.get(self.name, 0) + dt
        return result


def _instrumented_load(self):
    _original_load(self)
    if _counter["enabled"]:
        self._functions = {name: _Timed(name, f) for name, f in self._functions.items()}


fmpy.fmi2.FMU2Slave._loadFunctions = _instrumented_load


def _one(call, instrumented):
    _counter.update(ns=0, calls=0, enabled=instrumented, by_function={})
    t0 = time.perf_counter_ns()
    result = call()
    wall = time.perf_counter_ns() - t0
    _counter["enabled"] = False
    assert abs(result["time"][-1] - 0.09) < 1e-12, result["time"][-1]
    return wall * 1e-9, _counter["ns"] * 1e-9, _counter["calls"], len(result) - 1, dict(_counter["by_function"])


def _stats(values):
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def measure(call, runs):
    call()  # warm-up: imports, page cache, library load
    walls, insides, shares, plain = [], [], [], []
    by_function = {}
    calls = steps = 0
    for _ in range(runs):
        wall, inside, calls, steps, by = _one(call, True)
        for name, ns in by.items():
            by_function.setdefault(name, []).append(ns * 1e-9)
        walls.append(wall)
        insides.append(inside)
        shares.append(inside / wall)
        plain.append(_one(call, False)[0])
    return {
        "simulate_fmu_wall_s": _stats(walls),
        "simulate_fmu_wall_uninstrumented_s": _stats(plain),
        "inside_fmu_s": _stats(insides),
        "share_inside_fmu": _stats(shares),
        "fmi_calls_per_run": calls,
        "communication_steps": steps,
        "fmpy_us_per_step_outside_fmu": _stats([(w - i) / steps * 1e6 for w, i in zip(walls, insides)]),
        "inside_fmu_by_function_median_s": {
            name: statistics.median(v) for name, v in sorted(by_function.items(), key=lambda kv: -statistics.median(kv[1]))
        },
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", required=True)
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--json", required=True, help="where to write the figures")
    args = ap.parse_args()

    full = measure(lambda: fmpy.simulate_fmu(args.fmu, fmi_type="CoSimulation", output_interval=1e-4), args.runs)

    unzipdir = tempfile.mkdtemp(prefix="quadblast-bench-")
    try:
        fmpy.extract(args.fmu, unzipdir=unzipdir)
        md = fmpy.read_model_description(unzipdir)
        loop = measure(
            lambda: fmpy.simulate_fmu(
                unzipdir, model_description=md, validate=False, fmi_type="CoSimulation", output_interval=1e-4
            ),
            args.runs,
        )
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)

    doc = {
        "method": "ctypes FMI calls of fmpy's FMU2Slave wrapped with perf_counter_ns; "
        "share = time inside FMI calls / simulate_fmu wall time of the same run; "
        "default experiment, output_interval 1e-4 (900 doSteps)",
        "fmpy_version": fmpy.__version__,
        "runs": args.runs,
        **full,
        "loop_only": loop,
    }
    with open(args.json, "w") as f:
        json.dump(doc, f, indent=2)
    print(
        f"fmpy simulate_fmu: {full['simulate_fmu_wall_s']['median'] * 1e3:.1f} ms wall, "
        f"{full['inside_fmu_s']['median'] * 1e3:.2f} ms inside the FMU "
        f"({full['share_inside_fmu']['median'] * 100:.1f} %); "
        f"loop only: {loop['simulate_fmu_wall_s']['median'] * 1e3:.1f} ms, "
        f"{loop['share_inside_fmu']['median'] * 100:.1f} % inside"
    )


if __name__ == "__main__":
    main()
