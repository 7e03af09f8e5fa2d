"""Validate FMI Cross-Check folders written by `cargo xtask crosscheck`.

usage: python examples/crosscheck_validate.py [--json OUT.json] MODEL_DIR [MODEL_DIR ...]

Each MODEL_DIR is <...>/2.0/cs/<platform>/<tool>/<version>/<name>/ holding <name>.fmu,
<name>_ref.csv, <name>_in.csv and <name>_ref.opt. For each:
1. fmpy.cross_check.validate_vendor_repo.validate_test_fmu: the folder against the
   cross-check rules (model description valid, FMI 2.0 CS, _ref.opt complete and
   consistent, CSVs readable with increasing time and only the FMU's variable names,
   file sizes);
2. the FMU simulated by fmpy (simulate_fmu with _in.csv as input and the _ref.opt
   start, stop and step, no tolerance passed) and fmpy.cross_check.validate_result:
   every reference signal inside fmpy's band around the result;
3. the largest relative deviation of the simulation from the reference (reported).
Exit status 1 if any folder has a problem.
"""

import argparse
import json
import os
import sys

import numpy as np

import fmpy
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file


def check(model_dir):
    name = os.path.basename(os.path.normpath(model_dir))
    problems = list(validate_test_fmu(model_dir))
    opts = read_ref_opt_file(os.path.join(model_dir, f"{name}_ref.opt"))
    reference = read_csv(os.path.join(model_dir, f"{name}_ref.csv"))
    inputs = read_csv(os.path.join(model_dir, f"{name}_in.csv"))
    result = fmpy.simulate_fmu(
        os.path.join(model_dir, f"{name}.fmu"),
        start_time=opts["StartTime"],
        stop_time=opts["StopTime"],
        output_interval=opts["StepSize"],
        input=inputs,
        output=list(reference.dtype.names[1:]),
    )
    problem = validate_result(result, reference, opts["StartTime"], opts["StopTime"])
    if problem:
        problems.append(f"validate_result: {problem}")
    worst, worst_name = 0.0, None
    if result.shape == reference.shape:
        for n in reference.dtype.names[1:]:
            a, b = result[n], reference[n]
            d = np.abs(a - b)
            scale = np.maximum(np.abs(a), np.abs(b))
            rel = np.where(d > 1e-9, d / np.where(scale > 0, scale, 1), 0.0)
            if rel.max() > worst:
                worst, worst_name = float(rel.max()), n
    else:
        problems.append(f"result has {result.shape} samples, reference {reference.shape}")
    return {
        "model_dir": model_dir,
        "samples": int(reference.shape[0]),
        "signals": len(reference.dtype.names) - 1,
        "problems": problems,
        "max_rel_deviation_from_ref": worst,
        "max_rel_deviation_signal": worst_name,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json")
    ap.add_argument("dirs", nargs="+")
    args = ap.parse_args()
    reports = [check(d) for d in args.dirs]
    for r in reports:
        status = "passed" if not r["problems"] else "FAILED"
        where = r["max_rel_deviation_signal"]
        deviation = (f"largest relative deviation of fmpy's run from the reference "
                     f"{r['max_rel_deviation_from_ref']:.2e} in {where}" if where is not None
                     else "fmpy's run equals the reference bit for bit")
        print(f"{r['model_dir']}: {status} ({r['samples']} samples x {r['signals']} signals; {deviation}, "
              f"absolute floor 1e-9)")
        for p in r["problems"]:
            print(f"  problem: {p}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(reports, f, indent=2)
    sys.exit(1 if any(r["problems"] for r in reports) else 0)


if __name__ == "__main__":
    main()
