# SPDX-License-Identifier: GPL-3.0-or-later
# YADE counterpart of the SudoDEM-NG "spheres-grid-N" benchmark.
#
#   yade -n -x -j1 scenes/bench/yade/spheres-grid.py 20
#
# N comes from argv (yade hands script options through in sys.argv) or from
# the SPHERES_GRID_N environment variable; default 20. A second argument sets
# the number of steps (default 2000).
import math
import os
import sys
import time

from yade import O, utils
from yade.wrapper import (
    Bo1_Sphere_Aabb, Bo1_Wall_Aabb, ForceResetter, FrictMat,
    Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom, InsertionSortCollider,
    InteractionLoop, Ip2_FrictMat_FrictMat_FrictPhys,
    Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator, Sphere,
)

if len(sys.argv) > 1:
    N = int(sys.argv[1])
else:
    N = int(os.environ.get("SPHERES_GRID_N", "20"))

STEPS = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
r = 1e-3
rho = 2650.0
g = 9.81
young = 1e8
dt = 2e-6
pitch = 2.04 * r
gap = 0.02 * r

# Ip2_FrictMat_FrictMat_FrictPhys takes kn as the harmonic mean of E_i*R_i;
# the wall Ig2 reports the sphere radius for both sides, so every contact
# ends up with kn = E*r and ks = poisson*kn.
kn = young * r
mass = rho * 4.0 / 3.0 * math.pi * r**3
weight = mass * g

mat = O.materials.append(FrictMat(
    young=young, poisson=0.7, frictionAngle=math.atan(0.3), density=rho))

extent = N * pitch
O.bodies.append([
    utils.wall((0, 0, 0), axis=2, sense=1, material=mat),
    utils.wall((0, 0, 0), axis=0, sense=1, material=mat),
    utils.wall((extent, 0, 0), axis=0, sense=-1, material=mat),
    utils.wall((0, 0, 0), axis=1, sense=1, material=mat),
    utils.wall((0, extent, 0), axis=1, sense=-1, material=mat),
])

# Start each layer at its static-equilibrium height so the run measures
# steady contact work, not a settling transient.
heights = []
z = r - N * weight / kn
for k in range(N):
    if k > 0:
        z += 2.0 * r - (N - k) * weight / kn
    heights.append(z)

sphere_ids = []
for k in range(N):
    for j in range(N):
        for i in range(N):
            centre = (gap + r + i * pitch, gap + r + j * pitch, heights[k])
            sphere_ids.append(O.bodies.append(
                utils.sphere(centre, r, material=mat)))
first_sphere = sphere_ids[0]

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()],
                          verletDist=0.05 * r),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_FrictPhys()],
        [Law2_ScGeom_FrictPhys_CundallStrack()],
    ),
    NewtonIntegrator(gravity=(0, 0, -g), damping=0.0),
]
O.dt = dt

t0 = time.perf_counter()
O.run(STEPS, True)
wall = time.perf_counter() - t0

nparticles = len(sphere_ids)
print("yade spheres-grid-%d threads=%d particles=%d steps=%d wall=%.1fs "
      "particle-steps/s=%.2e"
      % (N, O.numThreads, nparticles, STEPS, wall,
         nparticles * STEPS / wall))

vmax = max(O.bodies[b].state.vel.norm() for b in sphere_ids)
real = O.interactions.countReal()
# Lateral gaps (0.04r between spheres, 0.02r to side walls) stay open at
# rest, so only floor and vertical contacts should be real: N^2 + N^2(N-1)
# = N^3. Pairs found through verletDist bounds but not touching are not real.
print("sanity: z0_initial=%.9e z0_final=%.9e real_interactions=%d "
      "max|v|=%.3e m/s wall_precise=%.3fs"
      % (heights[0], O.bodies[first_sphere].state.pos[2], real, vmax, wall))

kns = set()
for inter in O.interactions:
    if inter.isReal:
        kns.add((round(inter.phys.kn, 3), round(inter.phys.ks, 3)))
print("sanity: distinct (kn, ks) over real interactions:", sorted(kns))
