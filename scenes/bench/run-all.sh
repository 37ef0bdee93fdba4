#!/usr/bin/env bash
# Run the spheres-grid-N benchmark with SudoDEM-NG, YADE, LAMMPS and LIGGGHTS
# side by side in one go, then SudoDEM-NG's superellipsoid benchmarks, and print
# a Markdown report on stdout (progress and failures go to stderr).
#
#   scenes/bench/run-all.sh                       # N = 10 20 30, 1k 8k, 1 thread
#   SIZES="20" THREADS="1 2" REPEAT=3 scenes/bench/run-all.sh > bench.md
#   SIZES="" SUPERELLIPSOIDS="8k" CODES=ours scenes/bench/run-all.sh
#
# The superellipsoids-K benchmarks start from a settled packing,
# out/superellipsoids-K-settle/packing.sdck, written by
# superellipsoids-K-settle.json. When it is missing (or older than the settle
# scene, or refused by this build) it is prepared first; the preparation is
# reported separately and not counted in the benchmark's timing.
#
# Environment:
#   SIZES        grid sizes N (N^3 spheres)              default "10 20 30"
#   SUPERELLIPSOIDS  superellipsoid benchmarks, out of "1k 8k" (SudoDEM-NG
#                only; needs "ours" in CODES)            default "1k 8k"
#   THREADS      thread counts for SudoDEM-NG and YADE   default "1"
#                (LAMMPS and LIGGGHTS run serially: 1 process, 1 thread)
#   REPEAT       runs per case; the fastest is kept      default 1
#   CODES        subset of "ours yade lammps liggghts"   default all four
#   SUDODEM_RUN  our executable             default build/bin/sudodem-run
#   YADE, LMP, LIGGGHTS   the other executables   default yade, lmp, liggghts
#
# A code that is not installed (or a run that fails) is skipped with a note;
# the script itself only fails on bad arguments.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root" || exit 2
bench=scenes/bench

SIZES=${SIZES-10 20 30}
SUPERELLIPSOIDS=${SUPERELLIPSOIDS-1k 8k}
THREADS=${THREADS:-1}
REPEAT=${REPEAT:-1}
CODES=${CODES:-ours yade lammps liggghts}
SUDODEM_RUN=${SUDODEM_RUN:-build/bin/sudodem-run}
YADE=${YADE:-yade}
LMP=${LMP:-lmp}
LIGGGHTS=${LIGGGHTS:-liggghts}
export LMP LIGGGHTS

case $REPEAT in ''|*[!0-9]*|0) echo "REPEAT must be a positive integer" >&2; exit 2 ;; esac
for n in $SIZES; do
    case $n in ''|*[!0-9]*|0) echo "SIZES: '$n' is not a positive integer" >&2; exit 2 ;; esac
done
for t in $THREADS; do
    case $t in ''|*[!0-9]*|0) echo "THREADS: '$t' is not a positive integer" >&2; exit 2 ;; esac
done
for k in $SUPERELLIPSOIDS; do
    [ -f "$bench/superellipsoids-$k.json" ] && [ -f "$bench/superellipsoids-$k-settle.json" ] ||
        { echo "SUPERELLIPSOIDS: '$k' needs $bench/superellipsoids-$k.json and $bench/superellipsoids-$k-settle.json" >&2; exit 2; }
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

notes=()
note() { notes+=("$*"); echo "note: $*" >&2; }

declare -A label=([ours]=SudoDEM-NG [yade]=YADE [lammps]=LAMMPS [liggghts]=LIGGGHTS)
declare -A have version
declare -A res_wall=() res_particles=() res_status=()   # key: "N|code|threads"
sanity=()

