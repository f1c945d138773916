#!/usr/bin/env python3
"""Fills the published figures and the machine's own data into a gnuplot script.

usage: fill_targets.py DATA_A DATA_B  < script  > script
A token {{A/targets_cutting:mean torque}} becomes the `published` value of section
[target mean torque] of DATA_A/targets_cutting.ini ({{B/...}}: DATA_B; {{A/FILE:SECTION:KEY}}
any other key of that section, e.g. to_s, or of any other section of a data file, e.g.
{{A/motor:motor rating:rated_torque_Nm}} or {{A/cutting:rock:rc_MPa}}: a case file is read with its
includes, the including file's values over the included ones, as cutdrive reads it).
A line that begins with `#?A/targets_cutting ` is kept (without that prefix) only when the
machine's data has that targets file: published figures are drawn for a machine that has them,
and a machine of your own, with none, gets clean plots. A token that names no file, section or
key is an error (exit 2), so a plot never shows a figure typed in by hand or a stale one.
"""
import configparser
import os
import re
import sys

TOKEN = re.compile(r'\{\{([AB])/([^:}]+):([^:}]+)(?::([^}]+))?\}\}')
ONLY_WITH = re.compile(r'^#\?([AB])/(\S+) ')
INCLUDE = re.compile(r'^\s*include\s*=\s*([^;]*)')


def read_data(path, ini, seen=()):
    """Reads path into ini, its includes first (the including file's values win)."""
    if path in seen:
        raise KeyError('include loop at %s' % path)
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        raise KeyError('no data file %s' % path)
    for line in text.splitlines():
        if line.lstrip().startswith('['):
            break
        m = INCLUDE.match(line)
        if m:
            for name in filter(None, (n.strip() for n in m.group(1).split(','))):
                read_data(os.path.join(os.path.dirname(path), name), ini, seen + (path,))
    # keys before the first section (include = ...) are no figures
    ini.read_string('[top of file]\n' + text, source=path)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    dirs = {'A': argv[1], 'B': argv[2]}
    cache = {}

    def value(m):
        path = os.path.join(dirs[m.group(1)], m.group(2) + '.ini')
        if path not in cache:
            ini = configparser.ConfigParser(inline_comment_prefixes=(';',), strict=False, interpolation=None)
            ini.optionxform = str
            read_data(path, ini)
            cache[path] = ini
        sec, key = 'target ' + m.group(3), m.group(4) or 'published'
        if sec not in cache[path]:
            sec = m.group(3)  # any other section of a data file: {{A/motor:motor rating:rated_torque_Nm}}
        if sec not in cache[path] or key not in cache[path][sec]:
            raise KeyError('%s has no [%s] %s' % (path, sec, key))
        return cache[path][sec][key].strip()

    out = []
    for line in sys.stdin.read().splitlines(True):
        m = ONLY_WITH.match(line)
        if m:
            if not os.path.isfile(os.path.join(dirs[m.group(1)], m.group(2) + '.ini')):
                continue
            line = line[m.end():]
        out.append(line)
    try:
        sys.stdout.write(TOKEN.sub(value, ''.join(out)))
    except KeyError as e:
        sys.stderr.write('fill_targets.py: %s\n' % e.args[0])
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
