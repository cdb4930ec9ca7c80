#!/usr/bin/python3
"""Run time against error of the coupled 2-D scene: the main scene at several particle
spacings Δx, multibody steps Δt_mbd (window = step) and exchange intervals H (at the default
Δt_mbd); per run the peak mean(F1, F3) axial force (raw, and the amplitude of its dynamic part
band-passed 0.005–4 Hz as the paper filters it, postprocess/filter_series.py), the P1 peak, the
peak hot-spot von Mises, the fluid run's wall time and the load average when it started, written after every run as
benchmark.csv and benchmark.md in the output folder, with each figure's change against the
finest run of its series. Runs whose summary.json exists for the same case.prm are reused, so
an interrupted series resumes. The solid comparison and the band's companions are off.

Usage: /usr/bin/python3 benchmarks/coupling/run_benchmark.py SEICHE OUT_DIR [--periods N]
       [--spacings 0.016,0.008,0.004] [--steps 1e-3,5e-4,2e-3] [--intervals 1e-3,2e-3,5e-3]
       [--cells rigid|superelement] [--superelement FILE] [--prm prm/platform_fluid.prm]
The 2-D cost grows as Δx⁻³ (particles Δx⁻², SPH steps Δx⁻¹): 8 mm costs about 8× the 16 mm run,
4 mm about 64×."""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "postprocess"))
from filter_series import FORCE_BAND, band_pass, read_csv, uniform  # noqa: E402

KEYS = ["case", "series", "Particle spacing", "Multibody time step", "Exchange interval",
        "Periods", "n_particles", "simulated_s", "peak_mean_F1_F3_N",
        "filtered_mean_F1_F3_amplitude_N", "P1_peak_Pa", "peak_von_mises_Pa",
        "change_mean_F1_F3", "change_filtered_F1_F3", "change_P1", "change_von_mises",
        "fluid_wall_time_s", "load_average"]


def filtered_amplitude(run, motion_start, until=np.inf):
    """Largest |band-passed mean(F1, F3)| after the start of motion (the dynamic part only),
    of the series up to `until`."""
    header, data = read_csv(run / "loadcells.csv")
    data = data[data[:, 0] <= until]
    mean = 0.5 * (data[:, header.index("F1_N")] + data[:, header.index("F3_N")])
    t, v = uniform(data[:, 0], mean[:, None], 1000.0)
    return float(np.abs(band_pass(v, 1000.0, FORCE_BAND)[t >= motion_start, 0]).max())


def run_case(a, base, name, series, changes):
    text = base
    for entry, value in changes.items():
        text, n = re.subn(rf"(set {re.escape(entry)}\s*=).*", rf"\g<1> {value}", text, count=1)
        if n != 1:
            raise SystemExit(f"entry {entry} not found in {a.prm}")
    case = a.out / name
    case.mkdir(parents=True, exist_ok=True)
    prm = case / "case.prm"
    summary = case / "run" / "summary.json"
    load = os.getloadavg()[0]
    if not (summary.exists() and prm.exists() and prm.read_text() == text):
        prm.write_text(text)
        with open(case / "log.txt", "w") as log:
            subprocess.run([a.seiche, str(prm), "--output", str(case / "run"), "--overwrite"],
                           check=True, stdin=subprocess.DEVNULL, stdout=log, stderr=log)
        (case / "load_average.txt").write_text(f"{load:.2f}\n")
    else:
        load = float((case / "load_average.txt").read_text()) if (case / "load_average.txt").exists() else float("nan")
    s = json.loads(summary.read_text())
    return {"case": name, "series": series, **changes,
            "simulated_s": s["motion_start_s"] + (float(changes["Periods"]) + 1) * s["period_s"],
            "peak_mean_F1_F3_N": s["peak_mean_F1_F3_N"],
            "filtered_mean_F1_F3_amplitude_N": filtered_amplitude(case / "run", s["motion_start_s"]),
            "P1_peak_Pa": s["P1_peak_Pa"],
            "peak_von_mises_Pa": s["peak_von_mises_fluid_Pa"],
            "design_stress_Pa": s.get("design_stress_Pa", float("nan")),
            "period_peak_mean_fluid_Pa": s.get("period_peak_mean_fluid_Pa", float("nan")),
            "period_peak_mean_low_passed_fluid_Pa":
                s.get("period_peak_mean_low_passed_fluid_Pa", float("nan")),
            "peak_axial_force_N": s.get("peak_axial_force_N", float("nan")),
            "peak_side_force_N": s.get("peak_side_force_N", float("nan")),
            "fluid_wall_time_s": s["fluid_wall_time_s"], "n_particles": s["n_particles"],
            "load_average": f"{load:.1f}"}


