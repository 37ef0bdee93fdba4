#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tests of sudodem-render and sudodem-plot (tests/render/CMakeLists.txt runs one case per
ctest entry). The pictures are decoded here with zlib alone (PNG: IHDR, IDAT, the five
row filters), so that the checks need nothing the tools themselves use.

Exit 77 (skipped) where povray or matplotlib is missing."""

import argparse
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def run(cmd, expect=0):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if expect is not None and r.returncode != expect:
        fail(f"{' '.join(cmd)}: exit {r.returncode}, expected {expect}\nstdout: {r.stdout}\nstderr: {r.stderr}")
    return r


def read_png(path):
    """(width, height, rows of (r, g, b) tuples) of an 8- or 16-bit RGB/RGBA/grey PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    at, idat, ihdr = 8, b"", None
    while at < len(data):
        (n,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + n]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + n
    w, h, depth, ctype, _, _, interlace = ihdr
    if interlace != 0 or depth not in (8, 16) or ctype not in (0, 2, 4, 6):
        fail(f"{path}: PNG layout not decoded here (depth {depth}, colour type {ctype}, interlace {interlace})")
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    bpp = channels * depth // 8
    stride = w * bpp
    raw = zlib.decompress(idat)
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        px = []
        step = depth // 8
        for x in range(w):
            v = [line[x * bpp + k * step] for k in range(channels)]  # high byte of 16-bit samples
            px.append((v[0], v[0], v[0]) if channels <= 2 else tuple(v[:3]))
        rows.append(px)
    return w, h, rows


def check_picture(path, w, h, min_colours=20, min_fraction=0.05):
    """The requested size, many colours, and enough pixels away from the background."""
    pw, ph, rows = read_png(path)
    if (pw, ph) != (w, h):
        fail(f"{path}: {pw}x{ph}, expected {w}x{h}")
    colours = {p for r in rows for p in r}
    if len(colours) < min_colours:
        fail(f"{path}: only {len(colours)} distinct colours (blank?)")
    bg = rows[0][0]
    far = sum(1 for r in rows for p in r if max(abs(p[k] - bg[k]) for k in range(3)) > 40)
    if far < min_fraction * w * h:
        fail(f"{path}: {far} pixels differ from the background {bg}, expected at least {min_fraction:.0%}")
    print(f"{path}: {pw}x{ph}, {len(colours)} colours, {far / (w * h):.1%} away from the background")
    return rows


def srgb(c):
    """POV-Ray's output encoding of a linear colour (assumed_gamma 1, sRGB file gamma)."""
    return tuple(round(255 * (12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055)) for x in c)


def count_near(rows, colour, tol, x_from=0.0):
    w = len(rows[0])
    return sum(1 for r in rows for p in r[int(x_from * w):] if max(abs(p[k] - colour[k]) for k in range(3)) <= tol)


def need_povray(a):
    if shutil.which(a.povray) is None:
        print(f"skipped: no {a.povray} (Debian package povray)")
        sys.exit(SKIP)


def setup(a):
    if os.path.isdir(a.work):
        shutil.rmtree(a.work)
    os.makedirs(a.work)
    run([a.run, "-q", os.path.join(HERE, "tiny-mixed.json"), "--out", a.work, "--checkpoint-final",
         os.path.join(a.work, "tiny.sdck"), "--dump-final", os.path.join(a.work, "tiny.dump"), "--vtk",
         os.path.join(a.work, "vtk")])
    run([a.run, "-q", os.path.join(HERE, "one-superellipsoid.json"), "--out", os.path.join(a.work, "se"),
         "--checkpoint-final", os.path.join(a.work, "se.sdck")])
    for f in ("tiny.sdck", "tiny.dump", "se.sdck", "data.dat", "vtk/final-surfaces-000000020.vtu"):
        if not os.path.exists(os.path.join(a.work, f)):
            fail(f"the setup run wrote no {f}")


def case_checkpoint(a):
    out = os.path.join(a.work, "checkpoint.png")
    r = run([a.render, os.path.join(a.work, "tiny.sdck"), "--png", out, "--size", "160x120", "--keep-pov"])
    if "6 bodies" not in r.stdout or "1 walls" not in r.stdout:
        fail(f"expected 6 bodies and 1 wall: {r.stdout}")
    rows = check_picture(out, 160, 120)
    # Both materials' colours show (sq orange, gjk blue), lit: within a wide band of them.
    for name, c in (("orange", (0.90, 0.47, 0.18)), ("blue", (0.22, 0.49, 0.75))):
        n = count_near(rows, srgb(c), 60)
        if n < 30:
            fail(f"{out}: only {n} pixels near the {name} of a material")
    pov = open(os.path.join(a.work, "checkpoint.pov")).read()
    for what, n in (("superellipsoid {", 3), ("sphere {", 1), ("mesh2 {", 2), ("object { Mesh", 2)):
        if pov.count(what) < n:
            fail(f"checkpoint.pov: fewer than {n} '{what}'")


