"""The figures of random sweeps: distributions of the chosen outputs, and scatter plots against
each drawn parameter."""

import math

import numpy as np
import matplotlib
from matplotlib.cm import ScalarMappable
from matplotlib.lines import Line2D
from matplotlib import ticker

from .layout import add_legend, continuous_norm, finish, kind_reference, level_colours, new_figure, set_title, t_text
from .quantities import IMPULSE, LOADS, NOISE, STATES, _fmt, _sym, _with_unit, axis_title, quantity_label


def chosen_quantities(sweep):
    """The derived quantities of the chosen outputs (the twelve states and three loads
    when every output was recorded), at most 15."""
    outs = set(sweep.outputs)
    keys = []
    for key, _t, _u, src, _k in STATES:
        if src in outs and key in sweep.data:
            keys.append(key)
    for key, _t, _u in LOADS:
        srcs = IMPULSE if key == "impulse" else [key]
        if any(s in outs for s in srcs) and key in sweep.data:
            keys.append(key)
    return keys[:15]


def quantity_meta(key):
    for k, title, unit, _s, kind in STATES:
        if k == key:
            return title, unit, kind
    for k, title, unit in LOADS:
        if k == key:
            return title, unit, "loads"
    return key, "", None


def random_text(f):
    """'W ~ lognormal(median 10 kg, σ 0.5) ≤ 60 kg' from the draw's definition."""
    spec = f.spec or {}
    col = f.columns[0]
    names = {"sigma": "σ", "std": "σ", "mean": "mean", "median": "median", "low": "", "high": ""}
    for dist, args in spec.items():
        if dist in ("min", "max") or not isinstance(args, dict):
            continue
        inner = []
        for k, v in args.items():
            val = _fmt(float(v)) if k == "sigma" else _with_unit(float(v), col)
            inner.append(f"{names.get(k, k)} {val}".strip())
        bounds = ""
        if "min" in spec:
            bounds += f" ≥ {_with_unit(float(spec['min']), col)}"
        if "max" in spec:
            bounds += f" ≤ {_with_unit(float(spec['max']), col)}"
        return f"{_sym(col)} ~ {dist}({', '.join(inner)}){bounds}"
    return f"{_sym(col)} drawn"


def colour_factor(sweep):
    disc = [f for f in sweep.factors if f.discrete]
    if disc:
        disc.sort(key=lambda f: (f.numeric, f.n))
        return disc[0]
    return sweep.factors[0] if sweep.factors else None


def _panel_grid(n):
    ncol = 3 if n > 4 else n
    return math.ceil(n / ncol), ncol


def _log_worthy(v):
    v = v[np.isfinite(v)]
    return v.size > 0 and v.min() > 0 and v.max() / v.min() > 30


def noise_split(sweep, key, cf):
    """(reference size, levels of cf whose values are all rounding noise, all noise?).
    The reference is the largest value of the same kind (a load: the load itself)."""
    _t, _u, kind = quantity_meta(key)
    v = sweep.data[key]
    refs = kind_reference(sweep)
    ref = refs.get(kind) if kind in refs else (float(np.nanmax(np.abs(v))) if np.any(np.isfinite(v)) else 0.0)
    small = ~(np.abs(v) >= NOISE * ref)  # NaN counts as small
    if ref == 0 or small.all():
        return ref, set(), True
    levels = set()
    if cf is not None and cf.discrete:
        for i in range(cf.n):
            m = cf.index == i
            if m.any() and small[m].all():
                levels.add(i)
    return ref, levels, False


def _zero_note(cf, levels):
    if not levels:
        return ""
    names = ", ".join(cf.number(i) if not cf.numeric else cf.short_label(i) for i in sorted(levels))
    return f"\n(zero for {cf.symbol} {names})"


