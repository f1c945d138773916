#!/usr/bin/env python3
"""Machine B under [B]'s shock: the figures of the hybrid against the traditional drive, where the
cushioning comes from, and the head-torque-to-EM-torque step responses (issue 22).

usage: shock_figures.py OUT PROVENANCE  -- reads OUT/trace_*.csv (cutdrive simulate --trace of
the runs hybrid_shock.sh makes; columns by name, never by position) and OUT/*.json (their
summaries: the shock's time and the load steps are read from the traces' head load), writes
OUT/shock_figures.{csv,md}, OUT/cushioning_sources.{csv,md}, OUT/step_response.{csv,md},
OUT/step_*.dat (normalised step responses for gnuplot) and OUT/shock_findings.md. PROVENANCE
is a line naming the program and the case, put at the head of every table.

Windows: "before" is from the metrics start (1 s) to the step, "peak" from the step to the end,
"after" the last second (the drive has settled: the HM's control within 0.5 s). A rise is a
peak less the same signal's mean before the step. The cushioning is called significant when
the hybrid lowers a figure's rise by 10 % or more of the traditional drive's.
"""
import csv
import math
import sys

out, provenance = sys.argv[1], sys.argv[2]
SIGNIFICANT = 0.10

MESHES = [('stage 1 sun-planet', 'force_stage1_sp1_N'), ('stage 1 ring-planet', 'force_stage1_rp1_N'),
          ('stage 2 sun-planet', 'force_stage2_sp1_N'), ('stage 2 ring-planet', 'force_stage2_rp1_N')]


def read_trace(name):
    with open('%s/trace_%s.csv' % (out, name), newline='') as f:
        rows = list(csv.reader(line for line in f if not line.startswith('#')))
    head = rows[0]
    cols = {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(head)}
    return cols


def step_time(tr):
    """The first sample at which the head load departs from its initial value."""
    load, t = tr['head_load_torque_Nm'], tr['t_s']
    for i in range(1, len(t)):
        if abs(load[i] - load[0]) > 1e-6 * abs(load[0]):
            return t[i - 1], load[0], load[-1]
    raise SystemExit('shock_figures.py: no load step in a trace')


def window(tr, col, t0, t1):
    return [v for t, v in zip(tr['t_s'], tr[col]) if t0 - 1e-9 <= t <= t1 + 1e-9]


def mean(v):
    return sum(v) / len(v)


class Shock:
    """The shock figures of one run."""

    def __init__(self, name, t_from=1.0):
        tr = self.tr = read_trace(name)
        ts, self.load0, self.load1 = step_time(tr)
        t_end = tr['t_s'][-1]
        self.em_before = mean(window(tr, 'em_torque_Nm', t_from, ts))
        self.em_peak = max(window(tr, 'em_torque_Nm', ts, t_end))
        self.em_after = mean(window(tr, 'em_torque_Nm', t_end - 1.0, t_end))
        self.mesh = {}
        for label, col in MESHES:
            before = mean(window(tr, col, t_from, ts))
            peak = max(window(tr, col, ts, t_end))
            after = mean(window(tr, col, t_end - 1.0, t_end))
            self.mesh[label] = (before, peak, peak - before, after)

    def figures(self):
        """(label, unit, value) rows of this run."""
        rows = [('EM torque before the shock (mean)', 'N m', self.em_before),
                ('peak EM torque', 'N m', self.em_peak),
                ('EM torque after the shock (mean of the last second)', 'N m', self.em_after),
                ('EM torque rise (peak - before)', 'N m', self.em_peak - self.em_before)]
        for label, _ in MESHES:
            before, peak, rise, after = self.mesh[label]
            rows += [('%s mesh force, peak' % label, 'N', peak),
                     ('%s mesh force, rise above the pre-shock mean' % label, 'N', rise),
                     ('%s mesh force, overshoot above the settled mean' % label, 'N', peak - after)]
        return rows


def fmt(v):
    return '' if v is None or (isinstance(v, float) and math.isnan(v)) else '%.6g' % v


def write_table(name, title, notes, header, rows):
    with open('%s/%s.csv' % (out, name), 'w', newline='') as f:
        f.write('# %s\n# %s\n' % (title, provenance))
        for n in notes:
            f.write('# %s\n' % n)
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([r[0]] + [fmt(v) if not isinstance(v, str) else v for v in r[1:]])
    with open('%s/%s.md' % (out, name), 'w') as f:
        f.write('## %s\n\n- %s\n' % (title, provenance))
        for n in notes:
            f.write('- %s\n' % n)
        f.write('\n| %s |\n|%s\n' % (' | '.join(header), '---|' * len(header)))
        for r in rows:
            f.write('| %s |\n' % ' | '.join([r[0]] + [fmt(v) if not isinstance(v, str) else v for v in r[1:]]))


