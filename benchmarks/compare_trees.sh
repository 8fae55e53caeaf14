#!/usr/bin/env bash
# Run the benchmarks of benchmarks/RESULTS.md alternately in two checkouts, REPS times, and keep every
# output: bash benchmarks/compare_trees.sh OLD_CHECKOUT NEW_CHECKOUT OUT_FOLDER [REPS]
# A checkout with a seasheet/ folder runs as installed (editable); an older one (top-level engine/)
# runs with PYTHONPATH set to it. Alternating old and new per benchmark spreads the machine's drift
# over both sides; benchmarks/issue11_before_after.md reads the medians of the runs' medians.
set -euo pipefail
old=$1; new=$2; out=$3; reps=${4:-3}
mkdir -p "$out"
run() {  # checkout, command
  if [ -d "$1/seasheet" ]; then (cd "$1" && env -u PYTHONPATH bash -c "$2"); else (cd "$1" && PYTHONPATH="$1" bash -c "$2"); fi
}
for rep in $(seq 1 "$reps"); do
  while read -r name cmd; do
    for side in before after; do
      tree=$old; [ "$side" = after ] && tree=$new
      echo "## $name $side $rep $(date -u +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)" >> "$out/sequence"
      run "$tree" "$cmd" > "$out/$name.$side.$rep.txt" 2>&1
    done
  done <<'LIST'
bem python3 benchmarks/bench_bem2d.py --repeat 11
strip python3 benchmarks/bench_strip.py --repeat 9
ff python3 benchmarks/bench_farfield.py --repeat 9
ff1 OPENBLAS_NUM_THREADS=1 python3 benchmarks/bench_farfield.py --repeat 9
formulas python3 benchmarks/bench_formulas.py --repeat 31
gui QT_QPA_PLATFORM=offscreen python3 benchmarks/bench_gui_latency.py
LIST
done
