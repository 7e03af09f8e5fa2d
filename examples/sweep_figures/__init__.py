"""The figures of a sweep's result table, for examples/sweep_plots.py (the script and its
documentation): table, quantities, layout, grid, draws."""
