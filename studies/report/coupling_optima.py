#!/usr/bin/env python3
"""O2 on both mesh-stiffness laws, side by side (issue 20 item 3).

usage: coupling_optima.py --decision TABLE.csv  -- prints the optimum row's k and c
       coupling_optima.py OUT CROSS.json PROVENANCE  -- reads OUT/optimum/coupling.csv (O2 on
the time-varying law, studies/coupling.ini), OUT/optimum_mean/coupling.csv (the same study on
the mean stiffness) and CROSS.json (the summary of the mean-stiffness optimum run on the
time-varying law), writes OUT/optima.{csv,md}: each optimum's coupler and figures, and whether
the optimum moved. Columns by name, never by position. PROVENANCE heads both tables.
"""
import csv
import json
import sys

K, C, OBJ = 'coupler1.k_Nm_per_rad', 'coupler1.c_Nms_per_rad', 'peak_mesh_force_stage2_sp_N'
FIGURES = [OBJ, 'peak_mesh_force_stage1_sp_N', 'amplitude_mesh_force_stage2_sp_N', 'peak_em_torque_Nm']
MOVED = 0.05  # a decision that changes by more than 5 % has moved (COBYLA's xtol is 2e-3)


if len(sys.argv) not in (3, 4) or (len(sys.argv) == 3) != (sys.argv[1] == '--decision'):
    sys.exit(__doc__)
out, provenance = sys.argv[1], sys.argv[-1]


def optimum_row(path):
    with open(path, newline='') as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith('#')))
    best = [r for r in rows if r['point'] == 'optimum']
    if not best:
        sys.exit('coupling_optima.py: %s has no optimum row' % path)
    return best[0]


if out == '--decision':
    best = optimum_row(provenance)
    print(best[K], best[C])
    sys.exit(0)
tvms = optimum_row('%s/optimum/coupling.csv' % out)
mean = optimum_row('%s/optimum_mean/coupling.csv' % out)
with open(sys.argv[2]) as f:
    cross = json.load(f)

rows = [
    ('time-varying (O2 on the time-varying law)', tvms, 'tvms'),
    ('mean stiffness (O2 on the mean law)', mean, 'mean'),
    ('the mean-stiffness optimum run on the time-varying law', dict(mean, **{k: cross[k] for k in FIGURES}), 'tvms'),
]
head = ['optimum', 'law of the figures', K, C] + FIGURES
table = [[name, law, r[K], r[C]] + ['%.6g' % float(r[k]) for k in FIGURES] for name, r, law in rows]


def moved(a, b):
    return abs(float(a) - float(b)) > MOVED * abs(float(b))


def decision(name, key, unit):
    if moved(tvms[key], mean[key]):
        return '%s %s -> %s %s' % (name, mean[key], tvms[key], unit), True
    return '%s %s %s in both' % (name, tvms[key], unit), False


(k_text, k_moved), (c_text, c_moved) = decision('k', K, 'N m/rad'), decision('c', C, 'N m s/rad')
loss = float(cross[OBJ]) / float(tvms[OBJ]) - 1.0
verdict = ('the optimum %s (mean -> time-varying): %s, %s; the mean-stiffness optimum run on the time-varying law has '
           'a %.2f %% higher %s than the time-varying optimum'
           % ('moved' if k_moved or c_moved else 'did not move (each decision within %.0f %%)' % (100 * MOVED),
              k_text, c_text, 100.0 * loss, OBJ))
notes = [provenance, 'O2 (studies/coupling.ini) solved on each mesh-stiffness law; the figures of the last row are a run '
         'of the mean-stiffness optimum with the time-varying law', verdict]
with open('%s/optima.csv' % out, 'w', newline='') as f:
    for n in notes:
        f.write('# %s\n' % n)
    w = csv.writer(f)
    w.writerow(head)
    w.writerows(table)
with open('%s/optima.md' % out, 'w') as f:
    f.write('## O2 on the time-varying and on the mean mesh stiffness\n\n')
    for n in notes:
        f.write('- %s\n' % n)
    f.write('\n| %s |\n|%s\n' % (' | '.join(head), '---|' * len(head)))
    for r in table:
        f.write('| %s |\n' % ' | '.join(r))
print(verdict)