def case_dump(a):
    out = os.path.join(a.work, "dump.png")
    run([a.render, os.path.join(a.work, "tiny.dump"), "--scene", os.path.join(HERE, "tiny-mixed.json"), "--png",
         out, "--size", "120x90", "--color", "velocity"])
    check_picture(out, 120, 90)


def case_vtk(a):
    out = os.path.join(a.work, "vtk.png")
    r = run([a.render, os.path.join(a.work, "vtk/final-surfaces-000000020.vtu"), "--png", out, "--size", "120x90",
             "--view", "30,40", "--keep-pov"])
    if "6 bodies" not in r.stdout or "1 walls" not in r.stdout:
        fail(f"expected 6 bodies and 1 wall from the VTK step: {r.stdout}")
    check_picture(out, 120, 90)
    if open(os.path.join(a.work, "vtk.pov")).read().count("mesh2 {") != 6:
        fail("vtk.pov: every body of a VTK step is its own mesh")


def case_legend(a):
    """Colour by a field: the colour bar's two ends appear on the right; with material
    colours (one material) or --no-legend they do not."""
    # The bar's first and last of its 48 segments (the ramp of kernel/app/PovScene.cpp at
    # t = 1/96 and 95/96).
    low, high = srgb((0.2687, 0.019, 0.3424)), srgb((0.967, 0.903, 0.1446))
    counts = {}
    for name, extra in (("field", ["--color", "z"]), ("nolegend", ["--color", "z", "--no-legend"])):
        out = os.path.join(a.work, f"legend-{name}.png")
        run([a.render, os.path.join(a.work, "tiny.sdck"), "--png", out, "--size", "320x240"] + extra)
        rows = check_picture(out, 320, 240)
        counts[name] = (count_near(rows, low, 12, 0.75), count_near(rows, high, 12, 0.75))
    print("legend ends (low, high) in the right quarter:", counts)
    if min(counts["field"]) < 6:
        fail(f"no colour bar in the right quarter of the picture: {counts['field']} pixels at its ends")
    if max(counts["nolegend"]) > 2:
        fail(f"--no-legend still draws the colour bar: {counts['nolegend']}")


def fill_fraction(rows):
    """Area of the silhouette over its bounding box (antialiased edge pixels counted by how far
    they are from the background)."""
    bg = rows[0][0]
    cover = [[min(1.0, max(abs(p[k] - bg[k]) for k in range(3)) / 120.0) for p in r] for r in rows]
    ys = [y for y, r in enumerate(cover) if max(r) > 0.5]
    xs = [x for x in range(len(cover[0])) if max(cover[y][x] for y in range(len(cover))) > 0.5]
    area = sum(sum(r) for r in cover)
    return area / ((ys[-1] - ys[0] + 1) * (xs[-1] - xs[0] + 1))


def case_mapping(a):
    """Our exponents reach POV-Ray's superellipsoid {<e, n>} as e = eps1, n = eps2: for eps1 0.2,
    eps2 1.8 the view from above (the cross-section |x|^(2/eps1) + |y|^(2/eps1) <= 1) fills
    G(1 + eps1/2)^2 / G(1 + eps1) = 0.986 of its box and the view from the front (the profile
    |x|^(2/eps2) + |z|^(2/eps2) <= 1) 0.552; swapped, the two would trade places. Tolerance
    0.03: edge pixels of a 200-pixel silhouette, the shading's darkest parts."""
    expect = {}
    for view, eps in (("top", 0.2), ("front", 1.8)):
        expect[view] = math.gamma(1 + eps / 2) ** 2 / math.gamma(1 + eps)
        out = os.path.join(a.work, f"mapping-{view}.png")
        run([a.render, os.path.join(a.work, "se.sdck"), "--png", out, "--size", "200x200", "--view", view, "--ortho",
             "--no-legend"])
        f = fill_fraction(read_png(out)[2])
        print(f"{view}: fill {f:.3f}, expected {expect[view]:.3f}")
        if abs(f - expect[view]) > 0.03:
            fail(f"the {view} view fills {f:.3f} of its box, expected {expect[view]:.3f}")


