# SPDX-License-Identifier: GPL-3.0-or-later
"""Run by pvpython (Debian's paraview): example 1's VTK series opened with ParaView's own
reader (PVDReader, as File > Open does), checked against the run's final checkpoint, and a
screenshot rendered off screen.

Checks (tolerances and where they come from are in the messages):
  - the surfaces' series has the expected time steps (step x dt);
  - at every step and in the final state: 500 bodies (distinct cell values of `id`), each
    with the cells of one superellipsoid mesh (20 k^2 triangles, 10 k^2 + 2 points);
  - the grains have fallen and turned between the first and the last step;
  - the final particles: centres, orientations and halfExtents (rx ry rz) = the checkpoint's;
  - the final surfaces: each body's points, taken into its frame with the centre and
    orientation of the checkpoint, satisfy that body's own inside-outside function
    ((|x/rx|^(2/e1) + |y/ry|^(2/e1))^(e1/e2) + |z/rz|^(2/e2) = 1, docs/shapes/superquadrics.md)
    with rx ry rz e1 e2 from the checkpoint's shape list; triangle centroids lie inside within
    docs/visualisation.md's tessellation gap; the same test with another body's shape or with
    the orientation left out fails (the check sees each body's own shape and orientation);
  - a screenshot coloured by `id` is not blank.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdck  # noqa: E402

import numpy as np  # noqa: E402
from paraview import simple as pv  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def dataset(reader, t=None):
    """The reader's output at time t as a vtkUnstructuredGrid (builtin session: the
    client-side object is the pipeline itself)."""
    if t is None:
        reader.UpdatePipeline()
    else:
        reader.UpdatePipeline(t)
    out = reader.GetClientSideObject().GetOutputDataObject(0)
    while out is not None and out.IsA("vtkMultiBlockDataSet"):
        out = out.GetBlock(0)
    return out


def cells_of(grid):
    """Points (n x 3), triangles (m x 3 point indices) and cell `id` of an unstructured grid
    of triangles."""
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
    offs = vtk_to_numpy(grid.GetCells().GetOffsetsArray())
    if not np.all(np.diff(offs) == 3):
        raise AssertionError("the surfaces are not all triangles")
    tris = conn.reshape(-1, 3)
    ids = vtk_to_numpy(grid.GetCellData().GetArray("id")).astype(np.int64)
    return pts, tris, ids


def rotation(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def inside(local, s):
    """Superellipsoid inside-outside function of points in the body frame."""
    e1, e2 = s["eps1"], s["eps2"]
    xy = np.abs(local[:, 0] / s["rx"]) ** (2 / e1) + np.abs(local[:, 1] / s["ry"]) ** (2 / e1)
    return xy ** (e1 / e2) + np.abs(local[:, 2] / s["rz"]) ** (2 / e2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--series", required=True, help="the VTKRecorder's <fileBase>-surfaces.pvd")
    ap.add_argument("--particles", required=True, help="the VTKRecorder's <fileBase>-particles.pvd")
    ap.add_argument("--final", required=True, help="sudodem-run --vtk DIR (final-surfaces.pvd, final-particles.pvd)")
    ap.add_argument("--checkpoint", required=True, help="sudodem-run --checkpoint-final file (the final state)")
    ap.add_argument("--times", required=True, help="expected time steps, comma-separated seconds")
    ap.add_argument("--bodies", type=int, default=500)
    ap.add_argument("--resolution", type=int, default=6, help="the VTKRecorder's resolution")
    ap.add_argument("--gap", type=float, default=0.041,
                    help="tessellation gap (docs/visualisation.md: 4.1 %% for example 1's shapes at resolution 6)")
    ap.add_argument("--png", required=True)
    a = ap.parse_args()
    k = a.resolution
    tris_per_body, pts_per_body = 20 * k * k, 10 * k * k + 2

    meta, bodies = sdck.read(a.checkpoint)
    shapes = meta["bodies"]["shapes"]
    grains = [i for i, si in enumerate(bodies["shape"]) if shapes[si]["type"] == "Superquadrics"]
    check(len(grains) == a.bodies, f"checkpoint: {len(grains)} superellipsoids (expected {a.bodies})")

    # The series, opened as File > Open does.
    series = pv.PVDReader(FileName=a.series)
    series.UpdatePipelineInformation()
    times = [float(t) for t in series.TimestepValues]
    want = [float(t) for t in a.times.split(",")]
    check(len(times) == len(want) and all(abs(t - w) <= 1e-9 * max(1, w) for t, w in zip(times, want)),
          f"series time steps {times} (expected {want})")
    centre_z = []
    for t in times:
        pts, tris, ids = cells_of(dataset(series, t))
        uniq, counts = np.unique(ids, return_counts=True)
        check(len(uniq) == a.bodies and np.all(counts == tris_per_body) and len(pts) == a.bodies * pts_per_body,
              f"t = {t:g} s: {len(uniq)} bodies (distinct id), cells per body {sorted(set(counts.tolist()))} "
              f"(expected {tris_per_body}), {len(pts)} points (expected {a.bodies * pts_per_body})")
        # Mean height of each body's points: how far the packing has fallen.
        z = np.zeros(ids.max() + 1)
        np.add.at(z, ids, pts[tris[:, 0], 2])
        centre_z.append(z[uniq] / counts)
    if len(times) >= 2:
        drop = centre_z[0] - centre_z[-1]
        check(np.median(drop) > 0.2, f"the grains have fallen: median drop {np.median(drop):.3f} m (> 0.2 m)")

    # Turned: the particles' orientation_wxyz at the first and the last step of the series.
    parts = pv.PVDReader(FileName=a.particles)
    parts.UpdatePipelineInformation()
    ptimes = [float(t) for t in parts.TimestepValues]
    check(ptimes == times, f"particles series: the same time steps as the surfaces ({len(ptimes)})")

    def orientations(t):
        g = dataset(parts, t)
        pid = vtk_to_numpy(g.GetPointData().GetArray("id")).astype(np.int64)
        q = vtk_to_numpy(g.GetPointData().GetArray("orientation_wxyz")).astype(np.float64)
        return q[np.argsort(pid)], np.sort(pid)

    q0, id0 = orientations(ptimes[0])
    q1, id1 = orientations(ptimes[-1])
    angle = 2 * np.arccos(np.minimum(1, np.abs(np.sum(q0 * q1, axis=1))))
    turned = int(np.sum(angle > 0.1))
    check(np.array_equal(id0, id1) and turned >= 0.5 * a.bodies,
          f"the grains have turned: {turned} of {len(angle)} by more than 0.1 rad between the first and the last "
          f"step (median {np.median(angle):.2f} rad)")

    # The final state against the checkpoint.
    fparts = pv.PVDReader(FileName=os.path.join(a.final, "final-particles.pvd"))
    g = dataset(fparts)
    pid = vtk_to_numpy(g.GetPointData().GetArray("id")).astype(np.int64)
    q = vtk_to_numpy(g.GetPointData().GetArray("orientation_wxyz")).astype(np.float64)
    ppos = vtk_to_numpy(g.GetPoints().GetData()).astype(np.float64)
    dq = max(min(np.max(np.abs(q[j] - bodies["ori"][b])), np.max(np.abs(q[j] + bodies["ori"][b])))
             for j, b in enumerate(pid))
    dx = max(np.max(np.abs(ppos[j] - bodies["pos"][b])) for j, b in enumerate(pid))
    he = vtk_to_numpy(g.GetPointData().GetArray("halfExtents")).astype(np.float64)
    dh = max(np.max(np.abs(he[j] - [shapes[bodies["shape"][b]][k] for k in ("rx", "ry", "rz")]))
             for j, b in enumerate(pid))
    check(sorted(pid.tolist()) == grains and dq < 1e-6 and dx < 1e-6 and dh < 1e-7,
          f"final particles = checkpoint: orientation within {dq:.1e}, centre within {dx:.1e} m, halfExtents = "
          f"rx ry rz within {dh:.1e} m (float32)")
    final = pv.PVDReader(FileName=os.path.join(a.final, "final-surfaces.pvd"))
    final.UpdatePipelineInformation()
    pts, tris, ids = cells_of(dataset(final, float(final.TimestepValues[-1]) if len(final.TimestepValues) else None))
    check(set(np.unique(ids).tolist()) == set(grains), "final surfaces: the ids are the checkpoint's superellipsoids")
    worst_vertex, worst_gap, worst_body = 0.0, 0.0, None
    wrong_shape_fails, wrong_ori_fails = 0, 0
    for n, b in enumerate(grains):
        sel = tris[ids == b]
        vid = np.unique(sel)
        s = shapes[bodies["shape"][b]]
        R = rotation(bodies["ori"][b])
        c = np.array(bodies["pos"][b])
        local = (pts[vid] - c) @ R  # R^T (x - c), row-wise
        f = inside(local, s)
        worst_vertex = max(worst_vertex, float(np.max(np.abs(f - 1))))
        cent = ((pts[sel[:, 0]] + pts[sel[:, 1]] + pts[sel[:, 2]]) / 3 - c) @ R
        fc = inside(cent, s)
        # F is homogeneous of degree 2/e2: the surface along the ray from the centre is at
        # F^(-e2/2) times the point's distance; the radial gap is 1 - F^(e2/2).
        g = float(np.max(1 - fc ** (s["eps2"] / 2)))
        if g > worst_gap:
            worst_gap, worst_body = g, (b, s)
        if np.max(fc) > 1 + 1e-4:
            check(False, f"body {b}: a triangle centroid outside the surface (F = {np.max(fc):.6f})")
        # Negative controls: the neighbour's shape, or no rotation, must not fit.
        other = shapes[bodies["shape"][grains[(n + 1) % len(grains)]]]
        if np.max(np.abs(inside(local, other) - 1)) > 0.05:
            wrong_shape_fails += 1
        if np.max(np.abs(inside(pts[vid] - c, s) - 1)) > 0.05:
            wrong_ori_fails += 1
    # Points are float32 in the files: about 6e-8 relative to the coordinates (up to ~4 m
    # here), times the inside function's gradient (2/eps / smallest semi-axis, ~70 /m).
    check(worst_vertex < 1e-4, f"every surface point of every body on its own superellipsoid: max |F - 1| = "
          f"{worst_vertex:.2e} (< 1e-4: float32 coordinates)")
    check(worst_gap < a.gap, f"triangles inside the surface within the tessellation gap: max radial gap "
          f"{100 * worst_gap:.2f} % (< {100 * a.gap:g} %, docs/visualisation.md) at body {worst_body[0]} "
          f"(rx {worst_body[1]['rx']:.4f} ry {worst_body[1]['ry']:.4f} rz {worst_body[1]['rz']:.4f} "
          f"eps1 {worst_body[1]['eps1']:.3f} eps2 {worst_body[1]['eps2']:.3f})")
    check(wrong_shape_fails >= 0.9 * len(grains), f"with the next body's rx ry rz eps1 eps2 instead, "
          f"{wrong_shape_fails} of {len(grains)} bodies miss by > 0.05 (the shapes differ)")
    check(wrong_ori_fails >= 0.9 * len(grains), f"without the body's rotation, {wrong_ori_fails} of "
          f"{len(grains)} bodies miss by > 0.05 (each surface has its own orientation)")

    # The picture: the final surfaces coloured by id, as docs/visualisation.md describes.
    view = pv.CreateView("RenderView")
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0
    disp = pv.Show(final, view)
    pv.ColorBy(disp, ("CELLS", "id"))
    disp.RescaleTransferFunctionToDataRange(True, False)
    view.CameraPosition = [6, -8, 5]
    view.CameraFocalPoint = [0.4, 0.4, 0.5]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    pv.Render(view)
    pv.SaveScreenshot(a.png, view, ImageResolution=[800, 600])
    from vtkmodules.vtkIOImage import vtkPNGReader
    rd = vtkPNGReader()
    rd.SetFileName(a.png)
    rd.Update()
    img = rd.GetOutput()
    w, h, _ = img.GetDimensions()
    px = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(-1, img.GetNumberOfScalarComponents())[:, :3]
    background = np.all(px == px[0], axis=1)  # the corner pixel's colour
    colours = len(np.unique(px[~background], axis=0)) if np.any(~background) else 0
    check((w, h) == (800, 600), f"screenshot {a.png}: {w} x {h} (expected 800 x 600)")
    check(np.mean(~background) > 0.05 and colours > 50,
          f"screenshot not blank: {100 * np.mean(~background):.1f} % of pixels not background, {colours} colours")

    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    rc = main()
    sys.stdout.flush()
    sys.stderr.flush()
    # Without ParaView's teardown: under Xvfb it ends in an X error (GLXBadContext on
    # X_GLXMakeCurrent) whose default handler would exit with 1 after a passing check.
    os._exit(rc)
