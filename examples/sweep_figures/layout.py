"""Helpers for the figures: figure, titles, legends, colours, panels; and the measuring pass
(:func:`finish`) that thins tick labels and fits titles, legends and cell numbers."""

import math
import textwrap

import numpy as np
import matplotlib
import matplotlib.image
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import LogNorm, Normalize
from matplotlib.figure import Figure
from matplotlib import ticker

from .quantities import DISCRETE_MAX, DPI, MAX_SPLIT_FILES, NOISE, STATES, _sym, _with_unit


# ----------------------------------------------------------------------------
# Helpers for the figures
# ----------------------------------------------------------------------------


def new_figure(width, height):
    fig = Figure(figsize=(width, height), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    fig.get_layout_engine().set(h_pad=0.06, w_pad=0.06, hspace=0.04, wspace=0.04)
    return fig


def t_text(sweep):
    if sweep.stop_time is None:
        return "at the stop time"
    t = float(sweep.stop_time)
    return f"at t = {t * 1e3:g} ms" if t < 1 else f"at t = {t:g} s"


def notes(sweep, shown):
    """Constants, errors: the lines under a figure's title."""
    parts = []
    if sweep.constants:
        parts.append(", ".join(f"{_sym(k)} = {_with_unit(v, k)}" for k, v in sweep.constants.items()))
    parts.append("other parameters at the FMU's defaults")
    kept = sweep.n_cases - sweep.n_errors
    if sweep.n_errors:
        top = sweep.error_messages[0][0] if sweep.error_messages else ""
        top = top.split(": ", 1)[-1] if top else ""
        more = f"; first message: {top}" if top else ""
        lines = [f"{sweep.n_errors} of {sweep.n_cases} cases failed (status error) and are not "
                 f"plotted; {kept} shown{shown}{more}", "; ".join(parts)]
    else:
        lines = [f"{sweep.n_cases} cases, all ok{shown}; " + "; ".join(parts)]
    if sweep.inferred:
        lines.append("(no sweep description beside the table: its shape was inferred)")
    return lines


def set_title(fig, head, sweep, shown=""):
    lines = [head] + notes(sweep, shown)
    t = fig.suptitle("\n".join(lines), fontsize=11)
    # wrapped to about the figure's width beforehand (finish() measures and wraps
    # again if that was not enough), which saves a round of layout
    _rewrap(t, fig.get_figwidth() * fig.dpi - 8, None)


def _noise_only(values, reference):
    peak = np.nanmax(np.abs(values)) if np.any(np.isfinite(values)) else 0.0
    return reference > 0 and peak < NOISE * reference, peak


def kind_reference(sweep):
    ref = {}
    for key, _t, _u, _s, kind in STATES:
        v = sweep.quantity(key)
        if v is not None and v.size and np.any(np.isfinite(v)):
            ref[kind] = max(ref.get(kind, 0.0), float(np.nanmax(np.abs(v))))
    return ref


def mark_noise(ax, peak, unit):
    ax.set_ylim(-1, 1)
    ax.set_yticks([0])
    ax.text(0.5, 0.82, f"zero up to rounding (|max| = {peak:.0e} {unit})", transform=ax.transAxes,
            ha="center", va="center", fontsize=8, color="0.3")


def level_colours(f):
    if f.numeric:
        cmap = matplotlib.colormaps["viridis"]
        return [cmap(0.05 + 0.85 * i / max(1, f.n - 1)) for i in range(f.n)]
    cmap = matplotlib.colormaps["tab10"]
    return [cmap(i % 10) for i in range(f.n)]


def continuous_norm(v):
    v = np.asarray(v, dtype=float)
    v = v[np.isfinite(v)]
    lo, hi = (float(v.min()), float(v.max())) if v.size else (0.0, 1.0)
    if lo > 0 and hi / lo > 20:
        return LogNorm(lo, hi)
    return Normalize(lo, hi if hi > lo else lo + 1)


def add_legend(fig, handles, labels, title, ncol=None):
    """A figure legend below the axes (constrained layout makes room for it)."""
    handles, labels = handles[:DISCRETE_MAX], labels[:DISCRETE_MAX]
    if ncol is None:
        # as many columns as fit (an estimate; finish() measures), in balanced rows
        entry_px = (max(len(s) for s in labels) * 0.6 + 4.5) * 9 * fig.dpi / 72
        fit = max(1, int((fig.get_figwidth() * fig.dpi - 40) // entry_px))
        rows = math.ceil(len(labels) / min(fit, len(labels)))
        ncol = math.ceil(len(labels) / rows)
    leg = fig.legend(handles, labels, loc="outside lower center", ncols=ncol, title=title,
                     fontsize=9, title_fontsize=9, frameon=False)
    leg._quadblast_args = (handles, labels, title, ncol)
    return leg


def subsample_levels(n, k):
    if n <= k:
        return list(range(n))
    return sorted({int(round(i * (n - 1) / (k - 1))) for i in range(k)})


def split_combos(extras):
    """Level combinations of the factors that get separate files (capped)."""
    if not extras:
        return [()], ""
    combos = [()]
    for f in extras:
        combos = [c + (i,) for c in combos for i in range(f.n)]
    total = len(combos)
    if total > MAX_SPLIT_FILES:
        combos = [combos[i] for i in subsample_levels(total, MAX_SPLIT_FILES)]
    note = "" if total <= MAX_SPLIT_FILES else f" ({len(combos)} of {total} level combinations drawn)"
    return combos, note


def combo_mask(extras, combo, n):
    m = np.ones(n, dtype=bool)
    for f, i in zip(extras, combo):
        m &= f.index == i
    return m


def combo_text(extras, combo):
    return ", ".join(f.long_label(i) for f, i in zip(extras, combo))


def combo_slug(extras, combo):
    return "".join("_" + f.slug(i) for f, i in zip(extras, combo))


def hide_inner(axes, x=True, y=False):
    """Tick labels only on the outer panels of a grid of axes. (Axes are not shared:
    sharing makes constrained layout query every sibling's ticks for every axes.)"""
    nrow, ncol = axes.shape
    for (r, c), ax in np.ndenumerate(axes):
        if x and r < nrow - 1:
            ax.tick_params(labelbottom=False)
        if y and c > 0:
            ax.tick_params(labelleft=False)


def same_ylim(row):
    lims = [ax.get_ylim() for ax in row]
    lo, hi = min(a for a, _ in lims), max(b for _, b in lims)
    for ax in row:
        ax.set_ylim(lo, hi)


def categorical(axis, labels, positions=None):
    """Tick labels for categories at 0, 1, ... that the thinning pass can subsample."""
    positions = list(range(len(labels))) if positions is None else positions
    table = dict(zip(positions, labels))
    axis.set_major_locator(ticker.FixedLocator(positions))
    axis.set_major_formatter(ticker.FuncFormatter(lambda v, _pos: table.get(int(round(v)), "")))
    axis._quadblast_categories = positions


# ----------------------------------------------------------------------------
# Measuring: thin tick labels, fit titles and legends, drop annotations that do not fit
# ----------------------------------------------------------------------------


def drawn_ticklabels(axis):
    """The tick labels the axis draws: visible, non-empty, within the view interval."""
    lo, hi = axis.get_view_interval()
    tr = axis.get_transform()
    a, b = sorted(tr.transform([lo, hi]))
    tol = 1e-9 * max(abs(b - a), 1e-300)
    out = []
    for ticks, locs in ((axis.get_major_ticks(), axis.get_majorticklocs()),
                        (axis.get_minor_ticks(), axis.get_minorticklocs())):
        for tick, loc in zip(ticks, locs):
            if not tick.get_visible():
                continue
            with np.errstate(all="ignore"):
                t = tr.transform([loc])[0]
            if not (np.isfinite(t) and a - tol <= t <= b + tol):
                continue
            for lab in (tick.label1, tick.label2):
                if lab.get_visible() and lab.get_text():
                    out.append(lab)
    return out


def _overlap(b1, b2, pad=0.0):
    return (b1.x0 < b2.x1 + pad and b2.x0 < b1.x1 + pad and b1.y0 < b2.y1 + pad and b2.y0 < b1.y1 + pad)


def _any_overlap(boxes, pad):
    boxes = sorted(boxes, key=lambda b: b.x0)
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            if boxes[j].x0 > boxes[i].x1 + pad:
                break
            if _overlap(boxes[i], boxes[j], pad):
                return True
    return False


def _thin(axis):
    """Fewer ticks on this axis; False when it cannot get fewer."""
    loc = axis.get_major_locator()
    if getattr(axis, "_quadblast_categories", None) is not None:
        pos = axis._quadblast_categories
        if len(pos) <= 1:
            return False
        step = 2
        new = pos[::step]
        axis._quadblast_categories = new
        axis.set_major_locator(ticker.FixedLocator(new))
        return True
    if isinstance(loc, ticker.LogLocator):
        n = len(drawn_ticklabels(axis))
        if not isinstance(axis.get_minor_formatter(), ticker.NullFormatter):
            axis.set_minor_formatter(ticker.NullFormatter())
            return True
        cur = loc.numticks if isinstance(loc.numticks, int) else max(n, 3)
        if cur <= 2:
            return False
        loc.set_params(numticks=max(2, cur - 2))
        return True
    if isinstance(loc, ticker.MaxNLocator):
        n = max(len(axis.get_majorticklocs()) - 1, 1)
        cur = loc._nbins if loc._nbins != "auto" else n
        new = max(1, min(int(cur) - 1, n - 1))
        if new >= cur or cur <= 1:
            return False
        loc.set_params(nbins=new)
        return True
    if isinstance(loc, ticker.FixedLocator):
        locs = list(loc.locs)
        if len(locs) <= 2:
            return False
        axis.set_major_locator(ticker.FixedLocator(locs[::2]))
        return True
    axis.set_major_locator(ticker.MaxNLocator(nbins=4))
    return True


def _rewrap(text, fig_px, renderer):
    """Wraps a too-wide title, breaking at '; ' where it can."""
    lines = text.get_text().split("\n")
    longest = max(len(s) for s in lines)
    if renderer is None:  # an estimate: an average character is about 0.6 em wide
        width = longest * 0.6 * text.get_fontsize() * text.figure.dpi / 72
    else:
        width = text.get_window_extent(renderer).width
    if width <= fig_px:
        return False
    chars = max(20, int(longest * fig_px / width * 0.95))
    new = []
    for line in lines:
        cur = ""
        for part in line.split("; "):
            cand = f"{cur}; {part}" if cur else part
            if len(cand) <= chars:
                cur = cand
                continue
            if cur:
                new.append(cur + ";")
            wrapped = textwrap.wrap(part, chars) or [""]
            new += wrapped[:-1]
            cur = wrapped[-1]
        new.append(cur)
    text.set_text("\n".join(new))
    return True


def finish(fig, max_rounds=6):
    """Draw (constrained layout, then render), then thin ticks, wrap titles, narrow
    legends and drop cell numbers until nothing touches. The layout is then frozen:
    the canvas holds the final picture (write_png saves it without drawing again)."""
    changed = True
    for ax in fig.axes:
        # the spines lie on the axes' edges, their tick marks between them and the tick
        # labels, which the layout counts anyway; left out, constrained layout queries
        # each axis' ticks far less often (a third less time on an 18-panel figure)
        for spine in ax.spines.values():
            spine.set_in_layout(False)
    for _ in range(max_rounds):
        fig.canvas.draw()
        r = fig.canvas.get_renderer()
        changed = False
        fig_px = fig.bbox.width
        for ax in fig.axes:
            for axis in (ax.xaxis, ax.yaxis):
                labels = drawn_ticklabels(axis)
                boxes = [t.get_window_extent(r) for t in labels]
                # rotated or not, labels along one axis must leave a gap of 2 px
                if len(boxes) > 1 and _any_overlap(boxes, 2.0):
                    if (axis is ax.xaxis and getattr(axis, "_quadblast_categories", None)
                            and not getattr(axis, "_quadblast_rotated", False)):
                        # category names: first tilt them (all stay), then thin them
                        axis._quadblast_rotated = True
                        for t in axis.get_majorticklabels():
                            t.set_rotation(35)
                            t.set_horizontalalignment("right")
                            t.set_rotation_mode("anchor")
                        axis.set_tick_params(labelrotation=35)
                        changed = True
                    else:
                        changed |= _thin(axis)
            cells = getattr(ax, "_quadblast_cells", None)
            if cells:
                for txt, (x0, x1, y0, y1) in cells:
                    bb = txt.get_window_extent(r)
                    (px0, py0), (px1, py1) = ax.transData.transform([(x0, y0), (x1, y1)])
                    px0, px1 = sorted((px0, px1))
                    py0, py1 = sorted((py0, py1))
                    if bb.x0 < px0 + 1 or bb.x1 > px1 - 1 or bb.y0 < py0 + 1 or bb.y1 > py1 - 1:
                        for t, _ in cells:
                            t.remove()
                        ax._quadblast_cells = []
                        ax._quadblast_dropped = True
                        changed = True
                        break
        if fig._suptitle is not None:
            changed |= _rewrap(fig._suptitle, fig_px - 8, r)
        for leg in fig.legends:
            args = getattr(leg, "_quadblast_args", None)
            if args and leg.get_window_extent(r).width > fig_px - 8 and args[3] > 1:
                leg.remove()
                add_legend(fig, *args[:3], ncol=args[3] - 1)
                changed = True
        if getattr(fig, "_quadblast_heat", False) and any(
                getattr(ax, "_quadblast_dropped", False) for ax in fig.axes):
            # the numbers did not fit in some panel: none are shown (the colour bars tell)
            for ax in fig.axes:
                if getattr(ax, "_quadblast_cells", None):
                    for t, _ in ax._quadblast_cells:
                        t.remove()
                    ax._quadblast_cells = []
                    changed = True
        if not changed:
            break
    if changed:
        fig.canvas.draw()
    # The layout is final: keep it (a later draw or savefig reuses it rather than
    # running constrained layout again).
    fig.set_layout_engine("none")
    return fig


def write_png(fig, path):
    """The canvas as drawn by finish() (the figure's own pixels at DPI) to a PNG."""
    matplotlib.image.imsave(path, np.asarray(fig.canvas.buffer_rgba()), dpi=DPI,
                            metadata={"Software": f"matplotlib {matplotlib.__version__}, sweep_plots.py"})
