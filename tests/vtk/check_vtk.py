#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""VTK output read back by an independent reader (Debian's python3-meshio): the files of
VTKRecorder and of sudodem-run --vtk parse, hold the arrays docs/visualisation.md lists,
their values equal the state (sudodem-run --dump-final, 17 digits) to float32 rounding, the
surfaces of superellipsoids lie on their inside-outside function within the tessellation's
stated tolerance, a resumed series has no gap or duplicate, and the progress line appears
when stderr is a file.

Usage: check_vtk.py --run SUDODEM_RUN --scene SCENE --work DIR
Exit status 77 (ctest: skipped) without meshio."""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys

try:
    import meshio
    import numpy as np
except ImportError as e:  # pragma: no cover
    print(f"skipped: {e} (install python3-meshio)")
    sys.exit(77)

# The radial gap sudodem/SurfaceMesh.hpp states at the default resolution (4 % for the
# most blocky and pointed of the shapes measured), and float32 rounding of the points of
# bodies at ~0.1 m (a few 1e-8 m, i.e. relative 1e-6 of the size; F is a power ~3 of it).
SURFACE_GAP = 0.04
F_ROUNDING = 1e-4

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(args, **kw):
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        print(" ".join(args), "\n", r.stdout, r.stderr)
        sys.exit(1)
    return r


def dump_state(path):
    """id -> (pos, vel, ori wxyz, angVel) from --dump-final."""
    out = {}
    for line in open(path):
        v = line.split()
        if not v:
            continue
        x = [float(t) for t in v[1:]]
        out[int(v[0])] = (np.array(x[0:3]), np.array(x[3:6]), np.array(x[6:10]), np.array(x[10:13]))
    return out


def rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def inside(shape, p):
    """The superquadric plugin's inside-outside function (plugins/superquadric/Superquadrics.cpp)."""
    rx, ry, rz, e1, e2 = shape["rx"], shape["ry"], shape["rz"], shape["eps1"], shape["eps2"]
    xy = np.abs(p[:, 0] / rx) ** (2 / e1) + np.abs(p[:, 1] / ry) ** (2 / e1)
    return xy ** (e1 / e2) + np.abs(p[:, 2] / rz) ** (2 / e2)


def series(pvd):
    return re.findall(r'timestep="([^"]*)"[^>]*file="([^"]*)"', open(pvd).read())


def close32(a, b, what):
    """Equal to float32 rounding of b."""
    a = np.asarray(a, dtype=np.float64)
    b32 = np.asarray(b, dtype=np.float32).astype(np.float64)
    check(a.shape == b32.shape and np.array_equal(a, b32), f"{what}: {a} != float32({b})")


