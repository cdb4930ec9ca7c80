#!/usr/bin/python3
"""Run time against error for the prescribed resonant sway (doc/validation.md §1): the 2-D scene
prm/sloshing_prescribed_2d.prm at several particle spacings, with the P1 peak and the fluid
force amplitude on the tank and the wall time of each run.

  sloshing_convergence.py SEICHE_BINARY OUTPUT_DIR DX [DX ...] [--until T] [--fluid NAME=VALUE ...]
  (DX in m)

Filters as in the paper (doc/validation.md §1): pressure band-pass 0.001-300 Hz, force 0.005-4 Hz,
2nd-order Butterworth, zero phase (sosfiltfilt), on the 1 kHz probe series. No analytic value
exists at resonance: differences are stated against the finest spacing run.
A completed run already in OUTPUT_DIR/dx_DX is reused. With --until T nothing is run: the series
the runs have written so far (a run stopped before its end, too long for the session) are
compared over the common window t <= T, the filters applied to that window. Each --fluid sets
an entry of the .prm's Fluid subsection (e.g. --fluid "Wall boundary=DBC"), in every run.
Writes OUTPUT_DIR/sloshing_convergence.csv (with --until: sloshing_window_T.csv) and prints a
Markdown table."""
import csv, json, os, re, subprocess, sys
import numpy as np
from scipy.signal import butter, sosfiltfilt

args = sys.argv[1:]
until = float(args[args.index('--until') + 1]) if '--until' in args else None
if until is not None:
    del args[args.index('--until'):args.index('--until') + 2]
fluid = []
while '--fluid' in args:
    k = args.index('--fluid')
    name, value = args[k + 1].split('=', 1)
    fluid.append((name.strip(), value.strip()))
    del args[k:k + 2]
binary, out, spacings = args[0], args[1], [float(s) for s in args[2:]]
here = os.path.dirname(os.path.abspath(__file__))
base = open(os.path.join(here, '..', '..', 'prm', 'sloshing_prescribed_2d.prm')).read()
for name, value in fluid:
    entry = r'(?m)^(\s*)set %s\s*=.*$' % re.escape(name)
    if re.search(entry, base):
        base = re.sub(entry, lambda m: '%sset %s = %s' % (m.group(1), name, value), base)
    else:
        base = re.sub(r'(?m)^subsection Fluid$', 'subsection Fluid\n  set %s = %s' % (name, value), base, count=1)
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
    finished = os.path.exists(done) and json.load(open(done)).get('status') == 'completed'
    if until is None and not finished:
        with open(run + '.log', 'w') as log:
            subprocess.run([binary, run + '.prm', '--output', run, '--overwrite'], stdout=log,
                           stderr=subprocess.STDOUT)
    p = np.genfromtxt(os.path.join(run, 'probes.csv'), delimiter=',', names=True)
    F = np.genfromtxt(os.path.join(run, 'tank_force.csv'), delimiter=',', names=True)
    if until is not None:
        if p['time_s'][-1] < until - 1e-3 or F['time_s'][-1] < until - 1e-3:
            raise SystemExit('dx = %g m has reached only t = %g s' % (dx, min(p['time_s'][-1], F['time_s'][-1])))
        p, F = p[p['time_s'] <= until], F[F['time_s'] <= until]
        # What the summary of an unfinished run would say, from its .prm and series.
        rest = float(re.search(r'set Rest time\s*=\s*(\S+)', prm).group(1))
        s = dict(n_particles=0, n_steps=0, simulated_time_s=float(F['time_s'][-1]),
                 status='window', wall_time_s=float('nan'), particle_steps_per_s=float('nan'),
                 threads=0, motion_start_time_s=rest, n_excluded_particles=-1)
        if finished:
            s.update({k: v for k, v in json.load(open(done)).items() if k in ('n_particles', 'threads')})
    else:
        s = json.load(open(done))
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

name = 'sloshing_convergence.csv' if until is None else 'sloshing_window_%g.csv' % until
with open(os.path.join(out, name), 'w', newline='') as f:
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
