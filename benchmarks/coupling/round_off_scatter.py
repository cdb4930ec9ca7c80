#!/usr/bin/python3
"""Round-off scatter of the coupled 2-D scene's peaks: the same shortened main scene
run several times with its fluid domain (the bounding box of the cell-linked list, far from any
particle) moved by fractions of Δx. The physics is unchanged; only which particles share a cell,
and so the order of the floating-point sums, differs. The spread of the peak mean(F1, F3), the
P1 peak and the peak von Mises over these runs is the floor below which a resolution change
(the uncertainty band's Δx and Δt_mbd companions) cannot be told from round-off in this chaotic
flow (the band-passed force amplitude shows how little the sloshing itself moves). Writes
scatter.csv and prints a Markdown table with mean, sample standard deviation and
range (relative to the mean).

Usage: /usr/bin/python3 benchmarks/coupling/round_off_scatter.py SEICHE OUT_DIR [--spacing 0.016]
       [--shifts 5] [--periods 1] [--cells rigid|superelement] [--superelement FILE]
       [--set 'ENTRY=VALUE' ...]"""
import csv
import re
import statistics

from run_benchmark import benchmark_settings, run_case, scene_arguments

# Box of the tank frame that holds the tank and its walls at every sway position (A = 0.087 m).
DOMAIN = (-0.75, -0.25, -0.2, 0.75, 0.25, 0.75)
# The raw extreme, and the statistics a verdict may judge instead (per-period mean, raw and
# low-passed below the first rig mode; the Gumbel return level for the run's duration), and the
# cells' peak axial and side forces, which the ratings judge.
FIGURES = ["peak_mean_F1_F3_N", "filtered_mean_F1_F3_amplitude_N", "P1_peak_Pa",
           "peak_von_mises_Pa", "period_peak_mean_fluid_Pa",
           "period_peak_mean_low_passed_fluid_Pa", "design_stress_Pa", "peak_axial_force_N",
           "peak_side_force_N"]


def main():
    p = scene_arguments("1")
    p.add_argument("--spacing", default="0.016")
    p.add_argument("--shifts", type=int, default=5)
    a = p.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    base = a.prm.read_text()
    common = {**benchmark_settings(a, base), "Particle spacing": a.spacing}
    rows = []
    for k in range(a.shifts):
        # Shifts of k Δx / (shifts + 2): never a whole cell, so each run sorts differently.
        s = k * float(a.spacing) / (a.shifts + 2)
        box = [DOMAIN[0] - s, DOMAIN[1], DOMAIN[2] - s, DOMAIN[3], DOMAIN[4], DOMAIN[5]]
        changes = {**common, "Fluid domain": ", ".join(f"{v:.6f}" for v in box)}
        tag = "".join("_" + re.sub(r"[^A-Za-z0-9.]+", "", x) for x in a.set)
        name = f"dx{a.spacing}_shift{k}_T{a.periods}_{a.cells}{tag}"
        rows.append({"shift_m": s, **run_case(a, base, name, "scatter", changes)})
        print(f"{name}: " + ", ".join(f"{f} {rows[-1][f]:.5g}" for f in FIGURES), flush=True)
    with open(a.out / "scatter.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["shift_m", "n_particles", *FIGURES, "fluid_wall_time_s",
                                          "load_average"], extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    print(f"\nΔx = {a.spacing} m, {a.cells} cells, {len(rows)} runs\n")
    print("| figure | mean | std / mean | (max − min) / mean |\n|---|---|---|---|")
    for f in FIGURES:
        v = [r[f] for r in rows]
        mean = statistics.fmean(v)
        std = statistics.stdev(v) if len(v) > 1 else 0.
        print(f"| {f} | {mean:.5g} | {std / mean:.4f} | {(max(v) - min(v)) / mean:.4f} |")


if __name__ == "__main__":
    main()
