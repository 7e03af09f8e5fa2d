"""Sweeps and closed-loop Monte Carlo studies of the QuadBlast FMU on Dask (docs/sweeps.md)."""

from .spec import SweepError, load, loads, parse  # noqa: F401
from .run import RunConfig, fmpy_grid, run_case, run_chunk, run_closed_loop, run_open_loop  # noqa: F401
from .fmu import FmuRef  # noqa: F401

__version__ = "0.1.0"


def run_sweep(*args, **kwargs):
    """:func:`quadblast_sweep.cluster.run_sweep` (imports Dask on first use)."""
    from .cluster import run_sweep as _run

    return _run(*args, **kwargs)
