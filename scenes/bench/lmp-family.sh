#!/usr/bin/env bash
# Run the LAMMPS or LIGGGHTS spheres-grid-N benchmark serially and print one
# summary line in the same format as the YADE script and run-all.sh expect:
#
#   lammps spheres-grid-20 threads=1 particles=8000 steps=2000 wall=1.234s particle-steps/s=1.30e+07
#   sanity: ...
#
# Usage: scenes/bench/lmp-family.sh lammps|liggghts [N]      (default N = 20)
#        (lammps/run.sh and liggghts/run.sh call this)
# Env:   LMP        LAMMPS executable (default: lmp)
#        LIGGGHTS   LIGGGHTS executable (default: liggghts)
#
# wall is the code's own "Loop time" of the timed `run 2000`, so setup and
# start-up are not counted (both codes share LAMMPS's output format, hence one
# script). The full output goes to stderr with VERBOSE=1.
set -uo pipefail

code=${1:?usage: lmp-family.sh lammps|liggghts [N]}
N=${2:-20}
case "$code" in
    lammps)   exe=${LMP:-lmp} ;;
    liggghts) exe=${LIGGGHTS:-liggghts} ;;
    *) echo "lmp-family.sh: unknown code '$code' (expected lammps or liggghts)" >&2; exit 2 ;;
esac
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$code

# one MPI rank (no mpirun), one OpenMP thread
export OMP_NUM_THREADS=1

# run in a scratch directory so nothing (log.cite, ...) lands in the tree
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! out=$(cd "$work" && "$exe" -in "$here/spheres-grid.in" -var N "$N" \
                               -log none -nocite 2>&1); then
    printf '%s\n' "$out" >&2
    echo "$code spheres-grid-$N: run failed" >&2
    exit 1
fi
[ "${VERBOSE:-0}" != 0 ] && printf '%s\n' "$out" >&2

# "Loop time of 0.162387 on 1 procs for 2000 steps with 1000 atoms" (the
# timed run; the zero-step sanity run after it prints its own line)
loop=$(grep -m1 '^Loop time of .* for 2000 steps' <<<"$out")
if [ -z "$loop" ]; then
    printf '%s\n' "$out" >&2
    echo "$code spheres-grid-$N: no 'Loop time' line" >&2
    exit 1
fi
omp=$(grep -m1 'MPI tasks x' <<<"$out" | sed -n 's/.* x \([0-9]*\) OpenMP threads.*/\1/p')
awk -v code="$code" -v n="$N" -v omp="${omp:-1}" '{
    t = $4; procs = $6; steps = $9; atoms = $12
    printf "%s spheres-grid-%d threads=%d particles=%d steps=%d wall=%.3fs particle-steps/s=%.2e\n",
           code, n, procs * omp, atoms, steps, t, atoms * steps / t
    printf "sanity: loop_time=%ss procs=%d omp_threads=%d\n", t, procs, omp
}' <<<"$loop"
grep '^sanity:' <<<"$out"
