# SPDX-License-Identifier: GPL-3.0-or-later
# YADE counterpart of the SudoDEM-NG "pour-20k" benchmark (../pour-20k.json).
#
#   yade -n -x -j1 scenes/bench/yade/pour.py [STEPS]      (default 3000 steps)
#
# 20 000 spheres (r = 1 mm) on a loose 25 x 25 x 32 lattice (pitch 2.2 r)
# moving down at 1 m/s with a pseudo-random velocity of up to 0.5 m/s per
# component, poured into a box of five walls; linear contacts (kn = 1e4 N/m,
# ks = 0.7e4 N/m, mu = 0.3), no damping, dt = 5e-6 s.
import math
import sys
import time

from yade import O, utils
from yade.wrapper import (
    Bo1_Sphere_Aabb, Bo1_Wall_Aabb, ForceResetter, FrictMat,
    Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom, InsertionSortCollider,
    InteractionLoop, Ip2_FrictMat_FrictMat_FrictPhys,
    Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator,
)

STEPS = int(sys.argv[1]) if len(sys.argv) > 1 else 3000
r = 1e-3
rho = 2650.0
g = 9.81
kn = 1e4
dt = 5e-6
nx, ny, nz = 25, 25, 32
pitch = 2.2 * r
side = nx * pitch
V, VDOWN = 0.5, 1.0
# each component is V (2 frac(n^2 a_c) - 1), a_c = sqrt(2)-1, sqrt(3)-1, (sqrt(5)-1)/2,
# written out as in the other codes' inputs so that every code multiplies the same
# doubles in the same order
ALPHA = (0.41421356237309515, 0.7320508075688772, 0.6180339887498949)

# kn = E r for two equal spheres and for a sphere on a wall (as spheres-grid.py)
mat = O.materials.append(FrictMat(
    young=kn / r, poisson=0.7, frictionAngle=math.atan(0.3), density=rho))
O.bodies.append([
    utils.wall((0, 0, 0), axis=2, sense=1, material=mat),
    utils.wall((0, 0, 0), axis=0, sense=1, material=mat),
    utils.wall((side, 0, 0), axis=0, sense=-1, material=mat),
    utils.wall((0, 0, 0), axis=1, sense=1, material=mat),
    utils.wall((0, side, 0), axis=1, sense=-1, material=mat),
])
nwalls = len(O.bodies)


def frac(x):
    return x - math.floor(x)


ids = []
for k in range(nz):
    for j in range(ny):
        for i in range(nx):
            n = i + nx * (j + ny * k)
            b = utils.sphere(((i + 0.5) * pitch, (j + 0.5) * pitch, (k + 0.5) * pitch), r, material=mat)
            b.state.vel = (V * (2 * frac(n * n * ALPHA[0]) - 1),
                           V * (2 * frac(n * n * ALPHA[1]) - 1),
                           V * (2 * frac(n * n * ALPHA[2]) - 1) - VDOWN)
            ids.append(O.bodies.append(b))

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=0.05 * r),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_FrictPhys()],
        [Law2_ScGeom_FrictPhys_CundallStrack()],
    ),
    NewtonIntegrator(gravity=(0, 0, -g), damping=0.0),
]
O.dt = dt


def kinetic():
    return sum(0.5 * O.bodies[b].state.mass * O.bodies[b].state.vel.squaredNorm() for b in ids)


ke0 = kinetic()
t0 = time.perf_counter()
O.run(STEPS, True)
wall = time.perf_counter() - t0

print("yade pour-20k threads=%d particles=%d steps=%d wall=%.1fs particle-steps/s=%.2e"
      % (O.numThreads, len(ids), STEPS, wall, len(ids) * STEPS / wall))
pairs = walls = 0
for inter in O.interactions:
    if inter.isReal:
        if inter.id1 < nwalls or inter.id2 < nwalls:
            walls += 1
        else:
            pairs += 1
vmax = max(O.bodies[b].state.vel.norm() for b in ids)
zmean = sum(O.bodies[b].state.pos[2] for b in ids) / len(ids)
print("sanity: ke_initial=%.6e J ke_final=%.6e J zmean_final=%.6e m max|v|=%.3e m/s "
      "contacts(pair)=%d contacts(wall)=%d wall_precise=%.3fs"
      % (ke0, kinetic(), zmean, vmax, pairs, walls, wall))