def ratio(a, b):
    return a / b if b else math.nan


# ---- the four shock runs: hybrid beside traditional, mean and time-varying mesh stiffness ----
runs = {(hm, mesh): Shock('hm_%s_%s' % (hm, mesh)) for hm in ('on', 'off') for mesh in ('mean', 'tvms')}
rows = []
base = runs[('off', 'mean')].figures()
for i, (label, unit, _) in enumerate(base):
    row = ['%s (%s)' % (label, unit)]
    for mesh in ('mean', 'tvms'):
        t, h = runs[('off', mesh)].figures()[i][2], runs[('on', mesh)].figures()[i][2]
        row += [t, h, ratio(h, t)]
    rows.append(row)
r0 = runs[('off', 'mean')]
write_table('shock_figures', "Machine B, [B]'s shock (%.0f -> %.0f kN m): hybrid beside traditional" % (r0.load0 / 1e3, r0.load1 / 1e3),
            ['mesh forces of planet 1 of each stage (the other planets carry the same in this lumped model)',
             'before: mean from 1 s to the step; peak: from the step to the end; after: the last second'],
            ['figure', 'traditional, mean stiffness', 'hybrid, mean stiffness', 'hybrid / traditional',
             'traditional, time-varying', 'hybrid, time-varying', 'hybrid / traditional'], rows)

# ---- where the cushioning comes from: variants of the hybrid under the same shock (mean stiffness) ----
variants = [('traditional (no HM)', 'hm_off_mean'), ('hybrid, as shipped', 'hm_on_mean')]
with open('%s/variants.txt' % out) as f:
    for line in f:
        if line.strip() and not line.startswith('#'):
            name, label = line.rstrip('\n').split('\t')
            variants.append((label, name))
trad = runs[('off', 'mean')]
srows = []
for label, name in variants:
    r = runs[('off', 'mean')] if name == 'hm_off_mean' else runs[('on', 'mean')] if name == 'hm_on_mean' else Shock(name)
    s2 = r.mesh['stage 2 sun-planet'][2]
    s1 = r.mesh['stage 1 sun-planet'][2]
    srows.append([label, r.em_before, r.em_peak, ratio(r.em_peak - r.em_before, trad.em_peak - trad.em_before), r.em_after,
                  s1, ratio(s1, trad.mesh['stage 1 sun-planet'][2]), s2, ratio(s2, trad.mesh['stage 2 sun-planet'][2])])
write_table('cushioning_sources', 'Machine B, the shock: where the cushioning comes from (mean mesh stiffness)',
            ['each row changes one thing of the shipped hybrid (hybrid_shock.sh lists its --set); ratios are to the traditional drive',
             'rise: peak less the mean before the shock'],
            ['variant', 'EM torque before (N m)', 'peak EM torque (N m)', 'EM rise / traditional', 'EM torque after (N m)',
             'stage 1 s-p rise (N)', 'stage 1 rise / traditional', 'stage 2 s-p rise (N)', 'stage 2 rise / traditional'], srows)

# ---- step responses: head torque to EM torque, normalised by the traditional drive's static gain ----
steps = []
with open('%s/steps.txt' % out) as f:
    for line in f:
        if line.strip() and not line.startswith('#'):
            name, label = line.rstrip('\n').split('\t')
            steps.append((name, label))
trows, step_by_name = [], {}
for name, label in steps:
    tr = read_trace(name)
    ts, l0, l1 = step_time(tr)
    pre = window(tr, 'em_torque_Nm', ts - 0.2, ts)
    load_pre = window(tr, 'head_load_torque_Nm', ts - 0.2, ts)
    me0 = mean(pre)
    # the gear gain: every run starts with the EM alone carrying the initial load (machine_b.c's
    # initial state), so EM torque over head torque at t = 0 is the gear's, read, not typed in
    gain = tr['em_torque_Nm'][0] / tr['head_load_torque_Nm'][0]
    unit = (l1 - l0) * gain
    with open('%s/step_%s.dat' % (out, name), 'w') as f:
        f.write('# t_after_step_s normalised_em_torque (EM torque increment / (head torque step x gear gain))\n')
        for t, v in zip(tr['t_s'], tr['em_torque_Nm']):
            if t >= ts - 0.02:
                f.write('%.6g %.6g\n' % (t - ts, (v - me0) / unit))
    resp = [(t - ts, (v - me0) / unit) for t, v in zip(tr['t_s'], tr['em_torque_Nm']) if t >= ts]
    peak = max(resp, key=lambda p: p[1])

    def at(tq):
        return min(resp, key=lambda p: abs(p[0] - tq))[1]
    trows.append([label, l0 / 1e3, l1 / 1e3, peak[1], peak[0] * 1e3, at(0.05), at(0.2), resp[-1][1]])
    step_by_name[name] = trows[-1]