# ---- which codes are there, and which versions ------------------------------
for code in $CODES; do
    case $code in
    ours)
        if [ -x "$SUDODEM_RUN" ]; then
            have[ours]=1
            version[ours]=$("$SUDODEM_RUN" --version 2>/dev/null | head -1)
            built=$(sed -n 's/.*(\([0-9a-f]\{7,\}\)\(-dirty\)\{0,1\},.*/\1/p' <<<"${version[ours]}")
            head=$(git rev-parse --short=12 HEAD 2>/dev/null || true)
            if [ -n "$built" ] && [ -n "$head" ] && [ "${head#"$built"}" = "$head" ] && [ "${built#"$head"}" = "$built" ]; then
                note "SudoDEM-NG binary was built from $built but the tree is at $head (rebuild to measure HEAD)"
            fi
        else
            note "SudoDEM-NG: $SUDODEM_RUN not found or not executable (build it first); skipped"
        fi ;;
    yade)
        if command -v "$YADE" >/dev/null 2>&1; then
            have[yade]=1
            v=$(cd "$tmp" && "$YADE" --version 2>/dev/null </dev/null | grep -m1 -i 'yade version' | sed 's/^[^:]*: *//; s/ *$//')
            p=$(dpkg-query -W -f='${Version}' yade 2>/dev/null || true)
            version[yade]="Yade ${v:-?}${p:+ (Debian package $p)}"
        else
            note "YADE: '$YADE' not installed (apt-get install yade); skipped"
        fi ;;
    lammps)
        if command -v "$LMP" >/dev/null 2>&1; then
            have[lammps]=1
            v=$(cd "$tmp" && "$LMP" -log none -h 2>/dev/null </dev/null | grep -m1 'Massively Parallel Simulator' | sed 's/.*Simulator - *//')
            p=$(dpkg-query -W -f='${Version}' lammps 2>/dev/null || true)
            version[lammps]="LAMMPS ${v:-?}${p:+ (Debian package $p)}"
        else
            note "LAMMPS: '$LMP' not installed (apt-get install lammps); skipped"
        fi ;;
    liggghts)
        if command -v "$LIGGGHTS" >/dev/null 2>&1; then
            have[liggghts]=1
            v=$(cd "$tmp" && "$LIGGGHTS" -log none -h 2>/dev/null </dev/null | grep -m1 -o 'LIGGGHTS-PUBLIC [0-9.]*')
            p=$(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || true)
            version[liggghts]="${v:-LIGGGHTS ?}${p:+ (Debian package $p)}"
        else
            note "LIGGGHTS: '$LIGGGHTS' not installed (apt-get install liggghts); skipped"
        fi ;;
    *)
        echo "CODES: unknown code '$code' (use ours yade lammps liggghts)" >&2; exit 2 ;;
    esac
done

