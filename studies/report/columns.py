#!/usr/bin/env python3
"""Columns of a cutdrive table by name, for gnuplot and awk (which would split quoted cells).

usage: columns.py TABLE.csv NAME[,NAME...] [--limits STUDY.ini]  > OUT.dat
Writes one whitespace-separated row per table row with the named columns in the order given
(an empty or non-numeric cell is NaN, which gnuplot skips), after a '#' line naming them.
--limits appends a column within_limits (1 or 0): every [constraint NAME] of the study file
(key, min and/or max) met by that row's value of the key; a row that lacks one of the keys, or
whose status is not ok, is 0. A name that is not a column of the table is an error (exit 2).
"""
import configparser
import csv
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


def constraints(path):
    ini = configparser.ConfigParser(inline_comment_prefixes=(';',), strict=False)
    ini.optionxform = str
    with open(path) as f:
        ini.read_file(f)
    out = []
    for sec in ini.sections():
        if sec.startswith('constraint '):
            s = ini[sec]
            out.append((s['key'], float(s['min']) if 'min' in s else -math.inf,
                        float(s['max']) if 'max' in s else math.inf))
    return out


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    header, rows = read_table(argv[1])
    names = argv[2].split(',')
    limits = constraints(argv[argv.index('--limits') + 1]) if '--limits' in argv else None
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