def figure_distributions(sweep, keys, cf, note=""):
    nrow, ncol = _panel_grid(len(keys))
    fig = new_figure(4.3 * ncol + 0.6, 2.9 * nrow + 2.2)
    axes = fig.subplots(nrow, ncol, squeeze=False)
    colours = level_colours(cf) if cf is not None and cf.discrete else None
    for ax in axes.flat[len(keys):]:
        ax.set_visible(False)
    for ax, key in zip(axes.flat, keys):
        title, unit, kind = quantity_meta(key)
        v = sweep.data[key]
        ax.set_xlabel(quantity_label(key, unit))
        ax.grid(alpha=0.3)
        ref, zero_levels, all_noise = noise_split(sweep, key, cf)
        if all_noise:
            ax.set_title(f"{title}: zero up to rounding", fontsize=10)
            ax.set_xticks([])
            ax.set_yticks([])
            continue
        keep = np.isfinite(v)
        if kind == "loads":  # a load below 1e-9 of its largest is zero (by symmetry)
            keep &= np.abs(v) >= NOISE * ref
        log = _log_worthy(v[keep])
        title_note = _zero_note(cf, zero_levels) if (log and colours is not None) else ""
        ax.set_title(title + title_note, fontsize=10)
        if log:
            ax.set_xscale("log")
            ax.xaxis.set_major_locator(ticker.LogLocator())
        else:
            ax.xaxis.set_major_locator(ticker.MaxNLocator(nbins="auto"))
        if colours is None:
            w = v[keep]
            bins = (np.geomspace(w.min(), w.max(), 40) if log
                    else min(50, max(10, int(np.sqrt(w.size)))))
            ax.hist(w, bins=bins, color="C0", alpha=0.85)
            ax.set_ylabel("cases")
        else:
            for i in range(cf.n):
                if log and i in zero_levels:
                    continue
                w = v[(cf.index == i) & keep]
                if w.size:
                    ax.ecdf(w, color=colours[i], lw=1.3)
            ax.set_ylabel("fraction ≤ value")
            ax.set_ylim(0, 1.02)
    if colours is not None:
        handles = [Line2D([], [], color=colours[i], lw=2) for i in range(cf.n)]
        add_legend(fig, handles, [cf.long_label(i) for i in range(cf.n)], cf.legend_title)
    draws = "; ".join(random_text(f) for f in sweep.random)
    how = "histograms" if colours is None else f"one ECDF per {cf.symbol}"
    head = f"{sweep.name}: distributions {t_text(sweep)} over the random draws ({how}); {draws}{note}"
    set_title(fig, head, sweep)
    return finish(fig)


def running_median(x, y, edges):
    """Median of y in the bins of x (bins with fewer than 5 points left out)."""
    xs, ys = [], []
    idx = np.digitize(x, edges[1:-1])
    for b in range(len(edges) - 1):
        m = (idx == b) & np.isfinite(y)
        if m.sum() >= 5:
            xs.append(np.median(x[m]))
            ys.append(np.median(y[m]))
    return np.array(xs), np.array(ys)