# ---- one run: prints "wall particles" on stdout, sanity lines to $tmp/sanity
# wall is each code's own timing of the 2000-step loop (no start-up, no setup).
run_once() {
    local code=$1 n=$2 t=$3 out line
    : >"$tmp/sanity"
    case $code in
    ours)
        out=$("$SUDODEM_RUN" "$bench/spheres-grid-$n.json" --threads "$t" \
                  --out "$tmp/out-ours" --dump-final "$tmp/final.txt" 2>&1) || { printf '%s\n' "$out" >&2; return 1; }
        # "...: 2000 steps, 8000 particles, 1.234 s, 1.30e+07 particle-steps/s (1 thread)"
        line=$(grep -E -m1 ': [0-9]+ steps, [0-9]+ particles, [0-9.eE+-]+ s, ' <<<"$out") || { printf '%s\n' "$out" >&2; return 1; }
        sed -E 's/.*: [0-9]+ steps, ([0-9]+) particles, ([0-9.eE+-]+) s, .*/\2 \1/' <<<"$line"
        # final state: id x y z vx vy vz ...; bodies 0-4 are the walls
        awk -v n="$n" 'BEGIN { r = 1e-3; pi = atan2(0, -1)
                           w = 2650 * 4 / 3 * pi * r^3 * 9.81 / 1e5; vmax = 0 }
             $1 >= 5 { v = sqrt($5^2 + $6^2 + $7^2); if (v > vmax) vmax = v
                       if (zmin == "" || $4 < zmin) zmin = $4 }
             $1 == 5 { z1 = $4 }
             END { printf "sanity: z1_initial=%.9e z1_final=%.9e zmin_final=%.9e max|v|=%.3e m/s\n",
                          r - n * w, z1, zmin, vmax }' "$tmp/final.txt" >"$tmp/sanity" ;;
    yade)
        out=$("$YADE" -n -x -j"$t" "$bench/yade/spheres-grid.py" "$n" 2>&1 </dev/null) || { printf '%s\n' "$out" >&2; return 1; }
        # "yade spheres-grid-20 threads=1 particles=8000 steps=2000 wall=7.3s ..." and
        # "sanity: ... wall_precise=7.312s"
        line=$(grep -m1 "^yade spheres-grid-$n " <<<"$out") || { printf '%s\n' "$out" >&2; return 1; }
        grep '^sanity:' <<<"$out" >"$tmp/sanity"
        local wall particles
        particles=$(sed -n 's/.* particles=\([0-9]*\).*/\1/p' <<<"$line")
        wall=$(sed -n 's/.*wall_precise=\([0-9.eE+-]*\)s.*/\1/p' "$tmp/sanity")
        [ -n "$wall" ] || wall=$(sed -n 's/.* wall=\([0-9.eE+-]*\)s.*/\1/p' <<<"$line")
        echo "$wall $particles" ;;
    lammps|liggghts)
        out=$(OMP_NUM_THREADS=1 "$bench/$code/run.sh" "$n" 2>&1) || { printf '%s\n' "$out" >&2; return 1; }
        line=$(grep -m1 "^$code spheres-grid-$n " <<<"$out") || { printf '%s\n' "$out" >&2; return 1; }
        grep '^sanity:' <<<"$out" >"$tmp/sanity"
        local wall particles
        particles=$(sed -n 's/.* particles=\([0-9]*\).*/\1/p' <<<"$line")
        wall=$(sed -n 's/.*loop_time=\([0-9.eE+-]*\)s.*/\1/p' "$tmp/sanity")
        [ -n "$wall" ] || wall=$(sed -n 's/.* wall=\([0-9.eE+-]*\)s.*/\1/p' <<<"$line")
        echo "$wall $particles" ;;
    esac
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)
serial_noted=
for n in $SIZES; do
    if [ -n "${have[ours]:-}" ] && [ ! -f "$bench/spheres-grid-$n.json" ]; then
        note "SudoDEM-NG: no scene $bench/spheres-grid-$n.json; N=$n skipped for it"
    fi
    for t in $THREADS; do
        for code in $CODES; do
            [ -n "${have[$code]:-}" ] || continue
            [ "$code" = ours ] && [ ! -f "$bench/spheres-grid-$n.json" ] && continue
            if [ "$t" != 1 ] && { [ "$code" = lammps ] || [ "$code" = liggghts ]; }; then
                if [ -z "$serial_noted" ]; then
                    note "LAMMPS and LIGGGHTS are run serially only (1 process, 1 thread); THREADS other than 1 apply to SudoDEM-NG and YADE"
                    serial_noted=1
                fi
                continue
            fi
            key="$n|$code|$t"
            best= bestp= bestsan=
            for ((rep = 1; rep <= REPEAT; rep++)); do
                echo "running ${label[$code]} spheres-grid-$n threads=$t ($rep/$REPEAT)" >&2
                if got=$(run_once "$code" "$n" "$t"); then
                    read -r wall particles <<<"$got"
                    if [ -n "$wall" ] && awk -v w="$wall" 'BEGIN { exit !(w > 0) }'; then
                        if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
                            best=$wall bestp=$particles bestsan=$(cat "$tmp/sanity")
                        fi
                        continue
                    fi
                fi
                note "${label[$code]} spheres-grid-$n threads=$t: run $rep failed (output above on stderr)"
            done
            if [ -n "$best" ]; then
                res_wall[$key]=$best res_particles[$key]=$bestp res_status[$key]=ok
                while IFS= read -r s; do
                    case $s in ''|'sanity: loop_time='*) continue ;; esac
                    sanity+=("${label[$code]} spheres-grid-$n threads=$t: ${s#sanity: }")
                done <<<"$bestsan"
            else
                res_status[$key]=failed
            fi
        done
    done
done

