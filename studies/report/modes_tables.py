#!/usr/bin/env python3
"""Tables and plot data of the modes study, from `cutdrive modes` outputs (modes.csv, frf.csv).

usage:
  modes_tables.py summary MODES.csv OUT          OUT.csv, OUT.md: a row a mode: frequency, damping
                                                 ratio, the inertia that moves most and the element
                                                 strained most, with their energy shares
  modes_tables.py shares MODES.csv kinetic|strain > OUT.dat
                                                 the energy shares as a matrix (a row a DOF or an
                                                 element, a column a mode) for gnuplot's image plot
  modes_tables.py groups OUT ELEMENT DIR:K:C...  OUT.csv, OUT.md: a row a design (its modes in DIR):
                                                 the first four modes' frequencies and the mode that
                                                 strains ELEMENT most, with its damping ratio
  modes_tables.py peaks FRF.csv OUT              OUT.csv, OUT.md: each output's largest gain and
                                                 its frequency, and its gain at the lowest frequency
A missing column or file is an error (exit 2).
"""
import csv
import math
import sys


def fail(msg):
    print('modes_tables.py: ' + msg, file=sys.stderr)
    sys.exit(2)


def read(path):
    try:
        with open(path, newline='') as f:
            lines = list(f)
    except OSError as e:
        fail('%s: %s' % (path, e.strerror))
    rows = list(csv.reader(line for line in lines if not line.startswith('#')))
    if not rows:
        fail('%s: no header' % path)
    return rows[0], rows[1:], [line.rstrip('\n').lstrip('# ') for line in lines if line.startswith('#')]


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def fmt(v):
    return '' if isinstance(v, float) and math.isnan(v) else ('%.4g' % v if isinstance(v, float) else str(v))


def write(out, title, notes, head, rows):
    with open(out + '.csv', 'w', newline='') as f:
        for n in notes:
            f.write('# %s\n' % n)
        w = csv.writer(f, lineterminator='\n')
        w.writerow(head)
        for r in rows:
            w.writerow([fmt(v) for v in r])
    with open(out + '.md', 'w') as f:
        f.write('## %s\n\n' % title)
        for n in notes:
            f.write('- %s\n' % n)
        f.write('\n| ' + ' | '.join(head) + ' |\n|' + '---|' * len(head) + '\n')
        for r in rows:
            f.write('| ' + ' | '.join(fmt(v) for v in r) + ' |\n')


def shares(head, row, prefix):
    return [(h[len(prefix):], number(v)) for h, v in zip(head, row) if h.startswith(prefix)]


def largest(pairs):
    pairs = [p for p in pairs if not math.isnan(p[1])]
    return max(pairs, key=lambda p: p[1]) if pairs else ('-', math.nan)


def column(head, name, path):
    if name not in head:
        fail('%s: no column %s' % (path, name))
    return head.index(name)


def summary(path, out):
    head, rows, notes = read(path)
    cf, cz = column(head, 'frequency_Hz', path), column(head, 'damping_ratio', path)
    table = []
    for r in rows:
        dof, ks = largest(shares(head, r, 'kinetic_share_'))
        el, ss = largest(shares(head, r, 'strain_share_'))
        table.append([r[0], number(r[cf]), number(r[cz]), dof, ks, el, ss])
    write(out, 'Modes of %s' % path, notes[:2],
          ['mode', 'frequency_Hz', 'damping_ratio', 'moves_most', 'kinetic_share', 'strained_most', 'strain_share'], table)


def matrix(path, kind):
    head, rows, _ = read(path)
    prefix = kind + '_share_'
    modes = [r for r in rows if r[0] != 'rigid-body']
    names = [h[len(prefix):] for h in head if h.startswith(prefix)]
    if not names:
        fail('%s: no %s* columns' % (path, prefix))
    print('mode ' + ' '.join(r[0] for r in modes))
    for name in names:
        c = head.index(prefix + name)
        print(name + ' ' + ' '.join('%.6g' % number(r[c]) for r in modes))


def groups(out, element, designs):
    table, width = [], 4
    for d in designs:
        try:
            folder, k, c = d.split(':')
        except ValueError:
            fail('a design is DIR:K:C, not %s' % d)
        path = folder + '/modes.csv'
        head, rows, _ = read(path)
        cs = column(head, 'strain_share_' + element, path)
        cf, cz = column(head, 'frequency_Hz', path), column(head, 'damping_ratio', path)
        modes = [r for r in rows if r[0] != 'rigid-body']
        best = max(modes, key=lambda r: number(r[cs]) if not math.isnan(number(r[cs])) else -1)
        first = [number(r[cf]) for r in modes[:width]] + [math.nan] * (width - len(modes[:width]))
        if number(best[cs]) >= 0.5:
            mode = [best[0], number(best[cf]), number(best[cz]), number(best[cs])]
        else:  # its own mode is a real (overdamped) pair: no oscillatory mode is mostly its strain
            mode = ['overdamped', math.nan, math.nan, number(best[cs])]
        table.append([len(table) + 1, number(k), number(c)] + first + mode)
    write(out, 'Modes by design of %s' % element,
          ['%s_mode: the oscillatory mode with the largest share of its strain energy in %s; "overdamped" '
           'where no oscillatory mode has half of it (its own mode is a real, decaying pair); a negative damping '
           'ratio is a mode that grows: the drive is unstable there' % (element, element)],
          ['group', 'k_Nm_per_rad', 'c_Nms_per_rad'] + ['mode_%d_Hz' % (i + 1) for i in range(width)] +
          ['%s_mode' % element, '%s_mode_Hz' % element, '%s_mode_damping_ratio' % element,
           '%s_strain_share' % element], table)


def peaks(path, out):
    head, rows, notes = read(path)
    cf = column(head, 'frequency_Hz', path)
    freq = [number(r[cf]) for r in rows]
    table = []
    for i, h in enumerate(head):
        if '_gain_' not in h:
            continue
        gain = [number(r[i]) for r in rows]
        k = max(range(len(gain)), key=lambda j: gain[j])
        table.append([h.split('_gain_')[0], h.split('_gain_')[1], gain[0], gain[k], freq[k]])
    write(out, 'Frequency response peaks of %s' % path, notes[:1],
          ['output', 'unit', 'gain_at_%g_Hz' % freq[0], 'largest_gain', 'at_frequency_Hz'], table)


if __name__ == '__main__':
    a = sys.argv[1:]
    if len(a) == 3 and a[0] == 'summary':
        summary(a[1], a[2])
    elif len(a) == 3 and a[0] == 'shares' and a[2] in ('kinetic', 'strain'):
        matrix(a[1], a[2])
    elif len(a) >= 4 and a[0] == 'groups':
        groups(a[1], a[2], a[3:])
    elif len(a) == 3 and a[0] == 'peaks':
        peaks(a[1], a[2])
    else:
        fail('usage: see the docstring (summary | shares | groups | peaks)')
