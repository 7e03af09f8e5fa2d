"""Reading a result table and its description: the sweep as the figures see it (:func:`load`)."""

import csv
import json
import math
import os
import re
from dataclasses import dataclass, field

import numpy as np

from .quantities import (
    DEFAULTS, DEG, DISCRETE_MAX, IMPULSE, LOADS, PAPER_CASES, STATES, _canon, _fmt, _sym, _with_unit, axis_title,
)


def _column(values):
    """A float array when every value reads as a number (empty: NaN), else strings."""
    out = np.empty(len(values), dtype=float)
    for i, v in enumerate(values):
        if v is None or (isinstance(v, str) and v.strip() == ""):
            out[i] = np.nan
            continue
        if isinstance(v, bool):
            out[i] = float(v)
            continue
        try:
            out[i] = float(v)
        except (TypeError, ValueError):
            return np.array(["" if x is None else str(x) for x in values], dtype=object)
    return out


def read_table(path):
    """{column: array} in the table's column order (floats, or strings for text)."""
    if path.endswith(".parquet"):
        try:
            import pyarrow.parquet as pq
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise SystemExit(f"{path}: reading Parquet needs pyarrow ({e}); give the CSV instead") from e
        data = pq.read_table(path).to_pydict()
        names = list(data)
        raw = data
    else:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise SystemExit(f"{path}: empty table")
        names, body = rows[0], rows[1:]
        raw = {n: [r[i] if i < len(r) else "" for r in body] for i, n in enumerate(names)}
    cols = {}
    for n in names:
        if n in ("status", "message"):
            cols[n] = np.array(["" if v is None else str(v) for v in raw[n]], dtype=object)
        else:
            cols[n] = _column(list(raw[n]))
    return names, cols


def read_description(path):
    stem = os.path.splitext(path)[0]
    j = stem + ".json"
    if os.path.isfile(j):
        with open(j, encoding="utf-8") as f:
            return json.load(f)
    return None


@dataclass
class Factor:
    """One grid axis (a zip is one factor) or one random draw."""

    name: str
    columns: list
    levels: list  # tuples of values, in the sweep's order
    index: np.ndarray = None  # level of each (kept) row
    random: bool = False
    spec: dict = None  # the random draw's definition

    @property
    def n(self):
        return len(self.levels)

    @property
    def numeric(self):
        return len(self.columns) == 1 and all(isinstance(v[0], (int, float)) for v in self.levels)

    @property
    def continuous(self):
        """Too many levels for legend entries or panels: a colour scale (over the level
        number when the values are not single numbers)."""
        return self.n > DISCRETE_MAX

    @property
    def discrete(self):
        return self.n <= DISCRETE_MAX

    @property
    def paper_directions(self):
        return self.columns == ["theta_B", "phi_B"] and all(
            (float(a), float(b)) in PAPER_CASES for a, b in self.levels)

    def values(self):
        if not self.numeric:
            return np.arange(1.0, self.n + 1)
        return np.array([float(v[0]) for v in self.levels])

    def uniform(self):
        v = self.values()
        if len(v) < 3:
            return True
        d = np.diff(v)
        return bool(np.all(d > 0) and np.allclose(d, d[0], rtol=1e-6))

    @property
    def title(self):
        if self.numeric:
            return axis_title(self.columns[0])
        if self.continuous:
            return f"{self.name}: level 1 to {self.n}"
        if self.columns == ["theta_B", "phi_B"]:
            return "direction case: (θ_B, φ_B)" if self.paper_directions else "direction (θ_B, φ_B)"
        return "(" + ", ".join(_sym(c) for c in self.columns) + ")"

    @property
    def legend_title(self):
        """Over legend entries that name their values in full."""
        return self.title if self.numeric else self.symbol

    @property
    def symbol(self):
        if self.numeric:
            return _sym(self.columns[0])
        if self.columns == ["theta_B", "phi_B"]:
            return "direction case" if self.paper_directions else "direction"
        return self.name

    def long_label(self, i):
        lv = self.levels[i]
        if self.columns == ["theta_B", "phi_B"]:
            angles = f"θ_B = {_fmt(lv[0])}°, φ_B = {_fmt(lv[1])}°"
            k = PAPER_CASES.get((float(lv[0]), float(lv[1])))
            return f"case {k}: {angles}" if k else angles
        return ", ".join(f"{_sym(c)} = {_with_unit(v, c)}" for c, v in zip(self.columns, lv))

    def number(self, i):
        """The level's number: the paper's case number for its directions, else 1, 2, ..."""
        if self.paper_directions:
            lv = self.levels[i]
            return str(PAPER_CASES[(float(lv[0]), float(lv[1]))])
        return str(i + 1)

    def short_label(self, i):
        lv = self.levels[i]
        if self.columns == ["theta_B", "phi_B"]:
            k = PAPER_CASES.get((float(lv[0]), float(lv[1])))
            pair = f"({_fmt(lv[0])}°, {_fmt(lv[1])}°)"
            return f"{k}: {pair}" if k else pair
        if len(lv) == 1:
            return _fmt(lv[0])
        return "(" + ", ".join(_fmt(v) for v in lv) + ")"

    def slug(self, i):
        lv = self.levels[i]
        if self.paper_directions:
            return f"case{PAPER_CASES[(float(lv[0]), float(lv[1]))]}"
        text = "-".join(_fmt(v) for v in lv)
        return f"{self.name}{re.sub(r'[^A-Za-z0-9.+-]', '', text)}"


