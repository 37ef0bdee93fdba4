#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The `make bench` driver: SudoDEM-NG against YADE, LAMMPS and LIGGGHTS, interleaved.

Runs every configuration in ROUNDS rounds; within a round every code runs each scene
once, one after the other (ours, yade, lammps, liggghts), so that all codes see the
same phase of the host's speed. Prints a Markdown report on stdout (progress and the
output of failed runs on stderr):

- per (scene, code, threads): median and spread (min-max) of particle-steps/s over the
  rounds, contacts per particle at the end of the run, peak memory per particle;
- the ratio of ours to each peer as the median of the per-round ratios (both measured in
  the same round);
- a busy-core stage (one core kept busy by a spinning shell while ours runs with 1 and N
  threads), a million-sphere stage (peak memory), and the aspherical bench scenes against
  SudoDEM's stored figures with a LAMMPS run in the same round as the host-speed probe.

Knobs are environment variables; see scenes/bench/README.md ("make bench") or the
CONFIG section below. BENCH_QUICK=1 checks the driver in about a minute.
No test asserts a time: the driver only measures and reports.
"""

import contextlib
import io
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BENCH = os.path.join("scenes", "bench")

# ---------------------------------------------------------------- configuration


def env(name, default):
    v = os.environ.get(name)
    return default if v is None else v


def env_flag(name, default):
    v = os.environ.get(name)
    if v is None:
        return default
    return v.strip().lower() not in ("", "0", "no", "off", "false")


def positive_int(name, text):
    if not re.fullmatch(r"[1-9][0-9]*", text.strip()):
        sys.exit("%s: '%s' is not a positive integer" % (name, text))
    return int(text)


QUICK = env_flag("BENCH_QUICK", False)
NPROC = os.cpu_count() or 1
SUDODEM_RUN = env("SUDODEM_RUN", os.path.join("build", "bin", "sudodem-run"))
YADE = env("YADE", "yade")
LMP = env("LMP", "lmp")
LIGGGHTS = env("LIGGGHTS", "liggghts")
TIME = env("TIME_CMD", "/usr/bin/time")

ROUNDS = positive_int("ROUNDS", env("ROUNDS", env("REPEAT", "2" if QUICK else "3")))
CODES = env("CODES", "ours yade lammps liggghts").split()
for c in CODES:
    if c not in ("ours", "yade", "lammps", "liggghts"):
        sys.exit("CODES: unknown code '%s' (use ours yade lammps liggghts)" % c)
default_threads = "1" if NPROC < 2 else "1 %d" % min(NPROC, 2 if QUICK else NPROC)
THREADS = [positive_int("THREADS", t) for t in env("THREADS", default_threads).split()]
# YADE takes minutes on the large scenes: by default it runs one thread only ("all": THREADS)
_yt = env("YADE_THREADS", "1")
YADE_THREADS = THREADS if _yt.strip() == "all" else [positive_int("YADE_THREADS", t) for t in _yt.split()]
if "SCENES" in os.environ:
    SCENES = os.environ["SCENES"].split()
else:
    sizes = env("SIZES", "10" if QUICK else "10 20 30 40").split()
    SCENES = ["spheres-grid-%d" % positive_int("SIZES", n) for n in sizes]
    if env_flag("POUR", True):
        SCENES.append("pour-20k")
STEPS = env("STEPS", "")  # one step count for every sphere scene, or empty: each scene's own
if STEPS == "" and QUICK:
    STEPS = "100"
if STEPS:
    positive_int("STEPS", STEPS)
BUSY = env_flag("BUSY", True)
BUSY_SCENE = env("BUSY_SCENE", "spheres-grid-10" if QUICK else "spheres-grid-20")
BUSY_THREADS = positive_int("BUSY_THREADS", env("BUSY_THREADS", "2"))
MILLION = env_flag("BENCH_MILLION", False)  # about 2 minutes and 1.8 GB: on request
MILLION_N = positive_int("MILLION_N", env("MILLION_N", "100"))
MILLION_STEPS = positive_int("MILLION_STEPS", env("MILLION_STEPS", "20"))
if "SHAPES" not in os.environ and "SUPERELLIPSOIDS" in os.environ:  # run-all.sh's knob
    SHAPES = ["superellipsoids-" + k for k in os.environ["SUPERELLIPSOIDS"].split()]
else:
    SHAPES = env("SHAPES", "polyhedra-1000" if QUICK else
                 "example1 cuboids-500 polyhedra-1000 superellipsoids-1k example4").split()
SHAPE_THREADS = [positive_int("SHAPE_THREADS", t) for t in env("SHAPE_THREADS", "1").split()]
REPORT = env("BENCH_REPORT", "")  # also write the report to this file
LAMMPS_REF = env("LAMMPS_REF", "")  # LAMMPS spheres-grid-20 particle-steps/s when the stored figures were taken
if LAMMPS_REF:
    try:
        LAMMPS_REF = float(LAMMPS_REF)
    except ValueError:
        sys.exit("LAMMPS_REF: '%s' is not a number" % LAMMPS_REF)

LABEL = {"ours": "SudoDEM-NG", "yade": "YADE", "lammps": "LAMMPS", "liggghts": "LIGGGHTS"}
PEERS = [c for c in CODES if c != "ours"]

# Sphere material of the grid and the pour (scenes/bench/README.md)
R = 1e-3
MASS = 2650.0 * 4.0 / 3.0 * 3.141592653589793 * R ** 3
POUR_SIDE = 25 * 2.2 * R


def scene_spec(name):
    """What a sphere scene is for each code: (kind, N, default steps, particles)."""
    m = re.fullmatch(r"spheres-grid-([1-9][0-9]*)", name)
    if m:
        n = int(m.group(1))
        return {"kind": "grid", "n": n, "steps": 2000, "particles": n ** 3}
    if name == "pour-20k":
        return {"kind": "pour", "n": None, "steps": 3000, "particles": 20000}
    sys.exit("SCENES: unknown scene '%s' (spheres-grid-N or pour-20k)" % name)


for s in SCENES:
    scene_spec(s)
scene_spec(BUSY_SCENE)

# The aspherical bench scenes (ours only) and the stored figures they are compared with.
# "stored": {threads: (particle-steps/s, what)} of SudoDEM (or YADE), from docs/performance.md
# and the issues it cites; "lammps_ref": LAMMPS spheres-grid-20 on the host when the stored
# figure was taken (None: not recorded).
SHAPE_SPECS = {
    "example1": {
        "scene": "scenes/example1-superellipsoids.json", "steps": 20000, "quick_steps": 500,
        "what": "500 superellipsoids falling into the box (example 1), first 20 000 steps",
        "stored": {1: (1.54e5, "SudoDEM, one core (docs/performance.md)")}, "lammps_ref": None},
    "cuboids-500": {
        "scene": "scenes/bench/cuboids-500-settle.json", "steps": 60000, "quick_steps": 500,
        "what": "500 GJK cuboids falling and settling (example 3), 60 000 steps",
        "stored": {1: (7.6e5, "SudoDEM, one core"), 2: (1.1e6, "SudoDEM, two cores")}, "lammps_ref": None},
    "polyhedra-1000": {
        "scene": "scenes/bench/polyhedra-cubes-1000.json", "steps": 2000, "quick_steps": 20,
        "what": "1000 GJK polyhedron cubes stacked face to face, 2000 steps",
        "stored": {1: (4.1e3, "YADE 2023.02a polyhedra, 1000 cubes, another packing (issue 12)")},
        "lammps_ref": None, "yade": "scenes/bench/yade/polyhedra-cubes.py", "yade_steps": 20, "quick_yade_steps": 2},
    "superellipsoids-1k": {
        "scene": "scenes/bench/superellipsoids-1k.json", "steps": 2000, "quick_steps": 50,
        "what": "1000 superellipsoids, settled packing, 2000 steps",
        "settle": "scenes/bench/superellipsoids-1k-settle.json",
        "checkpoint": "out/superellipsoids-1k-settle/packing.sdck", "stored": {}, "lammps_ref": None},
    "superellipsoids-8k": {
        "scene": "scenes/bench/superellipsoids-8k.json", "steps": 1000, "quick_steps": 20,
        "what": "8000 superellipsoids, settled packing, 1000 steps",
        "settle": "scenes/bench/superellipsoids-8k-settle.json",
        "checkpoint": "out/superellipsoids-8k-settle/packing.sdck", "stored": {}, "lammps_ref": None},
    "example4": {
        "scene": "scenes/example4-polysuperellipsoids.json", "steps": None, "quick_steps": 500,
        "what": "poly-superellipsoids, 5 layers up to 200 grains, then settling (example 4), 80 001 steps",
        "stored": {}, "lammps_ref": None},
}
for s in SHAPES:
    if s not in SHAPE_SPECS:
        sys.exit("SHAPES: unknown scene '%s' (use %s)" % (s, " ".join(SHAPE_SPECS)))

# ---------------------------------------------------------------- helpers

notes = []


def note(text):
    notes.append(text)
    print("note: " + text, file=sys.stderr)


def progress(text):
    print(time.strftime("%H:%M:%S ") + text, file=sys.stderr, flush=True)


def loadavg():
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "?"


def have_time():
    return os.access(TIME, os.X_OK)


def run_measured(cmd, cwd=None, extra_env=None):
    """Runs cmd under /usr/bin/time; returns (rc, output, rss_kb, user_s, sys_s, elapsed_s)."""
    e = dict(os.environ)
    if extra_env:
        e.update(extra_env)
    tfile = None
    full = list(cmd)
    if have_time():
        fd, tfile = tempfile.mkstemp(prefix="bench-time-")
        os.close(fd)
        full = [TIME, "-f", "%M %U %S %e", "-o", tfile] + full
    t0 = time.monotonic()
    p = subprocess.run(full, cwd=cwd or ROOT, env=e, stdin=subprocess.DEVNULL,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    elapsed = time.monotonic() - t0
    rss = user = sys_ = None
    if tfile:
        try:
            with open(tfile) as f:
                last = [ln for ln in f.read().splitlines() if ln.strip()]
            fields = last[-1].split() if last else []
            if len(fields) == 4:
                rss, user, sys_, elapsed = int(fields[0]), float(fields[1]), float(fields[2]), float(fields[3])
        except (OSError, ValueError):
            pass
        os.unlink(tfile)
    return p.returncode, p.stdout, rss, user, sys_, elapsed


def fmt_rate(x):
    return "%.2e" % x if x is not None else "n/a"


def fmt_ratio(x):
    return "%.2f" % x if x is not None else "n/a"


def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def spread(xs):
    xs = [x for x in xs if x is not None]
    return (min(xs), max(xs)) if xs else (None, None)


def kv(line):
    """key=value pairs of a sanity line (values with their units stripped)."""
    out = {}
    for m in re.finditer(r"([A-Za-z_|()0-9]+)=([-+0-9.eE]+|nan|inf)", line):
        try:
            out[m.group(1)] = float(m.group(2))
        except ValueError:
            pass
    return out


def failed(text, output):
    tail = "\n".join(output.splitlines()[-25:])
    print("---- %s failed; last lines of its output:\n%s\n----" % (text, tail), file=sys.stderr)


# ---------------------------------------------------------------- which codes are there

versions = {}
have = {}


def probe_codes(scratch):
    for code in CODES:
        if code == "ours":
            exe = os.path.join(ROOT, SUDODEM_RUN) if not os.path.isabs(SUDODEM_RUN) else SUDODEM_RUN
            if os.access(exe, os.X_OK):
                have["ours"] = True
                v = subprocess.run([exe, "--version"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
                versions["ours"] = v.splitlines()[0] if v else "?"
                head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True,
                                      cwd=ROOT).stdout.strip()
                m = re.search(r"\(([0-9a-f]{7,})(-dirty)?,", versions["ours"])
                if m and head and not (head.startswith(m.group(1)) or m.group(1).startswith(head)):
                    # the stamp is taken when CMake configures: a moved HEAD matters only if the
                    # code changed since (a diff against an unknown commit counts as changed)
                    rc = subprocess.run(["git", "diff", "--quiet", m.group(1), "HEAD", "--", "kernel", "plugins",
                                         "sdk", "cmake", "CMakeLists.txt"], cwd=ROOT,
                                        capture_output=True).returncode
                    if rc != 0:
                        note("SudoDEM-NG binary is stamped %s and the code changed up to %s; the build "
                             "measures whatever was compiled last (configure again to restamp)" % (m.group(1), head))
            else:
                note("SudoDEM-NG: %s not found or not executable (make bench builds it); skipped" % SUDODEM_RUN)
        else:
            exe = {"yade": YADE, "lammps": LMP, "liggghts": LIGGGHTS}[code]
            if shutil.which(exe) is None:
                note("%s: '%s' not installed (apt-get install %s); skipped" % (LABEL[code], exe, code))
                continue
            have[code] = True
            pkg = subprocess.run(["dpkg-query", "-W", "-f=${Version}", code], capture_output=True,
                                 text=True).stdout.strip() if shutil.which("dpkg-query") else ""
            if code == "yade":
                out = subprocess.run([exe, "--version"], capture_output=True, text=True, cwd=scratch,
                                     stdin=subprocess.DEVNULL).stdout
                m = re.search(r"yade version\s*:?\s*(\S+)", out, re.I)
                v = "Yade " + (m.group(1) if m else "?")
            else:
                out = subprocess.run([exe, "-log", "none", "-h"], capture_output=True, text=True, cwd=scratch,
                                     stdin=subprocess.DEVNULL).stdout
                if code == "lammps":
                    m = re.search(r"Massively Parallel Simulator - *(.*)", out)
                    v = "LAMMPS " + (m.group(1).strip() if m else "?")
                else:
                    m = re.search(r"LIGGGHTS-PUBLIC [0-9.]+", out)
                    v = m.group(0) if m else "LIGGGHTS ?"
            versions[code] = v + (" (Debian package %s)" % pkg if pkg else "")


# ---------------------------------------------------------------- one run of one code


def steps_of(spec):
    return int(STEPS) if STEPS else spec["steps"]


def ours_sanity(spec, dump):
    """Sanity values from --dump-final: id x y z vx vy vz qw qx qy qz wx wy wz per body."""
    vmax = 0.0
    zmin = None
    z1 = None
    zsum = 0.0
    ke = 0.0
    count = 0
    outside = 0
    with open(dump) as f:
        for line in f:
            t = line.split()
            if len(t) < 7 or not t[0].isdigit() or int(t[0]) < 5:  # bodies 0-4: the walls
                continue
            x, y, z, vx, vy, vz = (float(v) for v in t[1:7])
            v2 = vx * vx + vy * vy + vz * vz
            vmax = max(vmax, v2 ** 0.5)
            zmin = z if zmin is None else min(zmin, z)
            if int(t[0]) == 5:
                z1 = z
            zsum += z
            ke += 0.5 * MASS * v2
            count += 1
            if spec["kind"] == "pour" and not (0 < x < POUR_SIDE and 0 < y < POUR_SIDE and z > 0):
                outside += 1
    out = {"max|v|": vmax, "bodies": count}
    if spec["kind"] == "grid":
        n = spec["n"]
        w = MASS * 9.81 / 1e5
        out.update({"z1_initial": R - n * w, "z1_final": z1, "zmin_final": zmin})
    else:
        out.update({"ke_final": ke, "zmean_final": zsum / max(count, 1), "outside": outside})
    return out


def run_sphere(code, scene, threads, rnd, scratch, extras, steps=None):
    """One run; returns a result dict (ok False on failure)."""
    spec = scene_spec(scene)
    steps = steps or steps_of(spec)
    res = {"code": code, "scene": scene, "threads": threads, "round": rnd, "ok": False, "steps": steps,
           "particles": None, "wall": None, "pss": None, "rss": None, "user": None, "contacts": None,
           "sanity": {}, "extras": extras, "dump": None}
    if code == "ours":
        out_dir = os.path.join(scratch, "out-ours")
        cmd = [SUDODEM_RUN, os.path.join(BENCH, scene + ".json"), "--threads", str(threads), "--out", out_dir,
               "--iterations", str(steps)]
        dump = obs = None
        if extras:
            dump = os.path.join(scratch, "final-%s-t%d.txt" % (scene, threads))
            obs = os.path.join(scratch, "obs-%s-t%d.json" % (scene, threads))
            # one sample, at the end (the period is longer than the run)
            cmd += ["--dump-final", dump, "--dump-observables", obs, "--observe-every", str(steps + 1)]
        rc, out, rss, user, _, _ = run_measured(cmd)
        m = re.search(r": (\d+) steps, (\d+) particles, ([0-9.eE+-]+) s, ", out)
        if rc != 0 or not m:
            failed("%s %s threads=%d" % (LABEL[code], scene, threads), out)
            return res
        res.update(particles=int(m.group(2)), wall=float(m.group(3)), rss=rss, user=user)
        if extras:
            res["dump"] = dump
            try:
                res["sanity"] = ours_sanity(spec, dump)
                with open(obs) as f:
                    found = re.findall(r'"contacts"\s*:\s*([0-9]+)', f.read())
                if found:
                    res["contacts"] = int(found[-1])
            except (OSError, ValueError) as e:
                note("SudoDEM-NG %s: reading its final state failed: %s" % (scene, e))
    elif code == "yade":
        script = os.path.join(ROOT, BENCH, "yade", "spheres-grid.py" if spec["kind"] == "grid" else "pour.py")
        args = [str(spec["n"]), str(steps)] if spec["kind"] == "grid" else [str(steps)]
        # in a scratch directory: YADE may leave files in its working directory
        rc, out, rss, user, _, _ = run_measured([YADE, "-n", "-x", "-j%d" % threads, script] + args, cwd=scratch)
        line = re.search(r"^yade \S+ threads=\d+ particles=(\d+) steps=\d+ .*$", out, re.M)
        san = re.search(r"^sanity: .*wall_precise=([0-9.eE+-]+)s.*$", out, re.M)
        if rc != 0 or not line or not san:
            failed("%s %s threads=%d" % (LABEL[code], scene, threads), out)
            return res
        res.update(particles=int(line.group(1)), wall=float(san.group(1)), rss=rss, user=user)
        s = kv(san.group(0))
        res["sanity"] = s
        if "real_interactions" in s:
            res["contacts"] = int(s["real_interactions"])
        elif "contacts(pair)" in s:
            res["contacts"] = int(s["contacts(pair)"] + s.get("contacts(wall)", 0))
    else:
        target = str(spec["n"]) if spec["kind"] == "grid" else "pour"
        rc, out, rss, user, _, _ = run_measured(
            [os.path.join(BENCH, code, "run.sh"), target, str(steps)],
            extra_env={"LMP": LMP, "LIGGGHTS": LIGGGHTS, "OMP_NUM_THREADS": "1"})
        line = re.search(r"^%s \S+ threads=\d+ particles=(\d+) steps=\d+ .*$" % code, out, re.M)
        loop = re.search(r"^sanity: loop_time=([0-9.eE+-]+)s.*$", out, re.M)
        if rc != 0 or not line or not loop:
            failed("%s %s" % (LABEL[code], scene), out)
            return res
        res.update(particles=int(line.group(1)), wall=float(loop.group(1)), rss=rss, user=user)
        s = {}
        for ln in re.findall(r"^sanity: .*$", out, re.M):
            s.update(kv(ln))
        res["sanity"] = s
        if "contacts(pair)" in s:
            res["contacts"] = int(s["contacts(pair)"] + s.get("contacts(wall)", 0))
    if res["wall"] and res["wall"] > 0:
        res["pss"] = res["particles"] * steps / res["wall"]
        res["ok"] = True
    return res


def run_shape(name, threads, scratch):
    sp = SHAPE_SPECS[name]
    steps = sp["quick_steps"] if QUICK else sp["steps"]
    cmd = [SUDODEM_RUN, sp["scene"], "--threads", str(threads), "--out", os.path.join(scratch, "out-shape")]
    if steps:
        cmd += ["--iterations", str(steps)]
    rc, out, rss, user, _, _ = run_measured(cmd)
    m = re.search(r": (\d+) steps, (\d+) particles, ([0-9.eE+-]+) s, ", out)
    if rc != 0 or not m:
        failed("SudoDEM-NG %s threads=%d" % (name, threads), out)
        return None
    st, p, w = int(m.group(1)), int(m.group(2)), float(m.group(3))
    return {"steps": st, "particles": p, "wall": w, "pss": st * p / w if w > 0 else None, "rss": rss, "user": user}


def run_yade_shape(name, scratch):
    sp = SHAPE_SPECS[name]
    steps = sp["quick_yade_steps"] if QUICK else sp["yade_steps"]
    rc, out, rss, user, _, _ = run_measured([YADE, "-n", "-x", "-j1", os.path.join(ROOT, sp["yade"]), str(steps)],
                                            cwd=scratch)
    m = re.search(r"(\d+) cubes, (\d+) steps, ([0-9.eE+-]+) s, ", out)
    if rc != 0 or not m:
        failed("YADE %s" % name, out)
        return None
    p, st, w = int(m.group(1)), int(m.group(2)), float(m.group(3))
    return {"steps": st, "particles": p, "wall": w, "pss": st * p / w if w > 0 else None, "rss": rss}


def prepare_checkpoint(name):
    """The settled packing a superellipsoids-K scene starts from (not timed)."""
    sp = SHAPE_SPECS[name]
    ck = os.path.join(ROOT, sp["checkpoint"])
    settle = os.path.join(ROOT, sp["settle"])
    if os.path.exists(ck) and os.path.getmtime(ck) >= os.path.getmtime(settle):
        rc = subprocess.run([SUDODEM_RUN, "-q", "--check", sp["scene"]], cwd=ROOT, capture_output=True).returncode
        if rc == 0:
            return "reused %s" % sp["checkpoint"]
    if QUICK:
        return None
    progress("preparing %s (not timed; the 1k packing takes about 2 minutes, the 8k one 50)" % sp["checkpoint"])
    t0 = time.monotonic()
    p = subprocess.run([SUDODEM_RUN, sp["settle"], "--threads", str(max(SHAPE_THREADS)), "--out",
                        os.path.dirname(sp["checkpoint"])], cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0 or not os.path.exists(ck):
        failed("preparing %s" % sp["checkpoint"], p.stdout + p.stderr)
        return None
    return "prepared %s in this run (%.0f s, not counted)" % (sp["checkpoint"], time.monotonic() - t0)


# ---------------------------------------------------------------- the stages

results = []  # sphere runs
busy_results = []
shape_results = []  # (round, name, threads, ours dict, lammps pss, yade dict)
million = None
load = {}


latency = []  # per sphere round: the cross-core round trip in ns (None: not measured)
_latency_exe = []


def core_latency(scratch):
    """The host's cross-core round trip (scenes/bench/core-latency.cpp), in ns, or None.
    Compiled once with the system compiler; the two-thread figures depend on it."""
    if NPROC < 2:
        return None
    if not _latency_exe:
        exe = os.path.join(scratch, "core-latency")
        cxx = shutil.which("c++") or shutil.which("g++")
        src = os.path.join(ROOT, BENCH, "core-latency.cpp")
        ok = cxx is not None and subprocess.run([cxx, "-O2", "-pthread", src, "-o", exe],
                                                capture_output=True).returncode == 0
        _latency_exe.append(exe if ok else None)
        if not ok:
            note("could not compile %s: no cross-core round trip in the report" % src)
    if _latency_exe[0] is None:
        return None
    out = subprocess.run([_latency_exe[0]], capture_output=True, text=True).stdout
    m = re.search(r"round-trip-ns ([0-9.]+)", out)
    return float(m.group(1)) if m else None


def stage_spheres(scratch):
    load["spheres_before"] = loadavg()
    for rnd in range(1, ROUNDS + 1):
        if any(t > 1 for t in THREADS):
            latency.append(core_latency(scratch))
        for scene in SCENES:
            for t in THREADS:
                for code in CODES:
                    if not have.get(code):
                        continue
                    if code in ("lammps", "liggghts") and t != 1:
                        continue
                    if code == "yade" and t not in YADE_THREADS:
                        continue
                    progress("round %d/%d: %s %s threads=%d" % (rnd, ROUNDS, LABEL[code], scene, t))
                    # ours writes its final state and contact count in round 1 only: the other
                    # rounds' peak memory is then that of the run alone
                    r = run_sphere(code, scene, t, rnd, scratch, extras=(code == "ours" and rnd == 1))
                    if not r["ok"]:
                        note("%s %s threads=%d round %d failed (output on stderr)" % (LABEL[code], scene, t, rnd))
                    results.append(r)
    load["spheres_after"] = loadavg()


def stage_busy(scratch):
    if not have.get("ours"):
        return
    load["busy_before"] = loadavg()
    progress("busy-core stage: a spinning shell keeps one core busy")
    spinner = subprocess.Popen(["sh", "-c", "while :; do :; done"])
    try:
        time.sleep(0.5)
        for rnd in range(1, ROUNDS + 1):
            for t in (1, BUSY_THREADS):
                progress("busy round %d/%d: SudoDEM-NG %s threads=%d" % (rnd, ROUNDS, BUSY_SCENE, t))
                r = run_sphere("ours", BUSY_SCENE, t, rnd, scratch, extras=False)
                if not r["ok"]:
                    note("busy-core stage: %s threads=%d round %d failed" % (BUSY_SCENE, t, rnd))
                busy_results.append(r)
    finally:
        spinner.kill()
        spinner.wait()
    load["busy_after"] = loadavg()


def stage_million(scratch):
    global million
    if not have.get("ours"):
        return
    n = MILLION_N
    progress("million stage: spheres-grid-%d (%d spheres), %d steps" % (n, n ** 3, MILLION_STEPS))
    load["million_before"] = loadavg()
    cmd = [SUDODEM_RUN, os.path.join(BENCH, "spheres-grid-10.json"), "--set", "/variables/N=%d" % n,
           "--set", "/bodies/5/counts=[%d,%d,%d]" % (n, n, n), "--iterations", str(MILLION_STEPS),
           "--threads", "1", "--out", os.path.join(scratch, "out-million")]
    rc, out, rss, user, _, elapsed = run_measured(cmd)
    m = re.search(r": (\d+) steps, (\d+) particles, ([0-9.eE+-]+) s, ", out)
    if rc != 0 or not m:
        failed("the million-sphere run", out)
        note("million-sphere stage failed (output on stderr)")
        return
    st, p, w = int(m.group(1)), int(m.group(2)), float(m.group(3))
    million = {"n": n, "particles": p, "steps": st, "wall": w, "rss": rss, "elapsed": elapsed, "cmd": cmd}


def stage_shapes(scratch):
    if not have.get("ours") or not SHAPES:
        return
    load["shapes_before"] = loadavg()
    usable = []
    for name in SHAPES:
        sp = SHAPE_SPECS[name]
        if "checkpoint" in sp:
            how = prepare_checkpoint(name)
            if how is None:
                note("%s: its packing %s is missing%s; skipped" % (
                    name, sp["checkpoint"], " (quick mode does not prepare it)" if QUICK else " and could not be made"))
                continue
            sp["prepared"] = how
        usable.append(name)
    probe = None
    if have.get("lammps"):
        probe = "spheres-grid-20"
    else:
        note("LAMMPS is not in CODES or not installed: the aspherical scenes are reported raw, without a host-speed probe")
    for rnd in range(1, ROUNDS + 1):
        for name in usable:
            for t in SHAPE_THREADS:
                lp = pr = None
                if probe:
                    progress("shapes round %d/%d: LAMMPS %s (host-speed probe)" % (rnd, ROUNDS, probe))
                    # the probe always runs its own 2000 steps (STEPS is for the sphere stage)
                    pr = run_sphere("lammps", probe, 1, rnd, scratch, extras=False, steps=200 if QUICK else 2000)
                    lp = pr["pss"] if pr["ok"] else None
                progress("shapes round %d/%d: SudoDEM-NG %s threads=%d" % (rnd, ROUNDS, name, t))
                ours = run_shape(name, t, scratch)
                if ours is None:
                    note("%s threads=%d round %d failed" % (name, t, rnd))
                yd = None
                if SHAPE_SPECS[name].get("yade") and have.get("yade") and t == 1:
                    progress("shapes round %d/%d: YADE %s" % (rnd, ROUNDS, name))
                    yd = run_yade_shape(name, scratch)
                shape_results.append({"round": rnd, "name": name, "threads": t, "ours": ours, "lammps": lp,
                                      "probe": pr, "yade": yd})
    load["shapes_after"] = loadavg()


# ---------------------------------------------------------------- the report


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "?"


def mem_total():
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal"):
                    return "%.1f GiB" % (int(line.split()[1]) / 1048576)
    except OSError:
        pass
    return "?"


def mib(kb):
    return "%.1f" % (kb / 1024) if kb else "n/a"


def sphere_rows(scene, t, code):
    return [r for r in results if r["scene"] == scene and r["threads"] == t and r["code"] == code]


def per_round(rows):
    return {r["round"]: r for r in rows if r["ok"]}


def report(started):
    p = print
    p("# make bench: SudoDEM-NG against YADE, LAMMPS and LIGGGHTS")
    p()
    p("- date: %s UTC (started %s)" % (time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
                                       time.strftime("%H:%M", time.gmtime(started))))
    p("- host: %d CPUs (%s), %s memory" % (NPROC, cpu_model(), mem_total()))
    owp = os.environ.get("OMP_WAIT_POLICY")
    p("- OMP_WAIT_POLICY: %s; OMP_NUM_THREADS: %s" % (
        "set to `%s`" % owp if owp is not None else "unset",
        "set to `%s`" % os.environ["OMP_NUM_THREADS"] if "OMP_NUM_THREADS" in os.environ else "unset"))
    p("- mode: %s; ROUNDS=%d, THREADS=\"%s\" (YADE: \"%s\"), CODES=\"%s\", SCENES=\"%s\"%s" % (
        "quick (BENCH_QUICK=1: fewer steps, figures not comparable with full runs)" if QUICK else "full",
        ROUNDS, " ".join(map(str, THREADS)), " ".join(map(str, YADE_THREADS)), " ".join(CODES), " ".join(SCENES),
        ", STEPS=%s" % STEPS if STEPS else ""))
    for code in CODES:
        if code in versions:
            p("- %s: %s" % (LABEL[code], versions[code]))
    p("- load average (1, 5, 15 min): %s" % "; ".join("%s %s" % (k.replace("_", " "), v) for k, v in load.items()))
    if latency:
        p("- cross-core round trip before each sphere round (scenes/bench/core-latency.cpp): %s. The host"
          % ", ".join("n/a" if x is None else "%.0f ns" % x for x in latency))
        p("  may place the two CPUs of a virtual machine near (one shared cache, ~120 ns) or far (~420 ns)")
        p("  and move them: two threads gain much less in the far case (docs/performance.md)")
    p()
    p("Every round runs each configuration once with every code, one after the other; the")
    p("spread is over the rounds. particle-steps/s = particles x steps / the code's own timing")
    p("of its step loop (SudoDEM-NG's run line, YADE's perf_counter around O.run, the \"Loop time\"")
    p("of LAMMPS and LIGGGHTS): start-up, scene building and output are not counted.")
    p("Contacts per particle: touching pairs plus sphere-wall contacts at the end of the run")
    p("(SudoDEM-NG: the real contacts of --dump-observables; YADE: its real interactions;")
    p("LAMMPS/LIGGGHTS: compute contact/atom for the pairs, and spheres closer than r to a")
    p("wall plane for the walls). Memory: peak resident set size of the whole process")
    p("(/usr/bin/time %M) divided by the particles, nothing subtracted: it includes each")
    p("program's fixed start-up memory (YADE's Python, LAMMPS's tables), which dominates in")
    p("the small scenes. LAMMPS and LIGGGHTS run one process, one thread (the Debian LAMMPS has")
    p("no OPENMP package, LIGGGHTS is MPI only).")

    # -- the table
    if results:
        p()
        p("## Spheres: particle-steps/s")
        p()
        p("| scene | code | threads | particles | steps | particle-steps/s, median | min–max | runs | "
          "contacts/particle | peak RSS MiB | bytes/particle |")
        p("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for scene in SCENES:
            for t in THREADS:
                for code in CODES:
                    rows = sphere_rows(scene, t, code)
                    if not rows:
                        continue
                    ok = [r for r in rows if r["ok"]]
                    if not ok:
                        p("| %s | %s | %d | | | failed | | 0/%d | | | |" % (scene, LABEL[code], t, len(rows)))
                        continue
                    pss = [r["pss"] for r in ok]
                    lo, hi = spread(pss)
                    parts = ok[0]["particles"]
                    cont = next((r["contacts"] for r in ok if r["contacts"] is not None), None)
                    # ours: memory of the rounds without the final-state dump, when there are any
                    clean = [r["rss"] for r in ok if r["rss"] and not r["extras"]]
                    rss = median(clean) if clean else median([r["rss"] for r in ok])
                    mark = "" if clean or code != "ours" or rss is None else " (a)"
                    p("| %s | %s | %d | %d | %d | %s | %s–%s | %d/%d | %s | %s%s | %s |" % (
                        scene, LABEL[code], t, parts, ok[0]["steps"], fmt_rate(median(pss)), fmt_rate(lo),
                        fmt_rate(hi), len(ok), len(rows), "%.2f" % (cont / parts) if cont is not None else "n/a",
                        mib(rss), mark, "%.0f" % (rss * 1024 / parts) if rss else "n/a"))
        if any(r["code"] == "ours" and r["ok"] and r["extras"] for r in results) and ROUNDS == 1:
            p()
            p("(a) peak RSS of the run that also wrote its final state and observables (ROUNDS=1).")

        # -- ratios
        p()
        p("## Ratios (median of the per-round ratios)")
        p()
        p("Ratio = SudoDEM-NG's particle-steps/s divided by the peer's, both measured in the same")
        p("round; above 1 SudoDEM-NG is faster. The median is over the rounds in which both ran.")
        p()
        p("| scene | threads | against | ratio, median | min–max | rounds |")
        p("| --- | ---: | --- | ---: | ---: | ---: |")
        ratio_of = {}
        for scene in SCENES:
            for t in THREADS:
                ours = per_round(sphere_rows(scene, t, "ours"))
                if not ours:
                    continue
                for peer in PEERS:
                    other = per_round(sphere_rows(scene, t, peer))
                    rs = [ours[k]["pss"] / other[k]["pss"] for k in ours if k in other]
                    if not rs:
                        continue
                    lo, hi = spread(rs)
                    ratio_of[(scene, t, peer)] = median(rs)
                    p("| %s | %d | %s | %s | %s–%s | %d |" % (scene, t, LABEL[peer], fmt_ratio(median(rs)),
                                                          fmt_ratio(lo), fmt_ratio(hi), len(rs)))
                if t != 1:
                    one = per_round(sphere_rows(scene, 1, "ours"))
                    rs = [ours[k]["pss"] / one[k]["pss"] for k in ours if k in one]
                    if rs:
                        lo, hi = spread(rs)
                        ratio_of[(scene, t, "ours1")] = median(rs)
                        p("| %s | %d | SudoDEM-NG, 1 thread | %s | %s–%s | %d |" % (
                            scene, t, fmt_ratio(median(rs)), fmt_ratio(lo), fmt_ratio(hi), len(rs)))
    else:
        ratio_of = {}

    # -- busy core
    busy_ratio = None
    if busy_results:
        p()
        p("## Busy core: %s with one core kept busy" % BUSY_SCENE)
        p()
        p("A `sh -c 'while :; do :; done'` process spins on one core during these runs (started")
        p("before the first, killed after the last); SudoDEM-NG runs with 1 and %d threads in turn." % BUSY_THREADS)
        p()
        p("| threads | particle-steps/s, median | min–max | runs |")
        p("| ---: | ---: | ---: | ---: |")
        by = {}
        for t in (1, BUSY_THREADS):
            rows = [r for r in busy_results if r["threads"] == t]
            ok = [r for r in rows if r["ok"]]
            by[t] = {r["round"]: r for r in ok}
            lo, hi = spread([r["pss"] for r in ok])
            p("| %d | %s | %s–%s | %d/%d |" % (t, fmt_rate(median([r["pss"] for r in ok])), fmt_rate(lo),
                                              fmt_rate(hi), len(ok), len(rows)))
        rs = [by[BUSY_THREADS][k]["pss"] / by[1][k]["pss"] for k in by[BUSY_THREADS] if k in by[1]]
        if rs:
            busy_ratio = median(rs)
            lo, hi = spread(rs)
            p()
            p("%d threads / 1 thread, median of the per-round ratios: **%s** (%s–%s, %d rounds)." % (
                BUSY_THREADS, fmt_ratio(busy_ratio), fmt_ratio(lo), fmt_ratio(hi), len(rs)))

    # -- million
    if million:
        p()
        p("## A million spheres")
        p()
        mm = million
        p("`%s` (spheres-grid-%d: %d spheres at rest), one thread:" % (
            " ".join(mm["cmd"][:1] + ["scenes/bench/spheres-grid-10.json"] + mm["cmd"][2:6] +
                     ["--iterations", str(mm["steps"])]), mm["n"], mm["particles"]))
        p()
        if mm["rss"]:
            p("- peak RSS **%.0f MiB** (%.2f GiB), **%.0f bytes per particle** (peak RSS / particles)" % (
                mm["rss"] / 1024, mm["rss"] / 1048576, mm["rss"] * 1024 / mm["particles"]))
        else:
            p("- peak RSS: n/a (no %s)" % TIME)
        p("- %d steps in %.2f s (%s particle-steps/s); the whole process %.1f s with building the scene" % (
            mm["steps"], mm["wall"], fmt_rate(mm["particles"] * mm["steps"] / mm["wall"] if mm["wall"] else None),
            mm["elapsed"]))

    # -- shapes
    if shape_results:
        p()
        p("## Aspherical bench scenes (SudoDEM-NG) against stored figures")
        p()
        p("Each round runs LAMMPS on spheres-grid-20 (the host-speed probe), then the scene. The")
        p("stored figures were measured on this kind of host on another day; normalised ratio =")
        p("(ours / stored) x (LAMMPS then / LAMMPS in the same round), which takes out the phase of")
        p("the host's speed. No LAMMPS figure was recorded beside the stored SudoDEM figures, so")
        p("the normalised ratio is n/a and the ratio is raw unless LAMMPS_REF (LAMMPS")
        p("spheres-grid-20 particle-steps/s when the stored figures were taken) is given.")
        if LAMMPS_REF:
            p("This run: LAMMPS_REF = %.3g was given and is used for every stored figure." % LAMMPS_REF)
        p()
        p("| scene | threads | steps | particle-steps/s, median | min–max | LAMMPS probe, median | stored | "
          "ratio to stored, median | normalised ratio | live YADE | ours / YADE |")
        p("| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: |")
        for name in SHAPES:
            for t in SHAPE_THREADS:
                rows = [s for s in shape_results if s["name"] == name and s["threads"] == t]
                if not rows:
                    continue
                sp = SHAPE_SPECS[name]
                ok = [s for s in rows if s["ours"] and s["ours"]["pss"]]
                pss = [s["ours"]["pss"] for s in ok]
                lo, hi = spread(pss)
                lp = [s["lammps"] for s in ok if s["lammps"]]
                stored = sp["stored"].get(t)
                ref = sp["lammps_ref"] or (LAMMPS_REF or None)
                raw = [s["ours"]["pss"] / stored[0] for s in ok] if stored else []
                norm = [s["ours"]["pss"] / stored[0] * ref / s["lammps"] for s in ok if s["lammps"]] \
                    if stored and ref else []
                yd = [(s["ours"]["pss"], s["yade"]["pss"]) for s in ok if s["yade"] and s["yade"]["pss"]]
                p("| %s | %d | %s | %s | %s–%s | %s | %s | %s | %s | %s | %s |" % (
                    name, t, ok[0]["ours"]["steps"] if ok else "", fmt_rate(median(pss)), fmt_rate(lo),
                    fmt_rate(hi), fmt_rate(median(lp)),
                    "%s (%s)" % (fmt_rate(stored[0]), stored[1]) if stored else "none stored",
                    fmt_ratio(median(raw)) if raw else "n/a",
                    fmt_ratio(median(norm)) if norm else "n/a",
                    fmt_rate(median([y for _, y in yd])) if yd else "",
                    fmt_ratio(median([o / y for o, y in yd])) if yd else ""))
        p()
        for name in SHAPES:
            if name in SHAPE_SPECS and any(s["name"] == name for s in shape_results):
                sp = SHAPE_SPECS[name]
                extra = "; packing: %s" % sp["prepared"] if sp.get("prepared") else ""
                p("- %s: `%s`, %s%s" % (name, sp["scene"], sp["what"], extra))
        if QUICK:
            p()
            p("Quick mode: the scenes ran fewer steps than the stored figures' runs; the ratios are not")
            p("comparable.")

    # -- acceptance
    p()
    p("## Acceptance items (issue 16), as measured in this run")
    p()

    def verdict(x, limit):
        return "n/a" if x is None else ("met" if x >= limit else "**not met**")

    items = [
        ("spheres-grid-20, 1 thread, ≥ 1.0× LAMMPS", ratio_of.get(("spheres-grid-20", 1, "lammps")), 1.0),
        ("spheres-grid-20, 1 thread, ≥ 5× YADE", ratio_of.get(("spheres-grid-20", 1, "yade")), 5.0),
        ("pour-20k, 1 thread, ≥ 1.0× LAMMPS", ratio_of.get(("pour-20k", 1, "lammps")), 1.0),
    ]
    for t in THREADS:
        if t == 2:
            items.append(("spheres-grid-20, 2 threads ≥ 1.7× one thread (idle machine only)",
                          ratio_of.get(("spheres-grid-20", 2, "ours1")), 1.7))
    if busy_results:
        items.append(("busy core: %d threads ≥ 0.9× one thread (%s)" % (BUSY_THREADS, BUSY_SCENE), busy_ratio, 0.9))
    p("| item | measured | verdict |")
    p("| --- | ---: | --- |")
    for text, x, limit in items:
        p("| %s | %s | %s |" % (text, fmt_ratio(x), verdict(x, limit)))
    if million:
        gib = million["rss"] / 1048576 if million["rss"] else None
        p("| %d spheres in < 2 GiB | %s | %s |" % (
            million["particles"], "%.2f GiB" % gib if gib is not None else "n/a",
            "n/a" if gib is None else ("met" if gib < 2 else "**not met**")))
    if QUICK:
        p()
        p("Quick mode: short runs; the verdicts only show that the driver works.")

    # -- sanity
    p()
    p("## Sanity")
    p()
    sanity_lines()

    # -- raw runs
    p()
    p("## Every run")
    p()
    p("| round | scene | code | threads | wall s | particle-steps/s | user CPU s | peak RSS MiB |")
    p("| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: |")
    for r in sorted(results + busy_results, key=lambda r: (r in busy_results, r["round"])):
        tag = " (busy core)" if r in busy_results else ""
        p("| %d | %s%s | %s | %d | %s | %s | %s | %s |" % (
            r["round"], r["scene"], tag, LABEL[r["code"]], r["threads"],
            "%.3f" % r["wall"] if r["wall"] else "failed", fmt_rate(r["pss"]),
            "%.2f" % r["user"] if r["user"] is not None else "n/a", mib(r["rss"])))
    for s in shape_results:
        if s["probe"] is not None:
            r = s["probe"]
            p("| %d | spheres-grid-20 (probe before %s) | LAMMPS | 1 | %s | %s | %s | %s |" % (
                s["round"], s["name"], "%.3f" % r["wall"] if r["wall"] else "failed", fmt_rate(r["pss"]),
                "%.2f" % r["user"] if r["user"] is not None else "n/a", mib(r["rss"])))
        o = s["ours"]
        p("| %d | %s | SudoDEM-NG | %d | %s | %s | %s | %s |" % (
            s["round"], s["name"], s["threads"], "%.3f" % o["wall"] if o else "failed",
            fmt_rate(o["pss"]) if o else "n/a", "%.2f" % o["user"] if o and o["user"] is not None else "n/a",
            mib(o["rss"]) if o else "n/a"))
        y = s["yade"]
        if y:
            p("| %d | %s (%d steps) | YADE | 1 | %.3f | %s | n/a | %s |" % (
                s["round"], s["name"], y["steps"], y["wall"], fmt_rate(y["pss"]), mib(y["rss"])))

    if notes:
        p()
        p("## Notes")
        p()
        for n in notes:
            p("- " + n)


def sanity_lines():
    p = print
    any_line = False
    for scene in SCENES:
        spec = scene_spec(scene)
        for code in CODES:
            for t in THREADS:
                rows = [r for r in sphere_rows(scene, t, code) if r["ok"] and r["sanity"]]
                if not rows:
                    continue
                s = rows[0]["sanity"]
                any_line = True
                vmax = s.get("max|v|")
                if spec["kind"] == "grid":
                    z0 = s.get("z1_initial", s.get("z0_initial"))
                    z1 = s.get("z1_final", s.get("z0_final"))
                    rest = vmax is not None and vmax < 1e-6 and z0 is not None and z1 is not None and \
                        abs(z1 - z0) < 1e-9
                    p("- %s %s threads=%d: max|v| = %s m/s, z of the first sphere %s → %s m: %s" % (
                        scene, LABEL[code], t, "%.3e" % vmax if vmax is not None else "?",
                        "%.9e" % z0 if z0 is not None else "?", "%.9e" % z1 if z1 is not None else "?",
                        "at rest" if rest else "**moved** (the stack should stay at rest)"))
                else:
                    ke = s.get("ke_final")
                    zm = s.get("zmean_final")
                    lost = s.get("outside", 0) if code == "ours" else (
                        20000 - s["atoms"] if "atoms" in s else 0)
                    okv = vmax is not None and vmax < 5.0 and not lost
                    # the same statistics relative to our one-thread run (the pour is chaotic:
                    # codes agree on them to a few per cent, not sphere by sphere)
                    ref = next((r for r in sphere_rows(scene, 1, "ours") if r["ok"] and r["sanity"]), None)
                    rel = ""
                    if ref is not None and code != "ours" and ke and ref["sanity"].get("ke_final"):
                        rel = "; relative to SudoDEM-NG: energy %.3f, mean height %.4f, contacts %s" % (
                            ke / ref["sanity"]["ke_final"], zm / ref["sanity"]["zmean_final"],
                            "%.3f" % (rows[0]["contacts"] / ref["contacts"]) if rows[0]["contacts"] and
                            ref["contacts"] else "n/a")
                    p("- %s %s threads=%d: kinetic energy at the end %s J, mean height %s m, max|v| = %s m/s, "
                      "%s%s: %s" % (scene, LABEL[code], t, "%.4e" % ke if ke is not None else "?",
                                    "%.5e" % zm if zm is not None else "?", "%.3e" % vmax if vmax is not None else "?",
                                    "%d spheres outside the box" % lost if lost else "all in the box", rel,
                                    "plausible" if okv else "**suspect**"))
    # determinism: our final state with 1 and N threads, round 1
    for scene in SCENES:
        dumps = {r["threads"]: r["dump"] for r in results
                 if r["code"] == "ours" and r["scene"] == scene and r["ok"] and r["dump"]}
        if 1 in dumps:
            for t, d in sorted(dumps.items()):
                if t == 1:
                    continue
                with open(dumps[1], "rb") as a, open(d, "rb") as b:
                    same = a.read() == b.read()
                any_line = True
                p("- %s SudoDEM-NG: final state with %d threads %s the one-thread state" % (
                    scene, t, "byte-identical to" if same else "**differs from**"))
    if not any_line:
        p("(no run wrote its final state)")
    else:
        p()
        p("The grid starts at static equilibrium and must stay there in every code. The pour is chaotic:")
        p("the codes agree on its statistics (energy, mean height, contacts), not sphere by sphere.")


def main():
    os.chdir(ROOT)
    started = time.time()
    scratch = tempfile.mkdtemp(prefix="sudodem-bench-")
    try:
        probe_codes(scratch)
        if any(c in ("lammps", "liggghts") for c in CODES) and any(t != 1 for t in THREADS):
            note("LAMMPS and LIGGGHTS run serially only (1 process, 1 thread); THREADS other than 1 apply "
                 "to SudoDEM-NG and YADE")
        stage_spheres(scratch)
        if BUSY:
            stage_busy(scratch)
        if MILLION:
            stage_million(scratch)
        stage_shapes(scratch)
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            report(started)
        sys.stdout.write(buf.getvalue())
        if REPORT:
            os.makedirs(os.path.dirname(os.path.abspath(REPORT)), exist_ok=True)
            with open(REPORT, "w") as f:
                f.write(buf.getvalue())
            progress("report written to %s" % REPORT)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
