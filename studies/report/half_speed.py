#!/usr/bin/env python3
"""The half-speed case beside the 50 Hz cut (issue: machine A away from its calibration point).

usage: half_speed.py OUT F_REF F_SLOW  -- reads OUT/{cut,steady}_{ref,slow}.json (cutdrive simulate
--summary of the cut at f_ref F_REF and at F_SLOW Hz, and of the motor's steady state at each)
and writes OUT/half_speed.csv and OUT/half_speed.md: the figures TARGETS.md's qualitative line
is about, and the dynamic run's motor losses against the steady state at the same mean head
load (the motor's own circuit: the dq model's steady state equals it, tests/test_motor_dq.c).
Figures are read by their summary keys, never by position.
"""
import json
import sys

out, f_ref, f_slow = sys.argv[1], sys.argv[2], sys.argv[3]
runs = {name: json.load(open('%s/%s.json' % (out, name)))
        for name in ('cut_ref', 'cut_slow', 'steady_ref', 'steady_slow')}
rows = [  # (figure, key, unit, scale)
    ('status', 'status', '', None),
    ('specific energy of cutting', 'specific_energy_kWh_m3', 'kWh/m3', 1),
    ('torque amplitude (max - min)', 'amplitude_motor_torque_Nm', 'N m', 1),
    ('rotor-speed amplitude', 'amplitude_rotor_speed_rad_s', 'rad/s', 1),
    ('realised inverter frequency (mean)', 'mean_inverter_frequency_Hz', 'Hz', 1),
    ('head speed (mean)', 'mean_head_speed_rad_s', 'rad/s', 1),
    ('RMS current (mean)', 'mean_rms_current_A', 'A', 1),
    ('RMS current (peak)', 'peak_rms_current_A', 'A', 1),
    ('motor efficiency (shaft / terminals)', 'efficiency', '%', 100),
    ('motor shaft torque (mean)', 'mean_motor_torque_Nm', 'N m', 1),
    ('terminal power (mean)', 'mean_electrical_power_W', 'kW', 1e-3),
    ('shaft power (mean)', 'mean_mechanical_power_W', 'kW', 1e-3),
    ('copper losses (mean)', 'mean_copper_losses_W', 'kW', 1e-3),
    ('iron losses (mean)', 'mean_core_losses_W', 'kW', 1e-3),
    ('friction and windage (mean)', 'mean_friction_losses_W', 'kW', 1e-3),
]
cols = ('cut_ref', 'cut_slow', 'steady_ref', 'steady_slow')
heads = ('cut at %s Hz' % f_ref, 'cut at %s Hz' % f_slow, 'steady state at the %s Hz mean load' % f_ref,
         'steady state at the %s Hz mean load' % f_slow)


def cell(run, key, scale):
    v = runs[run].get(key)
    if scale is None or v is None:
        return '' if v is None else str(v)
    return '%.4g' % (v * scale)


with open('%s/half_speed.csv' % out, 'w') as f:
    f.write('# cutdrive %s: the reference cut at f_ref %s and %s Hz with the case\'s drive (%s),\n'
            '# and the motor in steady state at each cut\'s mean head load torque\n'
            % (runs['cut_ref'].get('cutdrive_version', ''), f_ref, f_slow, runs['cut_ref'].get('drive', '')))
    f.write('figure,key,unit,' + ','.join(cols) + '\n')
    for name, key, unit, scale in rows:
        f.write('%s,%s,%s,%s\n' % (name, key, unit, ','.join(cell(c, key, scale) for c in cols)))
with open('%s/half_speed.md' % out, 'w') as f:
    f.write('# A slower head: the reference cut at %s Hz beside %s Hz\n\n'
            'The case\'s drive: %s. The steady-state columns load the motor with a\n'
            'constant head torque equal to the cut\'s mean head load: the losses the motor\'s circuit gives at\n'
            'that torque. TARGETS.md (qualitative): halving the head speed lowers the specific energy markedly\n'
            'and raises the dynamic load a lot.\n\n' % (f_slow, f_ref, runs['cut_ref'].get('drive', '')))
    f.write('| figure | unit | ' + ' | '.join(heads) + ' |\n|---|---|' + '---|' * len(cols) + '\n')
    for name, key, unit, scale in rows:
        f.write('| %s | %s | %s |\n' % (name, unit, ' | '.join(cell(c, key, scale) for c in cols)))
    e_ref, e_slow = runs['cut_ref']['specific_energy_kWh_m3'], runs['cut_slow']['specific_energy_kWh_m3']
    f.write('\nSpecific energy at %s Hz: %+.1f %% against %s Hz.\n' % (f_slow, 100.0 * (e_slow / e_ref - 1.0), f_ref))