def case_bad_input(a):
    work = a.work
    text = os.path.join(work, "not-a-state.txt")
    with open(text, "w") as f:
        f.write("hello\n")
    cases = [
        ([os.path.join(work, "missing.sdck"), "--png", os.path.join(work, "x.png")], 2, "no such file"),
        ([text, "--png", os.path.join(work, "x.png")], 2, "unknown state format"),
        ([os.path.join(work, "tiny.sdck"), "--png", os.path.join(work, "x.png"), "--color", "velocty"], 2,
         "did you mean 'velocity'?"),
        ([os.path.join(work, "tiny.sdck"), "--png", os.path.join(work, "x.png"), "--view", "frnt"], 2,
         "did you mean 'front'?"),
        ([os.path.join(work, "tiny.sdck"), "--png", os.path.join(work, "x.png"), "--size", "big"], 2, "WIDTHxHEIGHT"),
        ([os.path.join(work, "tiny.dump"), "--png", os.path.join(work, "x.png")], 2, "--scene"),
        ([os.path.join(work, "tiny.sdck"), "--png", os.path.join(work, "no-dir", "x.png")], 2, "does not exist"),
        ([os.path.join(work, "tiny.sdck"), "--png", os.path.join(work, "x.png"), "--povray", "/bin/false"], 1,
         "'/bin/false' failed"),
    ]
    for args, code, message in cases:
        r = run([a.render] + args, expect=code)
        if message not in r.stderr:
            fail(f"sudodem-render {' '.join(args)}: no '{message}' in: {r.stderr}")
        print(f"exit {code}: {r.stderr.strip().splitlines()[-1][:110]}")


def case_plot(a):
    data = os.path.join(a.work, "data.dat")
    png, svg = os.path.join(a.work, "plot.png"), os.path.join(a.work, "plot.svg")
    r = run([a.plot, data, "--x", "time", "--y", "z", "--y2", "vz*1000", "--png", png, "--svg", svg,
             "--size", "400x300"], expect=None)
    if r.returncode == 1 and "matplotlib is missing" in r.stderr:
        print("skipped:", r.stderr.strip())
        sys.exit(SKIP)
    if r.returncode != 0:
        fail(f"sudodem-plot: exit {r.returncode}: {r.stderr}")
    check_picture(png, 400, 300, min_colours=10, min_fraction=0.01)
    if "<svg" not in open(svg).read(2000):
        fail(f"{svg}: not an SVG")
    sheardata = os.path.join(a.work, "sheardata")
    with open(sheardata, "w") as f:
        f.write("AxialStrain VolStrain meanStress deviatorStress\n")
        for k in range(30):
            e = 0.002 * k
            f.write(f"{e} {-0.5 * e + 8 * e * e} {1e5 * (1 + e)} {3e5 * e / (0.01 + e)}\n")
    run([a.plot, sheardata, "--x", "AxialStrain", "--y", "deviatorStress/meanStress", "--y2", "VolStrain", "--png",
         os.path.join(a.work, "shear.png"), "--size", "300x200"])
    check_picture(os.path.join(a.work, "shear.png"), 300, 200, min_colours=10, min_fraction=0.01)
    for args, message in (
        (["--y", "zz"], "unknown column 'zz'"),
        (["--y", "zz"], "did you mean 'z'?"),
        (["--y", "zz"], "(columns: iter, time, z, vz)"),
        (["--y", "9"], "out of range"),
    ):
        r = run([a.plot, data, "--png", png] + args, expect=2)
        if message not in r.stderr:
            fail(f"sudodem-plot {' '.join(args)}: no '{message}' in: {r.stderr}")
    r = run([a.plot, os.path.join(a.work, "missing.dat"), "--y", "z", "--png", png], expect=2)
    if "no such file" not in r.stderr:
        fail(f"sudodem-plot of a missing file: {r.stderr}")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case")
    p.add_argument("--work", required=True)
    p.add_argument("--run")
    p.add_argument("--render")
    p.add_argument("--plot")
    p.add_argument("--povray", default="povray")
    a = p.parse_args()
    if a.case != "setup" and not os.path.exists(os.path.join(a.work, "tiny.sdck")):
        fail("the setup case did not run (ctest fixture render_state)")
    if a.case not in ("setup", "plot"):
        need_povray(a)
    {"setup": setup, "checkpoint": case_checkpoint, "dump": case_dump, "vtk": case_vtk, "legend": case_legend,
     "mapping": case_mapping, "bad_input": case_bad_input, "plot": case_plot}[a.case](a)
    print("OK")


if __name__ == "__main__":
    main()
