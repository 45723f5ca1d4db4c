#!/usr/bin/env python3
"""csv_check.py - is a study's CSV one tidy table?

    csv_check.py FILE [--rows N] [--min-rows N] [--has COL,...]
                      [--numeric COL,...] [--text COL,...]

A tidy table as issue 20 asks for it: Python's csv module reads it; the
first line is the only header (its names unique, non-empty, no spaces);
every row has the header's count of fields; no data row repeats the
header; a column whose name ends in a unit (_s, _kg, _bar, _m3, ...) holds
numbers only (an empty cell: no value).  Where pandas is installed it must
read the file to the same shape, with those columns numeric.

It prints the shape and each column's kind ("rows 14 cols 6" then
"name num|text|empty" a line each), so a test can compare the whole
layout with what it expects; it exits 1 with FILE:LINE and what is wrong.
"""
import csv
import math
import sys

# the unit suffixes of airstart's column names (units.c spells the units)
UNIT_SUFFIXES = ("_s", "_ms", "_kg", "_g", "_bar", "_m3", "_l", "_pct",
                 "_rpm", "_K", "_degC", "_kg_s", "_m3_h", "_min", "_h",
                 "_factor", "_deg", "_kW", "_J", "_kJ", "_Nm", "_kgm2",
                 "_mm", "_m", "_pct_lel", "_lel_pct")


def fail(path, line, what):
    print(f"{path}:{line}: {what}", file=sys.stderr)
    sys.exit(1)


def is_number(cell):
    try:
        v = float(cell)
    except ValueError:
        return False
    return not math.isinf(v) or cell.lower() in ("inf", "-inf")


def has_unit(name):
    return any(name.endswith(u) for u in UNIT_SUFFIXES)


def columns_arg(args, flag):
    if flag not in args:
        return []
    return args[args.index(flag) + 1].split(",")


def read_table(path):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(path, 0, f"cannot read: {e.strerror}")
    if not rows:
        fail(path, 1, "empty file: no header line")
    head = rows[0]
    if len(set(head)) != len(head):
        fail(path, 1, f"a column name repeats: {head}")
    for name in head:
        if not name or name != name.strip() or " " in name:
            fail(path, 1, f"column name {name!r}: empty or has spaces")
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(head):
            fail(path, i, f"{len(row)} fields, the header has {len(head)}")
        if row == head:
            fail(path, i, "the header again, as a data row")
    return head, rows[1:]


def column_kinds(path, head, body):
    kinds = []
    for c, name in enumerate(head):
        cells = [r[c] for r in body if r[c] != ""]
        if not cells:
            kinds.append("empty")
            continue
        numeric = all(is_number(x) for x in cells)
        if has_unit(name) and not numeric:
            bad = next(i for i, r in enumerate(body, start=2)
                       if r[c] != "" and not is_number(r[c]))
            fail(path, bad, f"column {name} has a unit but "
                 f"{body[bad - 2][c]!r} is not a number")
        kinds.append("num" if numeric else "text")
    return kinds


def import_pandas():
    """pandas, or None; Debian's python3-pandas also when another python3
    (a pyenv's) comes first on PATH"""
    try:
        import pandas
        return pandas
    except ImportError:
        pass
    debian = "/usr/lib/python3/dist-packages"
    if debian in sys.path:
        return None
    sys.path.append(debian)
    try:
        import pandas
        return pandas
    except ImportError:
        return None


def check_pandas(path, head, body, kinds):
    pandas = import_pandas()
    if pandas is None:
        print(f"{path}: pandas is not installed: read by the csv module "
              "only", file=sys.stderr)
        return
    df = pandas.read_csv(path)
    if df.shape != (len(body), len(head)):
        fail(path, 1, f"pandas reads shape {df.shape}, "
             f"the csv module {(len(body), len(head))}")
    for name, kind in zip(head, kinds):
        if kind == "num" and not pandas.api.types.is_numeric_dtype(df[name]):
            fail(path, 1, f"pandas reads column {name} as {df[name].dtype}")


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    path, args = argv[1], argv[2:]
    head, body = read_table(path)
    kinds = column_kinds(path, head, body)
    want = dict(zip(head, kinds))
    if "--rows" in args and len(body) != int(columns_arg(args, "--rows")[0]):
        fail(path, 1, f"{len(body)} rows, expected "
             f"{columns_arg(args, '--rows')[0]}")
    if "--min-rows" in args and \
            len(body) < int(columns_arg(args, "--min-rows")[0]):
        fail(path, 1, f"{len(body)} rows, expected at least "
             f"{columns_arg(args, '--min-rows')[0]}")
    for name in columns_arg(args, "--has"):
        if name not in want:
            fail(path, 1, f"no column {name} (columns: {','.join(head)})")
    for flag, kind in (("--numeric", "num"), ("--text", "text")):
        for name in columns_arg(args, flag):
            if want.get(name) != kind:
                fail(path, 1, f"column {name} is {want.get(name)}, "
                     f"expected {kind}")
    check_pandas(path, head, body, kinds)
    print(f"rows {len(body)} cols {len(head)}")
    for name, kind in zip(head, kinds):
        print(f"{name} {kind}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