def _distinct(rows):
    """Distinct tuples in order of first appearance, and the level of each row."""
    seen, index = {}, np.empty(len(rows), dtype=int)
    for i, r in enumerate(rows):
        index[i] = seen.setdefault(r, len(seen))
    return list(seen), index


def _rows_of(cols, columns, n):
    def val(c, i):
        v = cols[c][i]
        return float(v) if isinstance(v, (float, np.floating)) else v
    return [tuple(val(c, i) for c in columns) for i in range(n)]


@dataclass
class Sweep:
    name: str
    n_cases: int
    factors: list  # grid axes with more than one level
    random: list  # random draws
    constants: dict  # name -> value (constant parameters and one-level axes)
    outputs: list
    stop_time: float
    data: dict  # column -> array over the kept (ok) rows, plus the derived quantities
    n_errors: int
    error_messages: list = field(default_factory=list)
    inferred: bool = False

    def quantity(self, key):
        return self.data.get(key)


def _build_factors(names, cols, desc, n):
    """Grid factors and random draws from the description, or inferred."""
    params = names[names.index("case") + 1 if "case" in names else 0: names.index("status")]
    params = [p for p in params if p != "case"]
    constants = {}
    if desc is not None:
        factors, random = [], []
        for ax in desc.get("axes", []):
            columns = [c for c in ax.get("columns", [ax.get("name")]) if c in cols]
            if not columns:
                continue
            levels_desc = [tuple(v if isinstance(v, str) else float(v) for v in lv) for lv in ax.get("values", [])]
            rows = _rows_of(cols, columns, n)
            levels, index = _distinct(rows)
            if levels_desc and len(levels_desc[0]) == len(columns):
                # the description's order; values of the table not listed are appended
                pos = {lv: i for i, lv in enumerate(levels_desc)}
                order = list(levels_desc) + [lv for lv in levels if lv not in pos]
                pos = {lv: i for i, lv in enumerate(order)}
                index = np.array([pos[r] for r in rows], dtype=int)
                levels = order
            f = Factor(ax.get("name", "+".join(columns)), columns, levels, index)
            if f.n > 1:
                factors.append(f)
            else:
                for c, v in zip(columns, levels[0] if levels else ()):
                    constants[c] = v
        for name, spec in (desc.get("random") or {}).items():
            c = _canon(name)
            if c in cols and np.issubdtype(np.asarray(cols[c]).dtype, np.floating):
                rows = _rows_of(cols, [c], n)
                levels, index = _distinct(rows)
                random.append(Factor(c, [c], levels, index, random=True, spec=spec))
        for k, v in (desc.get("constants") or {}).items():
            constants[_canon(k)] = v
        return factors, random, constants, False

    # Inferred: group columns that go together one to one (a zip), then decide.
    groups = []
    for p in params:
        for g in groups:
            a = len(set(_rows_of(cols, g, n)))
            b = len(set(_rows_of(cols, [p], n)))
            if a <= DISCRETE_MAX and a == b == len(set(_rows_of(cols, g + [p], n))):
                g.append(p)
                break
        else:
            groups.append([p])
    factors = []
    for g in groups:
        levels, index = _distinct(_rows_of(cols, g, n))
        name = "direction" if g == ["theta_B", "phi_B"] else "+".join(g)
        if len(levels) > 1:
            factors.append(Factor(name, g, levels, index))
        else:
            for c, v in zip(g, levels[0]):
                constants[c] = v
    product = math.prod(f.n for f in factors) if factors else 1
    random = []
    if factors and product != n:
        random = [f for f in factors if f.continuous and f.numeric]
        for f in random:
            f.random = True
        factors = [f for f in factors if not f.random]
    return factors, random, constants, True