# ---- superellipsoids-K (SudoDEM-NG only): a settled packing, fixed steps -----
declare -A sup_wall=() sup_particles=() sup_steps=() sup_status=() sup_prep=()   # key: "K|threads" (sup_prep: "K")
sup_sanity=()
# The packing the benchmark starts from, prepared when missing, older than the
# settle scene, or refused by this build (--check reads it). Results do not
# depend on the thread count, so the preparation uses the largest of THREADS.
prepare_packing() {
    local k=$1 settle=$bench/superellipsoids-$1-settle.json dir=out/superellipsoids-$1-settle
    local ck=$dir/packing.sdck pt=1 t t0 t1 out
    if [ -f "$ck" ] && [ ! "$settle" -nt "$ck" ] &&
        "$SUDODEM_RUN" -q --check "$bench/superellipsoids-$k.json" >/dev/null 2>&1; then
        sup_prep[$k]="reused $ck"
        return 0
    fi
    for t in $THREADS; do [ "$t" -gt "$pt" ] && pt=$t; done
    echo "preparing $ck: $SUDODEM_RUN $settle --threads $pt --out $dir (not timed as part of the benchmark)" >&2
    t0=$(date +%s.%N)
    out=$("$SUDODEM_RUN" "$settle" --threads "$pt" --out "$dir" 2>&1) || { printf '%s\n' "$out" >&2; return 1; }
    t1=$(date +%s.%N)
    [ -f "$ck" ] || { printf '%s\n' "$out" >&2; return 1; }
    sup_prep[$k]=$(awk -v a="$t0" -v b="$t1" -v l="$(grep -E -m1 ': [0-9]+ steps, ' <<<"$out")" -v ck="$ck" -v pt="$pt" \
        'BEGIN { n = split(l, f, ", "); sub(/^.*: /, "", f[1]); sub(/ s$/, "", f[3])
                 printf "prepared %s in this run (not counted): %s, %s, step loop %s s, %.1f s wall with loading and saving, %d thread(s)",
                        ck, f[1], f[2], f[3], b - a, pt }')
}
# one run: prints "wall particles steps" on stdout, sanity line to $tmp/sanity
run_super() {
    local k=$1 t=$2 out line
    : >"$tmp/sanity"
    out=$("$SUDODEM_RUN" "$bench/superellipsoids-$k.json" --threads "$t" \
              --out "$tmp/out-super" --dump-final "$tmp/final.txt" 2>&1) || { printf '%s\n' "$out" >&2; return 1; }
    line=$(grep -E -m1 ': [0-9]+ steps, [0-9]+ particles, [0-9.eE+-]+ s, ' <<<"$out") || { printf '%s\n' "$out" >&2; return 1; }
    sed -E 's/.*: ([0-9]+) steps, ([0-9]+) particles, ([0-9.eE+-]+) s, .*/\3 \2 \1/' <<<"$line"
    # final state: id x y z vx vy vz ...; bodies 0-4 are the walls
    awk '$1 >= 5 { v = sqrt($5^2 + $6^2 + $7^2); if (v > vmax) vmax = v
                   if (zmax == "" || $4 > zmax) zmax = $4 }
         END { printf "sanity: max|v|=%.3e m/s, highest centre z=%.4f m after the run\n", vmax, zmax }' \
        "$tmp/final.txt" >"$tmp/sanity"
}
if [ -n "${have[ours]:-}" ]; then
    for k in $SUPERELLIPSOIDS; do
        if ! prepare_packing "$k"; then
            note "SudoDEM-NG superellipsoids-$k: preparing the packing failed (output above on stderr); skipped"
            continue
        fi
        for t in $THREADS; do
            key="$k|$t"
            best= bestp= bests= bestsan=
            for ((rep = 1; rep <= REPEAT; rep++)); do
                echo "running SudoDEM-NG superellipsoids-$k threads=$t ($rep/$REPEAT)" >&2
                if got=$(run_super "$k" "$t"); then
                    read -r wall particles nsteps <<<"$got"
                    if [ -n "$wall" ] && awk -v w="$wall" 'BEGIN { exit !(w > 0) }'; then
                        if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
                            best=$wall bestp=$particles bests=$nsteps bestsan=$(cat "$tmp/sanity")
                        fi
                        continue
                    fi
                fi
                note "SudoDEM-NG superellipsoids-$k threads=$t: run $rep failed (output above on stderr)"
            done
            if [ -n "$best" ]; then
                sup_wall[$key]=$best sup_particles[$key]=$bestp sup_steps[$key]=$bests sup_status[$key]=ok
                sup_sanity+=("SudoDEM-NG superellipsoids-$k threads=$t: ${bestsan#sanity: }")
            else
                sup_status[$key]=failed
            fi
        done
    done
fi
load_after=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)

