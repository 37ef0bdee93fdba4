#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots a CompressionEngine data file (AxialStrain VolStrain meanStress deviatorStress) as
an SVG: q and p against the axial strain (left), the volumetric strain against the axial
strain (right). Standard library only, so that it runs wherever the scenes run.

    scenes/tools/plot-sheardata.py out/example2-shear/sheardata example2.svg [--title TEXT]
"""

import argparse
import math
import sys


def read(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        header = f.readline().split()
        expected = ["AxialStrain", "VolStrain", "meanStress", "deviatorStress"]
        if header != expected:
            sys.exit(f"{path}: expected the header '{' '.join(expected)}', found '{' '.join(header)}'")
        for n, line in enumerate(f, start=2):
            parts = line.split()
            if not parts:
                continue
            try:
                rows.append([float(x) for x in parts[:4]])
            except ValueError:
                sys.exit(f"{path}:{n}: not four numbers: {line.strip()}")
    if len(rows) < 2:
        sys.exit(f"{path}: fewer than two data rows")
    return rows


def nice_step(span, ticks=5):
    raw = span / ticks
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


def panel(x0, y0, w, h, xs, series, xlabel, ylabel):
    """One plot: series = [(values, colour, name)]; returns SVG elements."""
    out = []
    xmax = max(xs)
    ymin = min(0.0, min(min(v) for v, _, _ in series))
    ymax = max(max(v) for v, _, _ in series)
    xstep, ystep = nice_step(xmax), nice_step(ymax - ymin)
    xmax = math.ceil(xmax / xstep) * xstep
    ymin, ymax = math.floor(ymin / ystep) * ystep, math.ceil(ymax / ystep) * ystep

    def px(x):
        return x0 + w * x / xmax

    def py(y):
        return y0 + h - h * (y - ymin) / (ymax - ymin)

    out.append(f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#444"/>')
    k = 0
    while k * xstep <= xmax + 1e-12:
        x = k * xstep
        out.append(f'<line x1="{px(x):.1f}" y1="{y0}" x2="{px(x):.1f}" y2="{y0 + h}" stroke="#ddd"/>')
        out.append(f'<text x="{px(x):.1f}" y="{y0 + h + 16}" text-anchor="middle">{x:g}</text>')
        k += 1
    y = ymin
    while y <= ymax + 1e-9 * abs(ystep):
        out.append(f'<line x1="{x0}" y1="{py(y):.1f}" x2="{x0 + w}" y2="{py(y):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{x0 - 6}" y="{py(y) + 4:.1f}" text-anchor="end">{y:g}</text>')
        y += ystep
    out.append(f'<text x="{x0 + w / 2}" y="{y0 + h + 36}" text-anchor="middle">{xlabel}</text>')
    out.append(f'<text transform="translate({x0 - 52},{y0 + h / 2}) rotate(-90)" text-anchor="middle">{ylabel}</text>')
    for i, (values, colour, name) in enumerate(series):
        pts = " ".join(f"{px(x):.1f},{py(v):.1f}" for x, v in zip(xs, values))
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="1.6"/>')
        if name:
            out.append(f'<text x="{x0 + 10}" y="{y0 + 18 + 16 * i}" fill="{colour}">{name}</text>')
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("data")
    ap.add_argument("svg")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    rows = read(a.data)
    strain = [r[0] for r in rows]
    vol = [r[1] for r in rows]
    p = [r[2] / 1e3 for r in rows]
    q = [r[3] / 1e3 for r in rows]
    w, h = 900, 380
    body = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
        f'<rect width="{w}" height="{h}" fill="white"/>',
        f'<text x="{w / 2}" y="20" text-anchor="middle" font-size="14">{a.title}</text>',
    ]
    body += panel(80, 40, 320, 270, strain, [(q, "#c0392b", "q (deviatoric)"), (p, "#2c3e50", "p (mean)")],
                  "axial strain ln(h0/h)", "stress [kPa]")
    body += panel(540, 40, 320, 270, strain, [(vol, "#27ae60", "")], "axial strain ln(h0/h)",
                  "volumetric strain ln(V0/V) (compression > 0)")
    body.append("</svg>")
    with open(a.svg, "w", encoding="utf-8") as f:
        f.write("\n".join(body) + "\n")


if __name__ == "__main__":
    main()