def check_state(final_dir, iters, scene, state):
    bodies = scene["bodies"]
    particles = meshio.read(os.path.join(final_dir, f"final-particles-{iters:09d}.vtu"))
    grains = [i for i, b in enumerate(bodies) if b["shape"]["type"] != "Wall"]
    check(len(particles.points) == len(grains), f"particles: {len(particles.points)} points, want {len(grains)}")
    for name in ["id", "material", "radius", "halfExtents", "velocity", "angVel", "orientation_wxyz", "force",
                 "coordination"]:
        check(name in particles.point_data, f"particles: no array {name}")
    ids = list(particles.point_data["id"].astype(int).ravel())
    check(ids == grains, f"particles: ids {ids}, want {grains}")
    mats = [m["label"] for m in scene["materials"]]
    for k, i in enumerate(ids):
        pos, vel, ori, angvel = state[i]
        close32(particles.points[k], pos, f"particle {i} position")
        close32(particles.point_data["velocity"][k], vel, f"particle {i} velocity")
        close32(particles.point_data["angVel"][k], angvel, f"particle {i} angVel")
        close32(particles.point_data["orientation_wxyz"][k], ori, f"particle {i} orientation")
        check(int(particles.point_data["material"][k]) == mats.index(bodies[i]["material"]), f"particle {i} material")
        s = bodies[i]["shape"]
        close32(particles.point_data["halfExtents"][k], [s["rx"], s["ry"], s["rz"]], f"particle {i} halfExtents")
        r = float(particles.point_data["radius"][k])
        check(max(s["rx"], s["ry"], s["rz"]) <= r * (1 + 1e-6) <= math.sqrt(3) * max(s["rx"], s["ry"], s["rz"]),
              f"particle {i} radius {r}")

    # Surfaces: every vertex on F = 1, every triangle inside and within the stated gap.
    surf = meshio.read(os.path.join(final_dir, f"final-surfaces-{iters:09d}.vtu"))
    tri = surf.cells_dict["triangle"]
    cid = surf.cell_data["id"][0].astype(int).ravel()
    check(sorted(set(cid)) == grains, f"surfaces: bodies {sorted(set(cid))}, want {grains}")
    for i in grains:
        pos, _, ori, _ = state[i]
        t = tri[cid == i]
        R = rotation(ori)
        local = (surf.points.astype(np.float64) - pos) @ R  # rows: R^T (x - pos)
        v = np.unique(t.ravel())
        F = inside(bodies[i]["shape"], local[v])
        check(np.max(np.abs(F - 1)) < F_ROUNDING, f"body {i}: vertices off the surface, |F - 1| up to {np.max(np.abs(F - 1))}")
        cent = local[t].mean(axis=1)
        Fc = inside(bodies[i]["shape"], cent)
        gap = 1 - Fc ** (bodies[i]["shape"]["eps2"] / 2)
        check(np.max(Fc) < 1 + F_ROUNDING, f"body {i}: a triangle outside the shape (F {np.max(Fc)})")
        check(np.max(gap) < SURFACE_GAP, f"body {i}: a triangle {np.max(gap):.4f} inside the surface (stated {SURFACE_GAP})")

    # Walls: one rectangle per wall in its plane, reaching over every particle.
    walls = meshio.read(os.path.join(final_dir, f"final-walls-{iters:09d}.vtu"))
    wall_ids = [i for i, b in enumerate(bodies) if b["shape"]["type"] == "Wall"]
    check(len(walls.cells_dict["quad"]) == len(wall_ids), "walls: one quad per wall")
    for k, i in enumerate(wall_ids):
        axis = bodies[i]["shape"]["axis"]
        corners = walls.points[walls.cells_dict["quad"][k]]
        check(np.allclose(corners[:, axis], bodies[i]["pos"][axis]), f"wall {i}: not in its plane")
        for g in grains:
            p = state[g][0]
            for a in range(3):
                if a != axis:
                    check(corners[:, a].min() <= p[a] <= corners[:, a].max(), f"wall {i} does not reach over body {g}")

    # Contacts: lines whose ends agree with the particles' coordination numbers.
    contacts = meshio.read(os.path.join(final_dir, f"final-contacts-{iters:09d}.vtu"))
    lines = contacts.cells_dict.get("line", np.zeros((0, 2)))
    for name in ["id1", "id2", "normalForce", "shearForce"]:
        check(name in contacts.cell_data, f"contacts: no array {name}")
    id1 = contacts.cell_data["id1"][0].astype(int).ravel()
    id2 = contacts.cell_data["id2"][0].astype(int).ravel()
    check(len(lines) > 0, "contacts: none at the end (the test scene should have some)")
    for k, i in enumerate(ids):
        n = int(np.sum(id1 == i) + np.sum(id2 == i))
        check(n == int(particles.point_data["coordination"][k]), f"body {i}: {n} contact lines, coordination differs")
    for c in range(len(lines)):
        for end, b in ((0, id1[c]), (1, id2[c])):
            if b in state and bodies[b]["shape"]["type"] != "Wall":
                close32(contacts.points[lines[c][end]], state[b][0], f"contact {c}: end {end} at body {b}")
        fn = contacts.cell_data["normalForce"][0][c]
        check(np.linalg.norm(fn) > 0, f"contact {c}: no normal force")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    scene = json.load(open(a.scene))
    steps = scene["run"]["iterations"]
    period = scene["engines"][-1]["iterPeriod"]
    base = scene["engines"][-1]["fileBase"]

    # 1. An uninterrupted run with a checkpoint half way, --vtk and the progress line
    # (stderr is a file here).
    at = steps // 2 + 100
    doc = dict(scene)
    doc["engines"] = scene["engines"] + [{"type": "ActionRunner", "iterPeriod": at,
                                          "actions": [{"type": "Checkpoint", "file": "ckpt-{iter}.sdck"}]}]
    scene_file = os.path.join(a.work, "scene.json")
    json.dump(doc, open(scene_file, "w"))
    out_a = os.path.join(a.work, "a")
    final = os.path.join(a.work, "final")
    err_file = os.path.join(a.work, "stderr.txt")
    with open(err_file, "w") as err:
        r = subprocess.run([a.run, scene_file, "--out", out_a, "--vtk", final, "--dump-final",
                            os.path.join(a.work, "a.txt"), "--progress", "0.001"], stdout=subprocess.PIPE,
                           stderr=err, text=True)
    log = open(err_file).read()
    if r.returncode != 0:
        print(log)
        sys.exit(1)
    check(re.search(r"info: step \d+ of \d+ \([\d.]+%\), t = [\d.e+-]+ s, [\d.e+]+ particle-steps/s, ETA", log),
          "no progress line in stderr:\n" + log)

    # 2. The state in the files.
    check_state(final, steps, scene, dump_state(os.path.join(a.work, "a.txt")))
    for kind in ["particles", "surfaces", "walls", "contacts"]:
        check(len(series(os.path.join(final, f"final-{kind}.pvd"))) == 1, f"--vtk: final-{kind}.pvd holds one step")

    # 3. The series of the run: every period from step 0, once, each file there.
    want = [f"{os.path.basename(base)}-particles-{i:09d}.vtu" for i in range(0, steps, period)]
    pvd_a = os.path.join(out_a, base + "-particles.pvd")
    got = [f for _, f in series(pvd_a)]
    check(got == want, f"series {got}, want {want}")
    for f in got:
        check(os.path.exists(os.path.join(os.path.dirname(pvd_a), f)), f"series names a missing {f}")

    # 4. Resumed from the checkpoint in a copy of the output: the same series, no gap or
    # duplicate, and the same bytes in the last step's files (the run is bit-identical).
    out_b = os.path.join(a.work, "b")
    shutil.copytree(out_a, out_b)
    ckpt = os.path.join(out_b, f"ckpt-{at + 1}.sdck")
    check(os.path.exists(ckpt), f"no checkpoint {ckpt}")
    run([a.run, "-q", "--resume", ckpt, "--out", out_b])
    for kind in ["particles", "surfaces", "walls", "contacts"]:
        sa = series(os.path.join(out_a, base + f"-{kind}.pvd"))
        sb = series(os.path.join(out_b, base + f"-{kind}.pvd"))
        check(sa == sb, f"resumed {kind} series differs:\n{sa}\n{sb}")
        last = os.path.join(base + f"-{kind}-{(steps - 1) // period * period:09d}.vtu")
        check(open(os.path.join(out_a, last), "rb").read() == open(os.path.join(out_b, last), "rb").read(),
              f"resumed {last} differs")

    # 5. A resumed series that had gone past the checkpoint (the copy kept the later
    # steps' entries) was cut back, not appended to: shown by 4. A run's own series
    # parses as a whole.
    for _, f in series(pvd_a):
        meshio.read(os.path.join(os.path.dirname(pvd_a), f))

    if failures:
        print(f"{len(failures)} failure(s)")
        sys.exit(1)
    print("VTK output OK")


if __name__ == "__main__":
    main()
