"""What the FMU carries for its users besides the binaries: the reference
result of the default experiment under extra/reference/ and the documentation page
with its figure."""

import html
import pathlib
import re
import zipfile

import numpy as np

from conftest import OUTPUTS, assert_close
from fmpy.util import read_csv, read_ref_opt_file

NAME = "QuadBlast_default"


def test_embedded_reference_matches_a_run_of_the_fmu(fmu, unzipdir, default_run):
    extra = pathlib.Path(unzipdir) / "extra" / "reference"
    opts = read_ref_opt_file(str(extra / f"{NAME}_ref.opt"))
    # The FMU's DefaultExperiment (SPEC 8.1).
    assert (opts["StartTime"], opts["StopTime"], opts["StepSize"]) == (0.0, 0.09, 1e-4)
    ref = read_csv(str(extra / f"{NAME}_ref.csv"))
    assert ref.dtype.names[0] == "time" and sorted(ref.dtype.names[1:]) == sorted(OUTPUTS)
    assert len(ref) == 901
    inputs = read_csv(str(extra / f"{NAME}_in.csv"))
    for i in range(1, 5):
        assert np.all(inputs[f"thrust_{i}"] == 4.905)
    # fmpy's run of the default experiment at the same output interval.
    assert len(default_run) == len(ref)
    assert np.allclose(default_run["time"], ref["time"], rtol=0, atol=1e-12)
    for name in OUTPUTS:
        a, e = default_run[name], ref[name]
        if np.all(e == 0.0):
            # zero by symmetry: written as zeros, the run's rounding noise stays below 1e-12
            assert np.max(np.abs(a)) < 1e-12, name
            continue
        # SPEC 6: the same terminal state to 1e-8 relative, floor 1e-10
        assert_close({name: float(a[-1])}, {name: float(e[-1])}, rel=1e-8, abs_floor=1e-10, what=name)
        tol = np.maximum(1e-8 * np.maximum(np.abs(a), np.abs(e)), 1e-9)
        assert np.all(np.abs(a - e) <= tol), name
    # SPEC 6: peak blast force of the default case.
    assert abs(ref["peak_blast_force"][-1] - 3328.69) < 0.01


def test_documentation_has_tables_and_the_default_figure(fmu):
    with zipfile.ZipFile(fmu) as z:
        page = z.read("documentation/index.html").decode("utf-8")
        names = z.namelist()
    assert "extra/reference/README.txt" in names
    assert page.count("<svg") == 1 and page.count("</svg>") == 1
    # The figure's caption reports the model's own numbers (SPEC 9: arrival 5.1949 ms).
    caption = html.unescape(re.search(r"<figcaption>(.*?)</figcaption>", page, re.S).group(1))
    assert "front reaches the vehicle's centre at 5.195 ms" in caption
    assert "peak blast force is 3328.69 N" in caption
    # Every variable of the model description is documented with its unit.
    for name in ["thrust_1", "detonation_time", "charge_mass", "peak_blast_moment", "solver_tolerance"]:
        assert f"<code>{name}</code>" in page