def figure_scatter(sweep, keys, pf, cf, note=""):
    from matplotlib import patheffects

    nrow, ncol = _panel_grid(len(keys))
    fig = new_figure(4.3 * ncol + 0.6, 2.9 * nrow + 2.2)
    axes = fig.subplots(nrow, ncol, squeeze=False)
    x = np.asarray(sweep.data[pf.columns[0]], dtype=float)
    n = len(x)
    discrete = cf is not None and cf.discrete
    if discrete:
        colours = level_colours(cf)
        c = np.array([colours[i] for i in cf.index]) if n else None
    elif cf is not None:
        cnorm = continuous_norm(cf.values())
        c = matplotlib.colormaps["viridis"](cnorm(cf.values()[cf.index]))
    else:
        c = "C0"
    # a random order so that no level hides under the others
    order = np.random.default_rng(0).permutation(n)
    size = 9 if n <= 300 else 4 if n <= 3000 else 2
    logx = (pf.spec or {}).get("lognormal") is not None and _log_worthy(x)
    edges = np.unique(np.quantile(x[np.isfinite(x)], np.linspace(0, 1, 13))) if n else np.array([0, 1])
    outline = [patheffects.withStroke(linewidth=3.2, foreground="white")]
    for ax in axes.flat[len(keys):]:
        ax.set_visible(False)
    for ax, key in zip(axes.flat, keys):
        title, unit, kind = quantity_meta(key)
        v = sweep.data[key]
        ax.set_ylabel(quantity_label(key, unit))
        ax.grid(alpha=0.3)
        ref, zero_levels, all_noise = noise_split(sweep, key, cf)
        keep = np.isfinite(v)
        if kind == "loads":
            keep &= np.abs(v) >= NOISE * ref
        log = not all_noise and _log_worthy(v[keep])
        shown = keep if log else np.isfinite(v)
        o = order[shown[order]]
        cc = c[o] if isinstance(c, np.ndarray) else c
        ax.scatter(x[o], v[o], s=size, c=cc, alpha=0.45, linewidths=0, rasterized=True)
        # running medians, one per level: the trend through the cloud
        groups = [(None, shown)] if not discrete else [(i, shown & (cf.index == i)) for i in range(cf.n)]
        for i, m in groups:
            if i in zero_levels and log:
                continue
            mx, my = running_median(x[m], v[m], edges)
            if mx.size > 1:
                ax.plot(mx, my, color="0.1" if i is None else colours[i], lw=1.6, path_effects=outline)
        if all_noise:
            ax.set_title(f"{title}: zero up to rounding", fontsize=10)
            ax.set_ylim(-1, 1)
        else:
            ax.set_title(title + (_zero_note(cf, zero_levels) if log else ""), fontsize=10)
            if log:
                ax.set_yscale("log")
    for ax in axes.flat[:len(keys)]:
        if logx:
            ax.set_xscale("log")
    # x labels on the lowest visible panel of each column
    for col in range(ncol):
        rows = [r for r in range(nrow) if r * ncol + col < len(keys)]
        for r in rows[:-1]:
            axes[r, col].tick_params(labelbottom=False)
        if rows:
            axes[rows[-1], col].set_xlabel(axis_title(pf.columns[0]))
    if discrete:
        handles = [Line2D([], [], color=colours[i], marker="o", ms=5, lw=1.6) for i in range(cf.n)]
        add_legend(fig, handles, [cf.long_label(i) for i in range(cf.n)], cf.legend_title)
    elif cf is not None:
        fig.colorbar(ScalarMappable(norm=cnorm, cmap="viridis"), ax=list(axes.flat), label=cf.title,
                     shrink=0.6)
    how = "" if cf is None else f", coloured by {cf.symbol}"
    head = (f"{sweep.name}: terminal state and peak loads {t_text(sweep)} against the drawn "
            f"{_sym(pf.columns[0])}{how} (lines: running medians); {random_text(pf)}")
    others = [f for f in sweep.random if f is not pf]
    if others:
        head += "; also drawn: " + "; ".join(random_text(f) for f in others)
    set_title(fig, head + note, sweep)
    return finish(fig)


def random_figures(sweep):
    cf = colour_factor(sweep)
    keys, zero = [], []
    for key in chosen_quantities(sweep):
        # a quantity that is rounding noise in every case gets no panel, only a mention
        (zero if noise_split(sweep, key, cf)[2] else keys).append(key)
    if not keys:
        return []
    note = ""
    if zero:
        note = "; zero up to rounding in every case (no panel): " + ", ".join(
            quantity_label(k, "").strip() for k in zero)
    pooled = [f for f in sweep.factors if f is not cf]
    if pooled:  # grid factors that do not colour: their levels are pooled
        note = f"; pooled over {', '.join(f.symbol for f in pooled)}" + note
    out = [("distributions", lambda: figure_distributions(sweep, keys, cf, note))]
    for pf in sweep.random:
        out.append((f"scatter_{pf.name}", lambda p=pf: figure_scatter(sweep, keys, p, cf, note)))
    return out
