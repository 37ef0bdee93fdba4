#!/usr/bin/env bash
# The LAMMPS spheres-grid-N benchmark: scenes/bench/lammps/run.sh [N] (default 20).
# The work is done by ../lmp-family.sh, shared with the other LAMMPS-family code.
exec "$(dirname "${BASH_SOURCE[0]}")/../lmp-family.sh" lammps "$@"
