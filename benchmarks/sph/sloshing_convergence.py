#!/usr/bin/python3
"""Run time against error for the prescribed resonant sway (validation.md §1): the 2-D scene
prm/sloshing_prescribed_2d.prm at several particle spacings, with the P1 peak and the fluid
force amplitude on the tank and the wall time of each run.

  sloshing_convergence.py SEICHE_BINARY OUTPUT_DIR DX [DX ...]   (DX in m, e.g. 0.008 0.004)

Filters as in the paper (validation.md §1): pressure band-pass 0.001-300 Hz, force 0.005-4 Hz,
2nd-order Butterworth, zero phase (sosfiltfilt), on the 1 kHz probe series. No analytic value
exists at resonance: differences are stated against the finest spacing run.
A completed run already in OUTPUT_DIR/dx_DX is reused.
Writes OUTPUT_DIR/sloshing_convergence.csv and prints a Markdown table."""
import csv, json, os, re, subprocess, sys
import numpy as np
from scipy.signal import butter, sosfiltfilt

binary, out, spacings = sys.argv[1], sys.argv[2], [float(s) for s in sys.argv[3:]]
here = os.path.dirname(os.path.abspath(__file__))
base = open(os.path.join(here, '..', '..', 'prm', 'sloshing_prescribed_2d.prm')).read()
os.makedirs(out, exist_ok=True)


def band(x, fs, lo, hi):
    return sosfiltfilt(butter(2, [lo, hi], btype='bandpass', fs=fs, output='sos'), x)


rows = []
for dx in spacings:
    run = os.path.join(out, 'dx_%g' % dx)
    prm = re.sub(r'set Particle spacing\s*=.*', 'set Particle spacing = %g' % dx, base)
    prm = re.sub(r'set Particle output interval\s*=.*', 'set Particle output interval = 0', prm)
    with open(run + '.prm', 'w') as f:
        f.write(prm)
    done = os.path.join(run, 'summary.json')
    if not (os.path.exists(done) and json.load(open(done)).get('status') == 'completed'):
        with open(run + '.log', 'w') as log:
            subprocess.run([binary, run + '.prm', '--output', run, '--overwrite'], stdout=log,
                           stderr=subprocess.STDOUT)
    s = json.load(open(os.path.join(run, 'summary.json')))
    p = np.genfromtxt(os.path.join(run, 'probes.csv'), delimiter=',', names=True)
    F = np.genfromtxt(os.path.join(run, 'tank_force.csv'), delimiter=',', names=True)
    fs = 1. / np.median(np.diff(p['time_s']))
    moving = F['time_s'] >= s['motion_start_time_s']
    rows.append(dict(
        dx_m=dx, n_particles=s['n_particles'], n_steps=s['n_steps'],
        simulated_time_s=s['simulated_time_s'], status=s['status'],
        wall_time_s=s['wall_time_s'], particle_steps_per_s=s['particle_steps_per_s'],
        threads=s['threads'], n_excluded=s.get('n_excluded_particles', 0),
        excluded_mass_fraction=s.get('excluded_mass_fraction', 0.),
        P1_peak_Pa=float(p['P1_Pa'].max()),
        P1_peak_filtered_Pa=float(band(p['P1_Pa'], fs, 0.001, 300.).max()),
        Fx_peak_abs_N=float(np.abs(F['Fx_N'][moving]).max()),
        Fx_amplitude_filtered_N=float(np.abs(band(F['Fx_N'], fs, 0.005, 4.)[moving]).max())))
    print('dx = %g m done: %s, %.0f s' % (dx, s['status'], s['wall_time_s']), flush=True)

with open(os.path.join(out, 'sloshing_convergence.csv'), 'w', newline='') as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
ref = min(rows, key=lambda r: r['dx_m'])
print('| dx (mm) | particles | steps | wall time (s) | P1 peak filtered (Pa) | vs finest | '
      '|Fx| amplitude filtered (N) | vs finest | excluded |')
print('|---|---|---|---|---|---|---|---|---|')
for r in rows:
    print('| %g | %d | %d | %.0f | %.0f | %+.1f %% | %.1f | %+.1f %% | %d |' % (
        1e3 * r['dx_m'], r['n_particles'], r['n_steps'], r['wall_time_s'],
        r['P1_peak_filtered_Pa'], 100 * (r['P1_peak_filtered_Pa'] / ref['P1_peak_filtered_Pa'] - 1),
        r['Fx_amplitude_filtered_N'],
        100 * (r['Fx_amplitude_filtered_N'] / ref['Fx_amplitude_filtered_N'] - 1), r['n_excluded']))
