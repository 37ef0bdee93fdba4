#!/usr/bin/env bash
# The LIGGGHTS spheres-grid-N benchmark: scenes/bench/liggghts/run.sh [N] (default 20).
# The work is done by ../lmp-family.sh, shared with the other LAMMPS-family code.
exec "$(dirname "${BASH_SOURCE[0]}")/../lmp-family.sh" liggghts "$@"
