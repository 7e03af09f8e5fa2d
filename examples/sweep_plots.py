"""Figures of a `cargo xtask sweep` grid in the manner of the paper's Figures 11, 12 and 14.

usage: python examples/sweep_plots.py --out DIR GRID.csv [GRID.csv ...]

For each CSV (written by `cargo xtask sweep`, one row per case):
- <name>_terminal_vs_d0.png (Figure 11): the twelve terminal states (displacement
  from the start, velocity, Euler angles, body rates) against d0, one line per
  angle case (theta_B, phi_B) - when the grid has more than one d0;
- <name>_peak_loads.png (Figure 12): peak blast force, peak blast moment and the
  magnitude of the blast impulse as heatmaps over (d0, angle case) - likewise;
- <name>_drag_density.png (Figure 14): the twelve terminal states over the C_D x rho
  grid - when the grid has more than one C_D and more than one rho.
"""

import argparse
import math
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

STATES = [
    ("dx", "x displacement", "m", 1.0),
    ("dy", "y displacement", "m", 1.0),
    ("dz", "z displacement", "m", 1.0),
    ("vx", "velocity vx", "m/s", 1.0),
    ("vy", "velocity vy", "m/s", 1.0),
    ("vz", "velocity vz", "m/s", 1.0),
    ("roll", "roll", "deg", 180 / math.pi),
    ("pitch", "pitch", "deg", 180 / math.pi),
    ("yaw", "yaw", "deg", 180 / math.pi),
    ("p", "roll rate p", "deg/s", 180 / math.pi),
    ("q", "pitch rate q", "deg/s", 180 / math.pi),
    ("r", "yaw rate r", "deg/s", 180 / math.pi),
]

PAPER_CASES = {(90 - 30 * k, 150 - 30 * k): k + 1 for k in range(6)}


