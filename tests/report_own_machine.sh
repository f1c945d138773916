#!/usr/bin/env bash
# The report on a machine of one's own (issue 15 item 4): a machine written by `cutdrive init
# machine-a` (no targets files: a machine of one's own has no published figures) with another
# motor (tests/data/own_machine/motor_catalogue.ini, through fit-motor), as the README's worked
# example makes one. Every machine-A study of the report runs on it, and no text it writes may show
# a number of the R-130's own: its motor ratings, the limits derived from them, the published
# figures of its targets files.
# usage: tests/report_own_machine.sh CUTDRIVE   (from the repository root)
set -euo pipefail
cutdrive=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
data=$work/machine
"$cutdrive" init machine-a "$data" >/dev/null
if ls "$data"/targets_* >/dev/null 2>&1; then echo "FAIL: init wrote the papers' targets files"; exit 1; fi
cp tests/data/own_machine/motor_catalogue.ini "$data"/
"$cutdrive" fit-motor "$data/motor_catalogue.ini" --no-timings --out "$data/motor.ini" >/dev/null
# PLOT_SCRIPTS keeps every plot's filled gnuplot script: its titles and lines are checked too
mkdir -p "$work/reports/plots"
PLOT_SCRIPTS="$work/reports/plots" make -s -f Makefile.studies CUTDRIVE="$cutdrive" DATA_A="$data" REPORTS="$work/reports" \
  startup cutting speed_schedule motor_fit \
  >"$work/make.log" 2>&1 || { cat "$work/make.log"; echo "FAIL: the report does not run on the machine's own data"; exit 1; }
python3 - "$work/reports" "$data" <<'PY'
import configparser, glob, math, os, re, sys
reports, own_data = sys.argv[1], sys.argv[2]
def ini(path):
    c = configparser.ConfigParser(inline_comment_prefixes=(';',), strict=False, interpolation=None)
    c.optionxform = str
    c.read_string('[top]\n' + open(path).read())
    return c
r130 = {}
for path in glob.glob('data/r130/targets_*.ini'):
    for sec in ini(path).sections():
        if sec.startswith('target ') and 'published' in ini(path)[sec]:
            r130[ini(path)[sec]['published']] = '%s [%s]' % (os.path.basename(path), sec)
rating = ini('data/r130/motor.ini')['motor rating']
for key in ('rated_power_W', 'rated_torque_Nm', 'rated_current_A', 'breakdown_torque_Nm'):
    r130[rating[key]] = 'motor rating ' + key
r130['%g' % (0.8 * float(rating['breakdown_torque_Nm']))] = '0.8 x the breakdown torque (the old typed limit)'
r130['2383'] = 'the old typed torque limit'
r130['%g' % (2 * float(rating['rated_current_A']))] = 'the current limit, 2 x the rated current'
r130['%g' % (float(rating['rated_power_W']) / 1e3)] = 'the rated power in kW'
number = re.compile(r'(?<![\w.])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])')
# a number that is also a value of the other machine's own data is its own (both motors run on
# a 400-V phase peak, say), not the R-130's
own = set()
for path in glob.glob(own_data + '/*.ini'):
    for line in open(path):
        if '=' in line and not line.lstrip().startswith(';'):
            own.update(float(m.group()) for m in number.finditer(line.split('=', 1)[1].split(';')[0]))
values = {float(v): why for v, why in r130.items() if float(v) not in own}
found = []
# what a reader reads: the text reports, the plots' titles and lines, the tables' heads (their
# rows are simulated numbers, which may meet an R-130 number by chance); the IEC batch fit does
# not depend on the machine
checked = 0
for path in sorted(glob.glob(reports + '/**/*', recursive=True)):
    if not os.path.isfile(path) or not path.endswith(('.md', '.txt', '.gp', '.csv')) or os.path.basename(path).startswith('iec_'):
        continue
    checked += 1
    for n, line in enumerate(open(path, errors='replace'), 1):
        if path.endswith('.csv') and not line.startswith('#'):
            continue
        if line.startswith('# ') and ' ; from ' in line:
            continue  # the resolved parameters of the machine's own data files (their own values)
        for m in number.finditer(line):
            v = float(m.group())
            if v in values and abs(v) >= 100:
                found.append('%s:%d: %s (%s): %s' % (os.path.relpath(path, reports), n, m.group(), values[v], line.strip()[:160]))
print('checked %d R-130 numbers in %d files' % (len(values), checked))
if found:
    print('FAIL: the report on another machine shows the R-130\'s numbers:')
    print('\n'.join(found[:40]))
    sys.exit(1)
print('ok: no R-130 number in the report on the other machine')
PY
