#!/usr/bin/env python3
"""Fills the published figures into a gnuplot script, read from the machines' targets files.

usage: fill_targets.py DATA_A DATA_B  < script  > script
A token {{A/targets_cutting:mean torque}} becomes the `published` value of section
[target mean torque] of DATA_A/targets_cutting.ini ({{B/...}}: DATA_B; {{A/FILE:SECTION:KEY}}
any other key of that section, e.g. to_s, or of any other section of a data file, e.g.
{{A/motor:motor rating:rated_torque_Nm}}). A token that names no file, section or key is an
error (exit 2), so a plot never shows a figure typed in by hand or a stale one.
"""
import configparser
import os
import re
import sys

TOKEN = re.compile(r'\{\{([AB])/([^:}]+):([^:}]+)(?::([^}]+))?\}\}')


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
            try:
                with open(path) as f:  # keys before the first section (include = ...) are no figures
                    ini.read_string('[top of file]\n' + f.read(), source=path)
            except OSError:
                raise KeyError('no data file %s' % path)
            cache[path] = ini
        sec, key = 'target ' + m.group(3), m.group(4) or 'published'
        if sec not in cache[path]:
            sec = m.group(3)  # any other section of a data file: {{A/motor:motor rating:rated_torque_Nm}}
        if sec not in cache[path] or key not in cache[path][sec]:
            raise KeyError('%s has no [%s] %s' % (path, sec, key))
        return cache[path][sec][key].strip()

    text = sys.stdin.read()
    try:
        sys.stdout.write(TOKEN.sub(value, text))
    except KeyError as e:
        sys.stderr.write('fill_targets.py: %s\n' % e.args[0])
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
