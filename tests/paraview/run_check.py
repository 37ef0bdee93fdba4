# SPDX-License-Identifier: GPL-3.0-or-later
"""ParaView acceptance test of the VTK output (ctest paraview_example1, label slow): runs
example 1 with a VTKRecorder (particles and surfaces every --period steps), --vtk and
--checkpoint-final, then check_pvd.py in Debian's pvpython, off screen under Xvfb.

Fails (exit 1, never skips) when pvpython or Xvfb is missing: `make test-all` installs
them (Makefile, SLOW_PACKAGES).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def start_xvfb():
    """A private X server on a free display (Xvfb -displayfd picks and reports it)."""
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        display = f.readline().strip()
    if not display:
        proc.kill()
        raise RuntimeError("Xvfb did not start")
    return proc, ":" + display


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", required=True, help="sudodem-run")
    ap.add_argument("--scene", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--period", type=int, default=20000, help="VTKRecorder iterPeriod")
    ap.add_argument("--iterations", type=int, default=None, help="shorter run (default: the scene's)")
    ap.add_argument("--pvpython", default="pvpython")
    a = ap.parse_args()

    for tool in (a.pvpython, "Xvfb"):
        if shutil.which(tool) is None:
            print(f"FAIL: {tool} not found: install Debian's paraview and xvfb (make deps-slow)")
            return 1

    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    with open(a.scene) as f:
        scene = json.load(f)
    steps = a.iterations if a.iterations is not None else scene["run"]["iterations"]
    dt = scene["dt"]
    recorder = {"type": "VTKRecorder", "iterPeriod": a.period, "initRun": True, "fileBase": "vtk/ex1",
                "what": ["particles", "surfaces"]}
    cmd = [a.run, a.scene, "--threads", "1", "--out", os.path.join(a.work, "out"), "--progress", "0",
           "--set", "/engines/-=" + json.dumps(recorder), "--vtk", os.path.join(a.work, "final"),
           "--checkpoint-final", os.path.join(a.work, "final.sdck")]
    if a.iterations is not None:
        cmd += ["--iterations", str(a.iterations)]
    print("+", " ".join(cmd), flush=True)
    t0 = time.time()
    if subprocess.call(cmd) != 0:
        print("FAIL: the run failed")
        return 1
    print(f"run: {time.time() - t0:.1f} s wall", flush=True)
    # The recorder runs before the steps 0, period, 2 period, ... that the run reaches.
    times = [i * dt for i in range(0, steps, a.period)]

    vtk = os.path.join(a.work, "out", "vtk")
    check = [a.pvpython, "--force-offscreen-rendering", os.path.join(HERE, "check_pvd.py"),
             "--series", os.path.join(vtk, "ex1-surfaces.pvd"), "--particles", os.path.join(vtk, "ex1-particles.pvd"),
             "--final", os.path.join(a.work, "final"), "--checkpoint", os.path.join(a.work, "final.sdck"),
             "--times", ",".join(repr(t) for t in times), "--png", os.path.join(a.work, "example1-paraview.png")]
    print("+", " ".join(check), flush=True)
    xvfb, display = start_xvfb()
    try:
        env = dict(os.environ, DISPLAY=display)
        # Debian's ParaView 5.11 (X11 only, no EGL/OSMesa) now and then fails to open the
        # display while it probes the OpenGL capabilities ("bad X server connection",
        # abort) even though the server is up; a new process succeeds. Only that failure
        # is retried.
        for attempt in range(1, 6):
            p = subprocess.run(check, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            print(p.stdout, flush=True)
            if p.returncode == 0 or "bad X server connection" not in p.stdout:
                break
            print(f"pvpython could not open {display} (attempt {attempt}); again", flush=True)
        return 0 if p.returncode == 0 else 1
    finally:
        xvfb.terminate()
        xvfb.wait()


if __name__ == "__main__":
    sys.exit(main())