# ---- report -------------------------------------------------------------------
steps=2000
cpu=$(grep -m1 '^model name' /proc/cpuinfo 2>/dev/null | sed 's/^[^:]*: *//')
echo "# spheres-grid and superellipsoid benchmarks"
echo
echo "- date: $(date '+%Y-%m-%d %H:%M:%S %Z')"
echo "- host: $(nproc) CPUs (nproc), ${cpu:-unknown CPU}"
echo "- load average (1/5/15 min): ${load_before:-?} before, ${load_after:-?} after"
echo "- runs per case: $REPEAT (fastest kept); spheres-grid: $steps steps each; wall = each code's own timing of the step loop"
for code in $CODES; do
    [ -n "${have[$code]:-}" ] && echo "- ${label[$code]}: ${version[$code]}"
done
if [ ${#res_status[@]} -gt 0 ]; then
    echo
    echo "| scene | code | threads | particles | wall s | particle-steps/s | ratio to ours |"
    echo "| --- | --- | ---: | ---: | ---: | ---: | ---: |"
    for n in $SIZES; do
        for t in $THREADS; do
            ours_key="$n|ours|$t"
            for code in $CODES; do
                key="$n|$code|$t"
                st=${res_status[$key]:-}
                [ -n "$st" ] || continue
                if [ "$st" != ok ]; then
                    echo "| spheres-grid-$n | ${label[$code]} | $t | | failed | | |"
                    continue
                fi
                ow=${res_wall[$ours_key]:-} op=${res_particles[$ours_key]:-}
                awk -v n="$n" -v c="${label[$code]}" -v t="$t" -v p="${res_particles[$key]}" \
                    -v w="${res_wall[$key]}" -v s="$steps" -v ow="$ow" -v op="$op" 'BEGIN {
                        pss = p * s / w
                        ratio = "n/a"
                        if (ow != "" && ow > 0) ratio = sprintf("%.2f", pss / (op * s / ow))
                        printf "| spheres-grid-%d | %s | %d | %d | %.3f | %.2e | %s |\n", n, c, t, p, w, pss, ratio
                    }'
            done
        done
    done
    echo
    echo "ratio to ours = that code's particle-steps/s divided by SudoDEM-NG's for the same"
    echo "scene and thread count (above 1: faster than ours; below 1: slower)."
fi
if [ ${#sup_status[@]} -gt 0 ]; then
    echo
    echo "## superellipsoids (SudoDEM-NG; a settled packing, fixed steps)"
    echo
    echo "| scene | code | threads | particles | steps | wall s | particle-steps/s |"
    echo "| --- | --- | ---: | ---: | ---: | ---: | ---: |"
    for k in $SUPERELLIPSOIDS; do
        for t in $THREADS; do
            key="$k|$t"
            st=${sup_status[$key]:-}
            [ -n "$st" ] || continue
            if [ "$st" != ok ]; then
                echo "| superellipsoids-$k | SudoDEM-NG | $t | | | failed | |"
                continue
            fi
            awk -v k="$k" -v t="$t" -v p="${sup_particles[$key]}" -v s="${sup_steps[$key]}" -v w="${sup_wall[$key]}" \
                'BEGIN { printf "| superellipsoids-%s | SudoDEM-NG | %d | %d | %d | %.3f | %.2e |\n", k, t, p, s, w, p * s / w }'
        done
    done
    echo
    echo "wall = the step loop of the benchmark run only; the packing it starts from:"
    echo
    for k in $SUPERELLIPSOIDS; do
        [ -n "${sup_prep[$k]:-}" ] && echo "- superellipsoids-$k: ${sup_prep[$k]}"
    done
fi
if [ ${#sanity[@]} -gt 0 ]; then
    echo
    echo "Sanity (the stack starts at static equilibrium and should stay at rest):"
    echo
    for s in "${sanity[@]}"; do echo "- $s"; done
fi
if [ ${#sup_sanity[@]} -gt 0 ]; then
    echo
    echo "Sanity (the superellipsoid packings start at rest and should stay there):"
    echo
    for s in "${sup_sanity[@]}"; do echo "- $s"; done
fi
if [ ${#notes[@]} -gt 0 ]; then
    echo
    echo "Notes:"
    echo
    for s in "${notes[@]}"; do echo "- $s"; done
fi
exit 0