write_table('step_response', 'Machine B, head-torque step to EM torque: step responses with and without the HM',
            ['response: EM torque increment over (head torque step x EM torque / head torque before the step); '
             '1 = the EM carries the whole step, 0 = none of it',
             'mean mesh stiffness; the oil variants change the circuit only (hybrid_shock.sh lists their --set)'],
            ['run', 'head torque before (kN m)', 'after (kN m)', 'peak response', 'at (ms after the step)',
             'response at 50 ms', 'at 200 ms', 'at the end'], trows)

# ---- the findings, in words, from the numbers above ----
hm, tm = runs[('on', 'mean')], runs[('off', 'mean')]
hv, tv = runs[('on', 'tvms')], runs[('off', 'tvms')]


def pct(a, b):
    return 100.0 * (a / b - 1.0)


def step_peak(name):
    """The peak response of a step run, by its name in hybrid_shock.sh."""
    return step_by_name[name][3]


def by_label(label):
    return next(r for r in srows if r[0] == label)


peak_at = max(((t, d, e) for t, d, e in zip(hm.tr['t_s'], hm.tr['hm_displacement_1'], hm.tr['em_torque_Nm'])
               if t >= step_time(hm.tr)[0]), key=lambda p: p[2])
lines = ['## How much the hybrid cushions [B]\'s shock, and where from', '', '- %s' % provenance, '']
lines.append('- Working point before the shock: EM %.0f N m (hybrid) and %.0f N m (traditional); the HM\'s '
             'displacement %.4f of D_max: the drive sits on the light/normal boundary of B4, the EM alone at its rating.'
             % (hm.em_before, tm.em_before, mean(window(hm.tr, 'hm_displacement_1', 1.0, step_time(hm.tr)[0]))))
lines.append('- Peak EM torque: hybrid %.0f N m against %.0f N m (%+.1f %%); its rise above the working point '
             '%.0f against %.0f N m (%+.1f %%).' % (hm.em_peak, tm.em_peak, pct(hm.em_peak, tm.em_peak),
                                                    hm.em_peak - hm.em_before, tm.em_peak - tm.em_before,
                                                    pct(hm.em_peak - hm.em_before, tm.em_peak - tm.em_before)))
lines.append('- EM torque after the shock: %.0f against %.0f N m (%+.1f %%): the HM at full displacement carries '
             '%.0f N m of it, its ceiling at the cut-off pressure.' % (hm.em_after, tm.em_after, pct(hm.em_after, tm.em_after),
                                                                     tm.em_after - hm.em_after))
for label, _ in MESHES:
    lines.append('- %s mesh force, rise above the pre-shock mean: mean stiffness %.0f against %.0f N (%+.1f %%), '
                 'time-varying %.0f against %.0f N (%+.1f %%).'
                 % (label, hm.mesh[label][2], tm.mesh[label][2], pct(hm.mesh[label][2], tm.mesh[label][2]),
                    hv.mesh[label][2], tv.mesh[label][2], pct(hv.mesh[label][2], tv.mesh[label][2])))
worst = max(hm.mesh[label][2] / tm.mesh[label][2] for label, _ in MESHES)
best = min(hm.mesh[label][2] / tm.mesh[label][2] for label, _ in MESHES)
sig = 1.0 - best >= SIGNIFICANT
lines += ['', '**Does "significantly" hold?** %s The hybrid lowers the mesh-force rise by %.1f-%.1f %% (mean stiffness); '
          'the criterion here is %.0f %%.' % ('Yes.' if sig else 'No.', 100 * (1 - worst), 100 * (1 - best), 100 * SIGNIFICANT), '']
