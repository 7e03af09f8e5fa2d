"""Figures of a sweep's result table (docs/sweeps.md), shaped by the sweep.

usage: python examples/sweep_plots.py --out DIR TABLE.csv [TABLE.csv ...]

TABLE is a result table of `cargo xtask sweep` or `quadblast-sweep` (CSV; also
Parquet when pyarrow is importable): one row per case, columns `case`, the swept
parameters, `status`, `message`, the outputs. Beside it, `<stem>.json` describes
the sweep (its grid axes, random draws, constants and outputs). Without that file
the description is inferred: the columns before `status` other than `case` are
the parameters; columns whose values go together one to one (theta_B and phi_B of
a zip) form one factor; a factor with at most 8 distinct values is discrete, else
continuous; a table that is not the full product of its factors' values has its
continuous numeric columns taken as random draws.

The figures follow the sweep's shape (a discrete factor: at most 8 levels, each a
legend entry or a panel; a continuous one: an x axis or a colour scale):

- grid sweeps, with x the stand-off d0 (else the numeric axis with most values,
  else the first factor as categories):
  - <name>_states_vs_<x>.png: the twelve terminal states (displacement from the
    start, velocities, Euler angles in degrees, body rates in deg/s) against x,
    one line per level of one other factor (the paper's Figure 11: one line per
    direction case), or lines coloured through a colour bar when that factor is
    continuous;
  - with two other factors, one figure per kind of state instead,
    <name>_states_vs_<x>_{position,velocity,attitude,rates}.png: small multiples,
    one column per level of a discrete factor (the direction cases), one row per
    component, one line per level of the other factor;
  - <name>_peak_loads.png: peak blast force, peak blast moment and the blast
    impulse magnitude |J| (from blast_impulse_x/y/z) as heat maps over (x, another
    factor) (the paper's Figure 12), one row of panels per level of a third
    factor; numbers in the cells only where every number fits its cell, else the
    colour bar alone; with x the only factor, lines against x;
  - <name>_states_<a>_x_<b>.png: the twelve states as heat maps when the grid is
    exactly two numeric axes (the paper's Figure 14, C_D x rho);
  - factors beyond those become separate files (`..._<factor><level>.png`, at
    most 6 per kind, evenly spread over the level combinations; the title says
    which);
- random sweeps (a description with `random`):
  - <name>_distributions.png: the chosen outputs' distributions (a histogram, or
    one ECDF per level of a grid factor);
  - <name>_scatter_<parameter>.png: each chosen output against each drawn
    parameter, coloured by a grid factor, with running medians.

A value below 1e-9 of the largest of its kind is zero (rounding noise, e.g. by
symmetry): a state that is zero everywhere is marked so; heat-map cells that are
zero are grey; a log scale leaves zeros out and says so; in random sweeps an
output zero in every case gets no panel, only a mention in the title.

Rows with status error are left out of the plots and counted in every figure's
title (with the first message). Legends sit below the axes, outside them (at most
8 entries). Constrained layout places everything; after a draw, tick labels that
touch are thinned, a title too wide is wrapped, a legend too wide gets fewer
columns, and cell numbers that do not fit are dropped, until nothing touches.
The PNG is the canvas of that last draw.

From Python: `plot_table(path, out_dir)` returns [(png path, Figure), ...] with the
figures still open for inspection (plain matplotlib Figures on an Agg canvas, no
pyplot state); `load(path)` gives the sweep as the figures see it.
"""

import argparse
import os
import sys

# The figures are made by the package sweep_figures beside this script: the table and its
# description (table), the names, units and settings (quantities), the figure helpers and the
# measuring pass (layout), the figures of grid sweeps (grid) and of random sweeps (draws).
HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

from sweep_figures.draws import random_figures  # noqa: E402
from sweep_figures.grid import grid_figures  # noqa: E402
from sweep_figures.layout import write_png  # noqa: E402
from sweep_figures.table import load  # noqa: E402

# The figures' other names, here as well, for code that imports this script.
from sweep_figures.quantities import *  # noqa: E402,F401,F403
from sweep_figures.table import *  # noqa: E402,F401,F403
from sweep_figures.layout import *  # noqa: E402,F401,F403
from sweep_figures.grid import *  # noqa: E402,F401,F403
from sweep_figures.draws import *  # noqa: E402,F401,F403


def plot_table(table_path, out_dir):
    """Draws the figures of one result table into out_dir; returns [(png path, Figure)]
    with the figures left open."""
    os.makedirs(out_dir, exist_ok=True)
    sweep = load(table_path)
    if sweep.n_cases == sweep.n_errors:
        return []
    plan = random_figures(sweep) if sweep.random else grid_figures(sweep)
    made = []
    for suffix, build in plan:
        fig = build()
        path = os.path.join(out_dir, f"{sweep.name}_{suffix}.png")
        write_png(fig, path)
        made.append((path, fig))
    return made


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for the PNG files")
    ap.add_argument("tables", nargs="+", metavar="TABLE", help="result table (.csv or .parquet)")
    args = ap.parse_args(argv)
    for path in args.tables:
        made = plot_table(path, args.out)
        if not made:
            print(f"{path}: nothing to plot (no grid axis with more than one value, no random draw, "
                  "or every case failed)")
        for p, _fig in made:
            print(f"wrote {p}")


if __name__ == "__main__":
    main()
