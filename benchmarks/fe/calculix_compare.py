#!/usr/bin/env python3
"""Seiche against CalculiX on the same load-cell mesh, in one run.

The cell of prm/loadcell_static.prm is meshed once (by Seiche, from meshes/s_beam_loadcell.geo
at --mesh-size; its first-order .msh is the mesh both codes solve). Seiche runs its load-cell
static scene on that mesh (one level, the rated load case only, degree 2). The same mesh goes
to CalculiX as second-order straight-sided tetrahedra (C3D10, mid-edge nodes at the edge
midpoints: Seiche's P2 elements on its affine mapping), with the same clamp (every node of
`bottom_load` held), the same rigid coupling (*RIGID BODY of every node of `top_load` to a
reference node at that surface's area centroid, Seiche's reference point) and the same force
on it. Printed for each code: the peak von Mises stress outside the load-introduction zones
(the surfaces' bounding boxes widened by --zone, as Seiche's `Load introduction distance`),
the process wall time and peak resident memory. Seiche's peak is given under both
conventions: per cell at the vertices (its default) and nodal-averaged (the stress tensor
averaged over the cells sharing a vertex, as CalculiX averages its element extrapolations).

CalculiX (Debian's calculix-ccx, `apt-get install calculix-ccx`) is a benchmark-only
dependency. Standard library only.

  calculix_compare.py [--seiche build/seiche] [--ccx ccx] [--mesh-size 0.002]
                      [--force 0,0,1961.33] [--zone 0.002] [--solver AMG-CG|Cholesky]
                      [--threads 2] [--work DIR]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]


def run_measured(command, cwd, env=None):
    """Run a command; return (wall seconds, peak resident bytes of the child, output)."""
    start = time.monotonic()
    log = open(Path(cwd) / (Path(command[0]).name + ".log"), "w")
    child = subprocess.Popen(command, cwd=cwd, env=env, stdout=log, stderr=subprocess.STDOUT)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.monotonic() - start
    log.close()
    output = (Path(cwd) / (Path(command[0]).name + ".log")).read_text()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{command[0]} failed:\n{output[-3000:]}")
    return wall, usage.ru_maxrss * 1024.0, output


def seiche_prm(mesh_size, force, zone, solver):
    text = (SOURCE / "prm" / "loadcell_static.prm").read_text()
    # Only the rated load case.
    text = re.sub(r"subsection Load case [2-9].*?\nend\n", "", text, flags=re.S)
    replace = {
        "Mesh file": str(SOURCE / "meshes" / "s_beam_loadcell.geo"),
        "Mesh size": repr(mesh_size),
        "Mesh size factors": "1",
        "Refinement": "uniform",
        "Write VTU": "false",
        "Load introduction distance": repr(zone),
        "Remote force": ", ".join(repr(f) for f in force),
    }
    for key, value in replace.items():
        text, n = re.subn(rf"set {re.escape(key)} *=.*", f"set {key} = {value}", text, count=1)
        if n != 1:
            sys.exit(f"prm/loadcell_static.prm has no '{key}'")
    text = text.replace("subsection Finite elements\n",
                        f"subsection Finite elements\n  set Solver = {solver}\n", 1)
    return text


def read_msh41(path):
    """Nodes, tetrahedra and the triangles of each physical surface of an ASCII msh 4.1."""
    lines = Path(path).read_text().split("\n")
    i = 0
    names, surface_physicals = {}, {}
    nodes, tets, triangles = {}, [], {}
    while i < len(lines):
        line = lines[i].strip()
        if line == "$PhysicalNames":
            n = int(lines[i + 1])
            for k in range(n):
                dim, tag, name = lines[i + 2 + k].split(maxsplit=2)
                if dim == "2":
                    names[int(tag)] = name.strip('"')
            i += n + 2
        elif line == "$Entities":
            n_points, n_curves, n_surfaces, _ = map(int, lines[i + 1].split())
            first = i + 2 + n_points + n_curves
            for k in range(n_surfaces):
                f = lines[first + k].split()
                n_phys = int(f[7])
                surface_physicals[int(f[0])] = [int(t) for t in f[8:8 + n_phys]]
            i = first + n_surfaces
        elif line == "$Nodes":
            n_blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(n_blocks):
                n = int(lines[i].split()[3])
                tags = [int(lines[i + 1 + k]) for k in range(n)]
                for k in range(n):
                    nodes[tags[k]] = tuple(map(float, lines[i + 1 + n + k].split()[:3]))
                i += 1 + 2 * n
        elif line == "$Elements":
            n_blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(n_blocks):
                dim, entity, kind, n = map(int, lines[i].split())
                rows = [list(map(int, lines[i + 1 + k].split()))[1:] for k in range(n)]
                if kind == 4:
                    tets.extend(rows)
                elif kind == 2:
                    for tag in surface_physicals.get(entity, []):
                        triangles.setdefault(names[tag], []).extend(rows)
                i += 1 + n
        else:
            i += 1
    return nodes, tets, triangles


def write_calculix(path, nodes, tets, triangles, clamp, coupled, force, material):
    """The C3D10 model; returns the node coordinates (mid-edge nodes included) and the sets.
    Numbers are written in at most 20 characters: CalculiX reads every field with f20.0."""
    coords = dict(nodes)
    next_id = max(coords) + 1
    midpoint = {}

    def middle(a, b):
        nonlocal next_id
        key = (min(a, b), max(a, b))
        if key not in midpoint:
            pa, pb = coords[a], coords[b]
            coords[next_id] = tuple(0.5 * (pa[d] + pb[d]) for d in range(3))
            midpoint[key] = next_id
            next_id += 1
        return midpoint[key]

    elements = []
    for t in tets:
        p = [coords[n] for n in t]
        e = [[p[k][d] - p[0][d] for d in range(3)] for k in (1, 2, 3)]
        det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1])
               - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0])
               + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
        a, b, c, d = t if det > 0 else (t[0], t[2], t[1], t[3])
        # C3D10: corners, then edges 1-2, 2-3, 3-1, 1-4, 2-4, 3-4.
        elements.append((a, b, c, d, middle(a, b), middle(b, c), middle(c, a), middle(a, d),
                         middle(b, d), middle(c, d)))

    def surface_nodes(name):
        s = set()
        for a, b, c in triangles[name]:
            s.update((a, b, c, middle(a, b), middle(b, c), middle(c, a)))
        return sorted(s)

    def centroid(name):
        area, moment = 0.0, [0.0, 0.0, 0.0]
        for tri in triangles[name]:
            p = [coords[n] for n in tri]
            u = [p[1][d] - p[0][d] for d in range(3)]
            v = [p[2][d] - p[0][d] for d in range(3)]
            cr = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            A = 0.5 * math.sqrt(sum(x * x for x in cr))
            area += A
            for d in range(3):
                moment[d] += A * (p[0][d] + p[1][d] + p[2][d]) / 3
        return [m / area for m in moment]

    clamp_nodes, coupled_nodes = surface_nodes(clamp), surface_nodes(coupled)
    reference = centroid(coupled)
    ref_node, rot_node = next_id, next_id + 1
    with open(path, "w") as out:
        out.write("*HEADING\nS-beam load cell, same mesh as Seiche (calculix_compare.py)\n*NODE\n")
        for n, p in coords.items():
            out.write(f"{n}, {p[0]:.12e}, {p[1]:.12e}, {p[2]:.12e}\n")
        out.write(f"{ref_node}, {reference[0]:.12e}, {reference[1]:.12e}, {reference[2]:.12e}\n")
        out.write(f"{rot_node}, {reference[0]:.12e}, {reference[1]:.12e}, {reference[2]:.12e}\n")
        out.write("*ELEMENT, TYPE=C3D10, ELSET=EALL\n")
        for k, e in enumerate(elements, start=1):
            out.write(f"{k}, " + ", ".join(map(str, e[:8])) + ",\n" + ", ".join(map(str, e[8:])) + "\n")
        for name, members in (("NCLAMP", clamp_nodes), ("NCOUPLED", coupled_nodes)):
            out.write(f"*NSET, NSET={name}\n")
            for k in range(0, len(members), 12):
                out.write(", ".join(map(str, members[k:k + 12])) + "\n")
        out.write(f"*RIGID BODY, NSET=NCOUPLED, REF NODE={ref_node}, ROT NODE={rot_node}\n")
        out.write(f"*MATERIAL, NAME=STEEL\n*ELASTIC\n{material[0]:.12e}, {material[1]:.12e}\n")
        out.write("*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n")
        out.write("*BOUNDARY\nNCLAMP, 1, 3, 0.\n")
        out.write("*STEP\n*STATIC, SOLVER=SPOOLES\n*CLOAD\n")
        for d in range(3):
            if force[d] != 0:
                out.write(f"{ref_node}, {d + 1}, {force[d]:.12e}\n")
        out.write("*NODE FILE\nU\n*EL FILE\nS\n*END STEP\n")
    return coords, clamp_nodes, coupled_nodes


def frd_stresses(path):
    """Nodal (extrapolated, averaged) stresses of the last STRESS block of a .frd."""
    stresses, inside = {}, False
    with open(path) as frd:
        for line in frd:
            if line.startswith(" -4"):
                inside = line.split()[1] == "STRESS"
                if inside:
                    stresses = {}
            elif inside and line.startswith(" -1"):
                node = int(line[3:13])
                stresses[node] = [float(line[13 + 12 * k:25 + 12 * k]) for k in range(6)]
            elif line.startswith(" -3"):
                inside = False
    return stresses


def von_mises(s):
    xx, yy, zz, xy, yz, zx = s
    return math.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2)
                     + 3 * (xy * xy + yz * yz + zx * zx))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seiche", default=str(SOURCE / "build" / "seiche"))
    parser.add_argument("--ccx", default="ccx")
    parser.add_argument("--mesh-size", type=float, default=0.002)
    parser.add_argument("--force", default="0,0,1961.33")
    parser.add_argument("--zone", type=float, default=0.002)
    parser.add_argument("--solver", default="AMG-CG", choices=["AMG-CG", "Cholesky"])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--work", default="calculix_compare")
    args = parser.parse_args()
    force = [float(f) for f in args.force.split(",")]
    args.seiche = str(Path(args.seiche).resolve())
    work = Path(args.work).resolve()
    (work / "seiche").mkdir(parents=True, exist_ok=True)
    (work / "ccx").mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS=str(args.threads),
               CCX_NPROC_EQUATION_SOLVER=str(args.threads), CCX_NPROC_STIFFNESS=str(args.threads))

    prm = work / "seiche" / "cell.prm"
    prm.write_text(seiche_prm(args.mesh_size, force, args.zone, args.solver))
    seiche_wall, seiche_rss, _ = run_measured(
        [args.seiche, str(prm), "--output", str(work / "seiche" / "out"), "--overwrite"],
        work / "seiche", env)
    summary = json.loads((work / "seiche" / "out" / "summary.json").read_text())
    case = summary["load_cases"][0]

    nodes, tets, triangles = read_msh41(work / "seiche" / "out" / "mesh_level_0.msh")
    material = (198.5e9, 0.294)
    prm_text = prm.read_text()
    for key, index in (("Young's modulus", 0), ("Poisson's ratio", 1)):
        m = re.search(rf"set {re.escape(key)} *= *([^\s#]+)", prm_text)
        material = tuple(float(m.group(1)) if k == index else material[k] for k in range(2))
    coords, clamp_nodes, coupled_nodes = write_calculix(
        work / "ccx" / "cell.inp", nodes, tets, triangles, "bottom_load", "top_load", force, material)
    ccx_wall, ccx_rss, ccx_log = run_measured([args.ccx, "-i", "cell"], work / "ccx", env)
    stresses = frd_stresses(work / "ccx" / "cell.frd")

    # The load-introduction zones: Seiche's, from the surfaces' vertices (corner nodes).
    boxes = []
    for members in (clamp_nodes, coupled_nodes):
        corner = [coords[n] for n in members if n in nodes]
        boxes.append(([min(p[d] for p in corner) - args.zone for d in range(3)],
                      [max(p[d] for p in corner) + args.zone for d in range(3)]))

    def in_zone(p):
        return any(all(lo[d] <= p[d] <= hi[d] for d in range(3)) for lo, hi in boxes)

    peak, where, peak_vertex = 0.0, None, 0.0
    for n, s in stresses.items():
        if n in coords and not in_zone(coords[n]):
            vm = von_mises(s)
            if vm > peak:
                peak, where = vm, coords[n]
            if n in nodes:
                peak_vertex = max(peak_vertex, vm)

    per_cell = case["max_von_mises_Pa"]
    averaged = case["max_von_mises_nodal_average_Pa"]
    n_dofs = summary["n_dofs"]
    print(f"mesh: {len(tets)} tetrahedra, {len(nodes)} vertices, {len(coords)} nodes "
          f"(Seiche {n_dofs} DoFs, degree {summary['finite_element_degree']}); "
          f"load {force} N on top_load, bottom_load clamped, zones {args.zone} m")
    print(f"{'code':28s} {'peak σ_vm (MPa)':>16s} {'wall (s)':>9s} {'peak RSS (GB)':>14s}")
    print(f"{'Seiche, per cell (default)':28s} {per_cell / 1e6:16.3f} {seiche_wall:9.1f} "
          f"{seiche_rss / 1e9:14.2f}")
    print(f"{'Seiche, nodal average':28s} {averaged / 1e6:16.3f}")
    print(f"{'CalculiX, nodal average':28s} {peak / 1e6:16.3f} {ccx_wall:9.1f} {ccx_rss / 1e9:14.2f}")
    print(f"{'CalculiX, at vertices only':28s} {peak_vertex / 1e6:16.3f}")
    print(f"CalculiX peak at ({', '.join(f'{1e3 * x:.2f}' for x in where)}) mm; Seiche's at "
          f"({', '.join(f'{1e3 * x:.2f}' for x in case['max_von_mises_location_m'])}) mm")
    print(f"nodal-averaged peaks: Seiche / CalculiX − 1 = {100 * (averaged / peak - 1):+.2f} %; "
          f"wall: CalculiX / Seiche = {ccx_wall / seiche_wall:.2f}")
    result = {"dofs": n_dofs, "tetrahedra": len(tets),
              "seiche": {"peak_per_cell_Pa": per_cell, "peak_nodal_average_Pa": averaged,
                         "wall_s": seiche_wall, "peak_rss_bytes": seiche_rss,
                         "fe_timing_s": summary["timing_s"]},
              "calculix": {"peak_nodal_average_Pa": peak, "peak_vertices_Pa": peak_vertex,
                           "wall_s": ccx_wall, "peak_rss_bytes": ccx_rss}}
    (work / "comparison.json").write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