def _per_row(name, cols, constants, n):
    if name in cols and np.issubdtype(np.asarray(cols[name]).dtype, np.floating):
        return np.asarray(cols[name], dtype=float)
    v = constants.get(name, DEFAULTS.get(name))
    if isinstance(v, (int, float)):
        return np.full(n, float(v))
    return None


def _derive(cols, constants, n):
    """The twelve states (displacement from the start, angles in degrees) and the
    impulse magnitude, where their outputs are in the table."""
    out = {}
    start = [_per_row(f"initial_{a}", cols, constants, n) for a in "xyz"]
    if any(s is None or not ("initial_" + a in cols or "initial_" + a in constants)
           for s, a in zip(start, "xyz")):
        d0, th, ph = (_per_row(k, cols, constants, n) for k in ("d0", "theta_B", "phi_B"))
        th, ph = np.radians(th), np.radians(ph)
        blast = [_per_row(f"blast_{a}", cols, constants, n) for a in "xyz"]
        blast = [b if b is not None else np.zeros(n) for b in blast]
        start = [blast[0] + d0 * np.sin(ph) * np.cos(th), blast[1] + d0 * np.sin(ph) * np.sin(th),
                 blast[2] + d0 * np.cos(ph)]
    for key, _title, unit, src, _kind in STATES:
        if src not in cols:
            continue
        v = np.asarray(cols[src], dtype=float)
        if key in ("dx", "dy", "dz"):
            v = v - start["xyz".index(src)]
        elif unit.startswith("deg"):
            v = v * DEG
        out[key] = v
    for key, _t, _u in LOADS[:2]:
        if key in cols:
            out[key] = np.asarray(cols[key], dtype=float)
    if all(c in cols for c in IMPULSE):
        out["impulse"] = np.sqrt(sum(np.asarray(cols[c], dtype=float) ** 2 for c in IMPULSE))
    return out


def load(path):
    names, cols = read_table(path)
    desc = read_description(path)
    n = len(cols[names[0]]) if names else 0
    if "status" not in cols:
        raise SystemExit(f"{path}: no `status` column: not a sweep result table (docs/sweeps.md)")
    factors, random, constants, inferred = _build_factors(names, cols, desc, n)
    derived = _derive(cols, constants, n)
    ok = np.array([s == "ok" for s in cols["status"]])
    msgs = {}
    for s, m in zip(cols["status"], cols.get("message", [""] * n)):
        if s != "ok":
            msgs[m] = msgs.get(m, 0) + 1
    data = {k: np.asarray(v)[ok] for k, v in {**cols, **derived}.items()}
    kept = []
    for f in factors + random:
        f.index = f.index[ok]
        if not f.random:
            # levels whose every case failed are dropped (the title counts the errors)
            used = sorted(set(f.index.tolist()))
            if len(used) < f.n:
                remap = {old: new for new, old in enumerate(used)}
                f.levels = [f.levels[i] for i in used]
                f.index = np.array([remap[i] for i in f.index], dtype=int)
            if f.n == 1:
                for c, v in zip(f.columns, f.levels[0]):
                    constants[c] = v
                continue
        kept.append(f)
    factors = [f for f in kept if not f.random]
    first_out = names.index("message") + 1 if "message" in names else names.index("status") + 1
    outputs = (desc or {}).get("outputs") or names[first_out:]
    name = (desc or {}).get("name") or os.path.splitext(os.path.basename(path))[0]
    stop = (desc or {}).get("stop_time")
    return Sweep(name=name, n_cases=n, factors=factors, random=random, constants=constants,
                 outputs=list(outputs), stop_time=stop, data=data, n_errors=int(n - ok.sum()),
                 error_messages=sorted(msgs.items(), key=lambda kv: -kv[1]), inferred=inferred)
