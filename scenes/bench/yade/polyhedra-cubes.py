# YADE counterpart of scenes/bench/polyhedra-cubes-1000.json: 1000 cubes (edge 10 mm,
# density 2650) in a 10 x 10 x 10 simple-cubic stack, face to face, on a floor inside four
# side walls, under gravity; YADE's own polyhedra (Ig2_Polyhedra_Polyhedra_PolyhedraGeom,
# the volumetric law). Every cube touches its neighbours from the first step, so the run
# measures steady contact work.
#
#   yade -n -x -j1 scenes/bench/yade/polyhedra-cubes.py [STEPS]
#
# Prints particle-steps per second of O.run(STEPS, True) (the step loop only).
import sys
import time

from yade import O, polyhedra_utils, utils
from yade.wrapper import (
    Bo1_Polyhedra_Aabb, Bo1_Wall_Aabb, ForceResetter, Ig2_Polyhedra_Polyhedra_PolyhedraGeom,
    Ig2_Wall_Polyhedra_PolyhedraGeom, InsertionSortCollider, InteractionLoop,
    Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys, Law2_PolyhedraGeom_PolyhedraPhys_Volumetric,
    NewtonIntegrator, PolyhedraMat,
)

STEPS = int(sys.argv[1]) if len(sys.argv) > 1 else 200
N = 10
a = 0.01
mat = O.materials.append(PolyhedraMat(young=1e7, poisson=0.7, frictionAngle=0.5, density=2650))
half = a / 2
cube = [[sx * half, sy * half, sz * half] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
L = N * a
O.bodies.append([
    utils.wall((0, 0, 0), axis=2, sense=1, material=mat),
    utils.wall((0, 0, 0), axis=0, sense=1, material=mat),
    utils.wall((L, 0, 0), axis=0, sense=-1, material=mat),
    utils.wall((0, 0, 0), axis=1, sense=1, material=mat),
    utils.wall((0, L, 0), axis=1, sense=-1, material=mat),
])
for i in range(N):
    for j in range(N):
        for k in range(N):
            b = polyhedra_utils.polyhedra(O.materials[mat], v=cube)
            b.state.pos = ((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a)
            O.bodies.append(b)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Polyhedra_Aabb(), Bo1_Wall_Aabb()], verletDist=0.1 * a),
    InteractionLoop(
        [Ig2_Polyhedra_Polyhedra_PolyhedraGeom(), Ig2_Wall_Polyhedra_PolyhedraGeom()],
        [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
        [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()],
    ),
    NewtonIntegrator(damping=0.3, gravity=(0, 0, -9.81)),
]
O.dt = 1e-5
O.run(1, True)  # first step: collider set-up, not timed
t0 = time.perf_counter()
O.run(STEPS, True)
wall = time.perf_counter() - t0
vmax = max(b.state.vel.norm() for b in O.bodies if not b.state.blockedDOFs)
real = sum(1 for i in O.interactions if i.isReal)
print("yade polyhedra-cubes: %d cubes, %d steps, %.3f s, %.3g particle-steps/s, %d real contacts, max |v| %.3g m/s"
      % (N ** 3, STEPS, wall, N ** 3 * STEPS / wall, real, vmax))
