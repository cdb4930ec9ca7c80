#!/usr/bin/python3
"""The coupled benchmark's figures over a common window [0, UNTIL] of simulated time, from the
series a run has written so far (loadcells.csv, hotspots.csv, probes.csv are written as the run
goes): for a run stopped before its end (too long for the session, or killed), compared with
finished runs over the same window. Per run: the peak mean(F1, F3) (raw) and its time, the
band-passed (0.005–4 Hz, the paper's) amplitude of mean(F1, F3) after the start of motion, the
P1 peak and the peak hot-spot von Mises with its time.

Usage: /usr/bin/python3 benchmarks/coupling/same_window.py UNTIL_S MOTION_START_S RUN_DIR [RUN_DIR ...]
(RUN_DIR: the folder holding loadcells.csv; MOTION_START_S: settling excluded, the rest time
of the .prm, as the runs' time axis starts after settling)."""
import sys
from pathlib import Path

import numpy as np

from run_benchmark import filtered_amplitude, read_csv


def window(run, name, until):
    header, data = read_csv(run / name)
    return header, data[data[:, 0] <= until]


def main():
    until, motion_start = float(sys.argv[1]), float(sys.argv[2])
    print(f"| run | reached (s) | peak mean(F1, F3) (N) | at (s) | band-passed amplitude (N) | "
          f"P1 peak (kPa) | peak von Mises (MPa) | at (s) |\n|---|---|---|---|---|---|---|---|")
    for run in map(Path, sys.argv[3:]):
        h, f = window(run, "loadcells.csv", until)
        mean = 0.5 * (f[:, h.index("F1_N")] + f[:, h.index("F3_N")])
        k = int(np.argmax(np.abs(mean)))
        _, p = window(run, "probes.csv", until)
        _, s = window(run, "hotspots.csv", until)
        vm = s[:, 1:].max(axis=1)
        j = int(np.argmax(vm))
        amplitude = filtered_amplitude(run, motion_start, until)
        print(f"| {run.parent.name} | {f[-1, 0]:.3f} | {abs(mean[k]):.1f} | {f[k, 0]:.3f} | "
              f"{amplitude:.1f} | {p[:, 1].max() / 1e3:.1f} | {vm[j] / 1e6:.2f} | {s[j, 0]:.3f} |")


if __name__ == "__main__":
    main()
