"""The result table (docs/sweeps.md, "The result table"): part files, Parquet, CSV, JSON.

Column order: ``case``, the parameter columns (grid axes and random draws, zip members
one each, canonical names), ``status``, ``message``, the outputs, then (closed loop) the
controller's extra columns. Types: ``case`` int64; the parameter columns hold the values
as the file gives them, like the Rust engine's CSV: Real parameters float64, Booleans
bool, enumerations their item names (strings; float64 when the file gives numbers);
outputs and extra columns float64; ``status`` and ``message`` strings.
"""

from __future__ import annotations

import glob
import json
import math
import os
import re

import pyarrow as pa
import pyarrow.parquet as pq

__all__ = ["part_table", "write_part", "read_parts", "final_table", "write_csv", "write_json", "csv_text"]



def _column(values: list) -> pa.Array:
    """A parameter column: the values as the file gives them (docs/sweeps.md leaves the
    cells to the engines; these are the Rust engine's): numbers float64 (an integer
    variable int64), Booleans bool, enumeration item names strings."""
    if all(isinstance(v, bool) for v in values):
        return pa.array(values, pa.bool_())
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return pa.array(values, pa.int64())
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return pa.array([float(v) for v in values], pa.float64())
    return pa.array([v if isinstance(v, str) else _cell(v) for v in values], pa.string())


def part_table(rows: list, outputs: list, extra_columns: list) -> pa.Table:
    """Rows (:mod:`quadblast_sweep.run`) as an Arrow table: case, status, message, outputs, extra."""
    cols = {
        "case": pa.array([r["case"] for r in rows], pa.int64()),
        "status": pa.array([r["status"] for r in rows], pa.string()),
        "message": pa.array([r["message"] for r in rows], pa.string()),
    }
    for i, name in enumerate(outputs):
        cols[name] = pa.array([float(r["outputs"][i]) for r in rows], pa.float64())
    for name in extra_columns:
        cols[name] = pa.array([float(r["extra"].get(name, math.nan)) for r in rows], pa.float64())
    return pa.table(cols)


def write_part(parts_dir: str, rows: list, outputs: list, extra_columns: list) -> str:
    """Writes one part file atomically (temporary name, then rename)."""
    first = min(r["case"] for r in rows)
    path = os.path.join(parts_dir, f"part-{first:09d}.parquet")
    tmp = path + f".tmp{os.getpid()}"
    pq.write_table(part_table(rows, outputs, extra_columns), tmp)
    os.replace(tmp, path)
    return path


def read_parts(parts_dir: str):
    """(list of part tables, set of finished case indices). Unreadable parts (a crash while
    writing cannot leave one, but a full disk might) are removed and their cases rerun."""
    tables, done = [], set()
    for tmp in glob.glob(os.path.join(parts_dir, "*.tmp*")):
        os.remove(tmp)
    for path in sorted(glob.glob(os.path.join(parts_dir, "part-*.parquet"))):
        try:
            t = pq.read_table(path)
        except Exception:
            os.remove(path)
            continue
        cases = t.column("case").to_pylist()
        if done.intersection(cases):  # cannot happen: parts never overlap
            os.remove(path)
            continue
        done.update(cases)
        tables.append(t)
    return tables, done


def final_table(bound, cases: list, parts: list, extra_columns: list) -> pa.Table:
    """The table of the whole sweep, sorted by case, from the part tables and the cases."""
    outputs = list(bound.outputs)
    names = ["case", "status", "message"] + outputs + list(extra_columns)
    norm = []
    for t in parts:
        cols = []
        for n in names:
            if n in t.column_names:
                cols.append(t.column(n))
            else:  # a part written before an extra column first appeared: NaN
                cols.append(pa.array([math.nan] * t.num_rows, pa.float64()))
        norm.append(pa.table(cols, names=names))
    t = pa.concat_tables(norm) if norm else pa.table({n: pa.array([], pa.float64()) for n in names})
    t = t.sort_by("case")
    got = t.column("case").to_pylist()
    if got != list(range(len(cases))):
        missing = sorted(set(range(len(cases))) - set(got))
        raise RuntimeError(f"the parts do not hold every case exactly once (missing: {missing[:10]}...)")
    out = {"case": t.column("case")}
    for c in bound.columns:
        out[c] = _column([case["columns"][c] for case in cases])
    for n in names[1:]:
        out[n] = t.column(n)
    return pa.table(out)


def _cell(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "NaN" if math.isnan(v) else repr(v)
    return str(v)


def csv_text(table: pa.Table) -> str:
    """CSV: header of column names; floats as Python repr (the shortest decimal that reads
    back to the same double; inf, -inf) and NaN as ``NaN`` (the Rust engine's spelling),
    Booleans true/false, text quoted when it holds a comma, a quote or a line break."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(table.column_names)
    cols = [table.column(i).to_pylist() for i in range(table.num_columns)]
    for row in zip(*cols):
        w.writerow([_cell(v) for v in row])
    return buf.getvalue()


def write_csv(table: pa.Table, path: str):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(csv_text(table))
    os.replace(tmp, path)


def write_parquet(table: pa.Table, path: str):
    tmp = path + ".tmp"
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def dumps(doc) -> str:
    """JSON with indent 2, lists of scalars kept on one line."""
    text = json.dumps(doc, indent=2)
    return re.sub(r"\[[^\[\]{}]*\]", lambda m: re.sub(r"\s*\n\s*", " ", m.group(0)).replace("[ ", "[").replace(" ]", "]"), text)


def write_json(doc: dict, path: str):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(dumps(doc) + "\n")
    os.replace(tmp, path)