def finest_key(series):
    return {"dx": "Particle spacing", "dt": "Multibody time step", "H": "Exchange interval"}[series]


def write_tables(out, rows):
    for series in {r["series"] for r in rows}:
        group = [r for r in rows if r["series"] == series]
        ref = min(group, key=lambda r: float(r[finest_key(series)]))
        for r in group:
            for key, col in [("peak_mean_F1_F3_N", "change_mean_F1_F3"),
                             ("filtered_mean_F1_F3_amplitude_N", "change_filtered_F1_F3"),
                             ("P1_peak_Pa", "change_P1"),
                             ("peak_von_mises_Pa", "change_von_mises")]:
                r[col] = f"{r[key] / ref[key] - 1:+.4f}"
    with open(out / "benchmark.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=KEYS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)

    def fmt(v):
        return f"{v:.4g}" if isinstance(v, float) else str(v)
    lines = ["| " + " | ".join(KEYS) + " |", "|" + "---|" * len(KEYS)]
    lines += ["| " + " | ".join(fmt(r.get(k, "")) for k in KEYS) + " |" for r in rows]
    (out / "benchmark.md").write_text("\n".join(lines) + "\n")
    return lines


def scene_arguments(periods):
    """The arguments of every coupled benchmark script (this one and round_off_scatter.py)."""
    p = argparse.ArgumentParser()
    p.add_argument("seiche")
    p.add_argument("out", type=Path)
    p.add_argument("--prm", type=Path, default=ROOT / "prm" / "platform_fluid.prm")
    p.add_argument("--periods", default=periods)
    p.add_argument("--cells", default="rigid", choices=["rigid", "superelement"])
    p.add_argument("--superelement", default="", help="absolute path of the superelement file")
    p.add_argument("--set", action="append", default=[], metavar="ENTRY=VALUE",
                   help="a further .prm entry for every run (repeatable), e.g. "
                        "'Rig damping ratio=0.008'")
    return p


def benchmark_settings(a, base):
    """Settings of every benchmark run: no particle or rig output, only the fluid case, no
    band companions, the chosen cells."""
    common = {"Periods": a.periods, "Particle output interval": "0", "Rig VTU interval": "0",
              "Solid filler comparison": "false", "Band spacing ratio": "0",
              "Band time step ratio": "0", "Band time step spacing": "run", "Model": a.cells}
    if "set Band round-off runs" in base:  # older .prm files lack it
        common["Band round-off runs"] = "0"
    if a.cells == "superelement":
        common["Superelement file"] = str(Path(a.superelement).resolve())
        if "set Reduction parameter file" in base:  # the given file is used as it is
            common["Reduction parameter file"] = ""
    for item in a.set:
        entry, _, value = item.partition("=")
        common[entry.strip()] = value.strip()
    return common


def main():
    p = scene_arguments("5")
    p.add_argument("--spacings", default="0.016,0.008,0.004")
    p.add_argument("--steps", default="1e-3,5e-4,2e-3")
    p.add_argument("--intervals", default="1e-3,2e-3,5e-3")
    a = p.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    base = a.prm.read_text()
    common = benchmark_settings(a, base)
    dx0 = re.search(r"set Particle spacing\s*=\s*(\S+)", base).group(1)
    cases = [("dx", {"Particle spacing": dx}) for dx in a.spacings.split(",") if dx]
    # The probe rows cannot be closer than one multibody step (the peaks use every step).
    cases += [("dt", {"Particle spacing": dx0, "Multibody time step": dt, "Exchange interval": dt,
                      **({"Probe interval": dt} if float(dt) > 1e-3 else {})})
              for dt in a.steps.split(",") if dt]
    cases += [("H", {"Particle spacing": dx0, "Multibody time step": "1e-3", "Exchange interval": h})
              for h in a.intervals.split(",") if h]
    rows = []
    for series, changes in cases:
        full = {**common, "Multibody time step": "1e-3", "Exchange interval": "1e-3", **changes}
        # One folder per parameter set: a run shared by two series is run once.
        name = (f"dx{full['Particle spacing']}_dt{full['Multibody time step']}"
                f"_H{full['Exchange interval']}_T{a.periods}")
        try:
            rows.append(run_case(a, base, name, series, full))
        except subprocess.CalledProcessError as e:
            print(f"{name}: failed ({e}); see {a.out / name / 'log.txt'}")
            continue
        lines = write_tables(a.out, rows)
        print(lines[-1], flush=True)


if __name__ == "__main__":
    main()
