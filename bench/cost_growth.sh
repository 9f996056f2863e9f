#!/bin/bash
# Cost growth of the inner loops from N = 10^3 to 10^5 (issue 10): time per
# particle-step of FIRE and DEM and the peak memory per disk, one process per N.
#   bench/cost_growth.sh BUILD_DIR [steps] [repeats] [hilbert|random]
# (each stretch timed `repeats` times, the fastest kept; "random": disks relabelled
# in random order, as before the Hilbert order)
set -euo pipefail
build=${1:-build}
steps=${2:-1000}
repeats=${3:-5}
order=${4:-hilbert}
for n in 1000 10000 100000; do
  "$build/bench/bench_cost_growth" "$n" "$steps" "$repeats" "$order" | if [ "$n" = 1000 ]; then cat; else tail -1; fi
done
