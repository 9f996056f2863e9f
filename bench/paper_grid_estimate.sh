#!/bin/bash
# Estimate of the wall time of the paper's grid (sweeps/paper.toml: FIRE, Hertz,
# N = 5000, 16 size ratios x 20 compositions x 3 realisations = 960 packings) on
# a machine with CORES cores, from a stratified sample of its points: the four
# corners of (delta, X_S) and the centre, one seed each. Each packing runs on one
# core (the sweep runs CORES at a time), so wall = sum of CPU times / CORES.
#   bench/paper_grid_estimate.sh BUILD_DIR [CORES] [N]
set -euo pipefail
build=${1:-build}
cores=${2:-2}
n=${3:-5000}
tasks=960
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf "%6s %6s %6s %12s %8s\n" delta xs N cpu_s phi_J1
total=0
count=0
for point in "0.1 0.05" "0.1 1.0" "0.9 0.05" "0.9 1.0" "0.5 0.5"; do
  set -- $point
  /usr/bin/time -f "%U %S" -o "$tmp/time" "$build/bijam" run --backend fire --contact hertz \
    --delta "$1" --xs "$2" -N "$n" --seed 1 --json -o "$tmp/run.h5" --force >"$tmp/json" 2>/dev/null
  cpu=$(awk '{print $1 + $2}' "$tmp/time")
  phi=$(/usr/bin/python3 -c "import json; print(round(json.load(open('$tmp/json'))['phi_J1'], 5))")
  printf "%6s %6s %6s %12.1f %8s\n" "$1" "$2" "$n" "$cpu" "$phi"
  total=$(awk -v a="$total" -v b="$cpu" 'BEGIN{print a + b}')
  count=$((count + 1))
done
awk -v t="$total" -v c="$count" -v k="$tasks" -v m="$cores" 'BEGIN{
  mean = t / c
  printf "mean %.1f CPU s per packing; %d packings on %d cores: %.2f h wall\n", mean, k, m, mean * k / m / 3600
}'