def read(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    data = np.atleast_1d(data)
    cols = {n: np.asarray(data[n], dtype=float) for n in data.dtype.names}
    th, ph = np.radians(cols["theta_B"]), np.radians(cols["phi_B"])
    d0 = cols["d0"]
    start = (d0 * np.sin(ph) * np.cos(th), d0 * np.sin(ph) * np.sin(th), d0 * np.cos(ph))
    for k, axis in enumerate("xyz"):
        cols["d" + axis] = cols[axis] - start[k]
    return cols


def case_label(theta, phi):
    k = PAPER_CASES.get((round(theta, 9), round(phi, 9)))
    angles = f"θ_B = {theta:g}°, φ_B = {phi:g}°"
    return f"case {k}: {angles}" if k else angles


def groups(cols):
    """Distinct (theta_B, phi_B, W, C_D, rho) combinations in file order."""
    keys = list(zip(cols["theta_B"], cols["phi_B"], cols["W"], cols["C_D"], cols["rho"]))
    seen = []
    for k in keys:
        if k not in seen:
            seen.append(k)
    return keys, seen


def fixed_text(cols, names):
    parts = []
    units = {"W": "kg", "C_D": "", "rho": "kg/m³", "d0": "m"}
    for n in names:
        vals = np.unique(cols[n])
        if len(vals) == 1:
            parts.append(f"{n} = {vals[0]:g} {units.get(n, '')}".strip())
    return ", ".join(parts)


def figure_11(cols, name, out):
    keys, combos = groups(cols)
    vary = [n for n, i in (("W", 2), ("C_D", 3), ("rho", 4)) if len({c[i] for c in combos}) > 1]
    fig, axes = plt.subplots(4, 3, figsize=(13, 12), sharex=True)
    for ci, combo in enumerate(combos):
        sel = np.array([k == combo for k in keys])
        order = np.argsort(cols["d0"][sel])
        label = case_label(combo[0], combo[1])
        for n in vary:
            label += f", {n} = {combo[('W', 'C_D', 'rho').index(n) + 2]:g}"
        for ax, (key, title, unit, scale) in zip(axes.flat, STATES):
            ax.plot(cols["d0"][sel][order], cols[key][sel][order] * scale, "o-", ms=3, lw=1.2,
                    label=label, color=plt.cm.viridis(ci / max(1, len(combos) - 1)))
    for ax, (key, title, unit, scale) in zip(axes.flat, STATES):
        ax.set_title(title)
        ax.set_ylabel(f"{key} [{unit}]")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("stand-off d0 [m]")
    t_end = "90 ms" if True else ""
    fig.suptitle(f"Terminal state at t = {t_end} against stand-off d0, one line per angle case "
                 f"({fixed_text(cols, ['W', 'C_D', 'rho'])})\nQuadBlast FMU through the Rust importer "
                 f"(cf. the paper's Figure 11)", fontsize=12)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(3, len(labels)), fontsize=9, frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    path = os.path.join(out, f"{name}_terminal_vs_d0.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def short(v):
    """Three significant digits without exponents where that reads better."""
    a = abs(v)
    if a >= 100:
        return f"{v:.0f}"
    if a >= 1e-3:
        return f"{v:.3g}"
    return f"{v:.1e}".replace("e-0", "e-")


def figure_12(cols, name, out):
    keys, combos = groups(cols)
    d0s = np.unique(cols["d0"])
    fig, axes = plt.subplots(1, 3, figsize=(17, 5.5))
    quantities = [("peak_blast_force", "peak blast force", "N"),
                  ("peak_blast_moment", "peak blast moment", "N·m"),
                  ("blast_impulse", "blast impulse magnitude |J| at 90 ms", "N·s")]
    vary = [(n, i) for n, i in (("W", 2), ("C_D", 3), ("rho", 4)) if len({c[i] for c in combos}) > 1]
    ylabels = []
    for combo in combos:
        k = PAPER_CASES.get((round(combo[0], 9), round(combo[1], 9)))
        text = f"{k}: ({combo[0]:g}°, {combo[1]:g}°)" if k else f"({combo[0]:g}°, {combo[1]:g}°)"
        for n, i in vary:
            text += f", {n} = {combo[i]:g}"
        ylabels.append(text)
    for ax, (key, title, unit) in zip(axes, quantities):
        grid = np.full((len(combos), len(d0s)), np.nan)
        for i, k in enumerate(keys):
            grid[combos.index(k), np.searchsorted(d0s, cols["d0"][i])] = cols[key][i]
        # Values below 1e-9 of the largest are zero by symmetry (case 6 lies on the
        # vehicle's axis: no blast moment); they are shown grey and labelled 0.
        big = np.nanmax(np.abs(grid))
        zero = np.abs(grid) < 1e-9 * big
        shown = np.where(zero, np.nan, grid)
        positive = shown[np.isfinite(shown) & (shown > 0)]
        norm = LogNorm(vmin=positive.min(), vmax=positive.max()) if positive.size else None
        cmap = plt.get_cmap("magma").copy()
        cmap.set_bad("#cccccc")
        im = ax.imshow(shown, aspect="auto", origin="upper", cmap=cmap, norm=norm)
        for (r, c), v in np.ndenumerate(grid):
            if np.isfinite(v):
                frac = norm(v) if (norm and not zero[r, c]) else 0.9
                ax.text(c, r, "0" if zero[r, c] else short(v), ha="center", va="center", fontsize=7.5,
                        color="white" if frac < 0.6 else "black")
        ax.set_xticks(range(len(d0s)), [f"{d:g}" for d in d0s])
        ax.set_yticks(range(len(combos)), ylabels)
        ax.set_xlabel("stand-off d0 [m]")
        ax.set_ylabel("case: (θ_B, φ_B)" + "".join(f", {n}" for n, _ in vary))
        ax.set_title(f"{title} [{unit}]")
        fig.colorbar(im, ax=ax, label=f"{key} [{unit}] (log scale)")
    fig.suptitle(f"Peak blast loads over (d0, angle case), {fixed_text(cols, ['W', 'C_D', 'rho'])} "
                 "(cf. the paper's Figure 12)")
    fig.tight_layout()
    path = os.path.join(out, f"{name}_peak_loads.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def reference_scale(key, cols, scale):
    """The size of the largest state of the same kind (position, velocity, angle, rate)."""
    kinds = [["dx", "dy", "dz"], ["vx", "vy", "vz"], ["roll", "pitch", "yaw"], ["p", "q", "r"]]
    for kind in kinds:
        if key in kind:
            return max(np.nanmax(np.abs(cols[k])) for k in kind) * scale
    return 1.0


def figure_14(cols, name, out):
    cds, rhos = np.unique(cols["C_D"]), np.unique(cols["rho"])
    fig, axes = plt.subplots(4, 3, figsize=(13, 13))
    for ax, (key, title, unit, scale) in zip(axes.flat, STATES):
        grid = np.full((len(rhos), len(cds)), np.nan)
        for i in range(len(cols["d0"])):
            grid[np.searchsorted(rhos, cols["rho"][i]), np.searchsorted(cds, cols["C_D"][i])] = cols[key][i] * scale
        half_c = (cds[1] - cds[0]) / 2 if len(cds) > 1 else 0.5
        half_r = (rhos[1] - rhos[0]) / 2 if len(rhos) > 1 else 0.5
        extent = (cds[0] - half_c, cds[-1] + half_c, rhos[0] - half_r, rhos[-1] + half_r)
        peak = np.nanmax(np.abs(grid))
        if peak < 1e-9 * reference_scale(key, cols, scale):
            # Zero by symmetry (the ray lies in the body's y-z plane): only rounding
            # noise is left, so say so instead of colouring it.
            ax.imshow(np.zeros_like(grid), origin="lower", aspect="auto", cmap="Greys", vmin=0, vmax=4,
                      extent=extent)
            ax.text(0.5, 0.5, f"zero by symmetry\n(|{key}| < {peak:.0e} {unit})", transform=ax.transAxes,
                    ha="center", va="center", fontsize=10)
        else:
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", extent=extent)
            fig.colorbar(im, ax=ax, label=f"{key} [{unit}]")
        ax.set_title(title)
        ax.set_xlabel("drag coefficient C_D (body and motors)")
        ax.set_ylabel("air density ρ [kg/m³]")
    fig.suptitle(f"Terminal state at 90 ms over C_D × ρ ({fixed_text(cols, ['d0', 'W'])}, "
                 f"{case_label(cols['theta_B'][0], cols['phi_B'][0])}; cf. the paper's Figure 14)", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    path = os.path.join(out, f"{name}_drag_density.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("csv", nargs="+")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for path in args.csv:
        cols = read(path)
        name = os.path.splitext(os.path.basename(path))[0]
        made = []
        if len(np.unique(cols["d0"])) > 1:
            made += [figure_11(cols, name, args.out), figure_12(cols, name, args.out)]
        if len(np.unique(cols["C_D"])) > 1 and len(np.unique(cols["rho"])) > 1:
            made.append(figure_14(cols, name, args.out))
        if not made:
            print(f"{path}: one d0 and no C_D x rho grid: nothing to plot")
        for m in made:
            print(f"wrote {m}")


if __name__ == "__main__":
    main()