old = by_label('integral law of the old data (k_p = 0, T_i = 0.1 s; the servo of today)')
stiff = by_label('incompressible limit (V 1e-5 m3, beta 2.5 GPa, both sides)')
soft = by_label('soft oil path (V_m 8 L, V_t 4 L, beta 0.5 GPa)')
thr = by_label('threshold 0.9 (the HM sharing before the shock)')
lines += ['Where it comes from (cushioning_sources.md):', '',
          '- **The HM\'s share after the shock** is most of what the hybrid does: the EM settles %.0f N m lower. It '
          'builds up with the swash plate\'s stroke, mostly after the impact: at the EM\'s peak, %.0f ms after the step, '
          'the HM is at %.2f of D_max.' % (tm.em_after - hm.em_after, 1e3 * (peak_at[0] - step_time(hm.tr)[0]), peak_at[1]),
          '- **The displacement control\'s speed** sets how much of the EM\'s peak the HM takes: the PI law with the '
          'swash plate\'s 0.1-s stroke gives an EM rise of %.2f of the traditional drive\'s, a 0.2-s stroke %.2f, the old '
          'integral law %.2f (its HM arrives after the peak). On a small step, where the stroke rate does not limit the '
          'swash plate, the HM takes %.0f %% of the EM\'s overshoot (step_response.md: peak response %.2f against %.2f) and '
          'then the whole step.'
          % (by_label('hybrid, as shipped')[3], by_label('HM stroke time 0.2 s (B4\'s upper end)')[3], old[3],
             100 * (step_peak('step_off_60') - step_peak('step_on_60')) / (step_peak('step_off_60') - 1.0),
             step_peak('step_on_60'), step_peak('step_off_60')),
          '- **The oil\'s compliance** does next to nothing: at the shock the HM is at D_min (its torque p_L D_m is '
          'zero whatever the pressure), and once it works the supply sits at its cut-off, so the oil can raise the HM\'s '
          'pressure only within the cut-off-to-relief band (25-26 MPa) before the pump and relief take the flow. The '
          'incompressible limit gives an EM rise of %.3f and a stage-2 rise of %.3f of the traditional drive\'s, a soft '
          'path %.3f and %.3f, the shipped path %.3f and %.3f; in the step responses from normal load (the HM carrying '
          'load through the oil) the peak response is %.3f stiff, %.3f shipped, %.3f soft.'
          % (stiff[3], stiff[8], soft[3], soft[8], by_label('hybrid, as shipped')[3], by_label('hybrid, as shipped')[8],
             step_peak('step_on_66_stiff'), step_peak('step_on_66'), step_peak('step_on_66_soft')),
          '- **The EM\'s lower working point** (the HM sharing before the shock, threshold 0.9) lowers the EM\'s '
          'peak to %.0f N m (rise %.2f of the traditional), but it contradicts [B]\'s f = 7 cut (the HM would work '
          'below the rated load), and the stage-2 mesh force rises by %.3f of the traditional drive\'s (shipped: %.3f).'
          % (thr[2], thr[3], thr[8], by_label('hybrid, as shipped')[8]),
          '- **The mesh forces** cannot fall much in a torsional model: their rise is the load step itself '
          '(%.0f kN m more at the head needs the same tooth forces whichever motor supplies it); only the overshoot '
          'above the settled value (the EM rotor swinging on its coupler) is the drive\'s, and the HM, acting on '
          'sun 1 behind the coupling gear, takes %.0f-%.0f %% of that overshoot (mean stiffness). With the time-varying '
          'stiffness the mesh ripple sets the peaks, and the hybrid\'s rises differ from the traditional drive\'s by '
          '%+.1f to %+.1f %%.'
          % ((tm.load1 - tm.load0) / 1e3,
             100 * min(1 - (hm.mesh[l][1] - hm.mesh[l][3]) / (tm.mesh[l][1] - tm.mesh[l][3]) for l, _ in MESHES),
             100 * max(1 - (hm.mesh[l][1] - hm.mesh[l][3]) / (tm.mesh[l][1] - tm.mesh[l][3]) for l, _ in MESHES),
             min(pct(hv.mesh[l][2], tv.mesh[l][2]) for l, _ in MESHES), max(pct(hv.mesh[l][2], tv.mesh[l][2]) for l, _ in MESHES)),
          '',
          'What would have to differ for [B]\'s "significantly": a hydraulic path that absorbs the impact, i.e. '
          'an HM already carrying load at the shock with its pressure below the cut-off, so that the step raises '
          'the pressure and the HM\'s torque at once (an accumulator on the HM line, or a pump working on its power '
          'curve rather than at its cut-off; neither simulated here); or a mesh force measured as the overshoot alone. Neither is in [B]\'s '
          'description as MODELS.md restates it (pump with cut-off at the circuit pressure, HM at D_min in light load).']
with open('%s/shock_findings.md' % out, 'w') as f:
    f.write('\n'.join(lines) + '\n')
