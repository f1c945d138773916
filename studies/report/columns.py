#!/usr/bin/env python3
"""Columns of a cutdrive table by name, for gnuplot and awk (which would split quoted cells).

usage: columns.py TABLE.csv NAME[,NAME...] [--limits OPTIMISER_TABLE.csv]  > OUT.dat
Writes one whitespace-separated row per table row with the named columns in the order given
(an empty or non-numeric cell is NaN, which gnuplot skips), after a '#' line naming them.
--limits appends a column within_limits (1 or 0): every limit of an optimiser's table (its
"# constraint: KEY <= LIMIT (...)" head lines, the limits as the optimiser resolved them from
the machine's data) met by that row's value of the key; a row that lacks one of the keys, or
whose status is not ok, is 0. A name that is not a column of the table, or a limits table
without constraint lines, is an error (exit 2).
"""
import csv
import re
import math
import sys


def number(text):
    try:
        v = float(text)
    except ValueError:
        return math.nan
    return v


def read_table(path):
    with open(path, newline='') as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith('#'))]
    return rows[0], rows[1:]


LIMIT = re.compile(r'^# constraint: (\S+) (<=|>=) (\S+)')


def constraints(path):
    out = []
    with open(path) as f:
        for line in f:
            m = LIMIT.match(line)
            if m:
                v = float(m.group(3))
                out.append((m.group(1), -math.inf if m.group(2) == '<=' else v, v if m.group(2) == '<=' else math.inf))
    if not out:
        raise ValueError('%s has no "# constraint:" lines (an optimiser table names its limits there)' % path)
    return out


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    header, rows = read_table(argv[1])
    names = argv[2].split(',')
    try:
        limits = constraints(argv[argv.index('--limits') + 1]) if '--limits' in argv else None
    except (OSError, ValueError) as e:
        sys.stderr.write('columns.py: %s\n' % e)
        return 2
    missing = [n for n in names + [k for k, _, _ in limits or []] if n not in header]
    if missing:
        sys.stderr.write('columns.py: %s has no column %s (columns: %s)\n' % (argv[1], ', '.join(missing), ', '.join(header)))
        return 2
    idx = [header.index(n) for n in names]
    status = header.index('status') if 'status' in header else None
    print('# ' + ' '.join(names) + (' within_limits' if limits is not None else ''))
    for r in rows:
        vals = [number(r[i]) if i < len(r) else math.nan for i in idx]
        if limits is not None:
            ok = status is None or (status < len(r) and r[status].startswith('ok'))
            for key, lo, hi in limits:
                v = number(r[header.index(key)])
                ok = ok and lo <= v <= hi
            vals.append(1.0 if ok else 0.0)
        print(' '.join('NaN' if math.isnan(v) else '%.10g' % v for v in vals))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
