#!/bin/bash
# Threads inside one run (issue 27): wall ns per particle-step of a FIRE minimisation and of
# a DEM stretch at T = 1 and T = 2, alternated (T = 1, 2, 1, 2) so that a load that comes and
# goes hits both, for N = 10^4, 10^5, 10^6; the speed-up is the better T = 1 over the better
# T = 2. The checksums of the final positions must agree between T = 1 and T = 2.
#   bench/threads.sh BUILD_DIR [sizes]   (sizes default "10000 100000 1000000")
set -euo pipefail
build=${1:-build}
sizes=${2:-10000 100000 1000000}
printf '%8s %14s %14s %8s %14s %14s %8s %8s %s\n' N fire_T1 fire_T2 speedup dem_T1 dem_T2 \
  speedup B/disk same_bits
for n in $sizes; do
  steps=$((20000000 / n)); [ "$steps" -gt 2000 ] && steps=2000; [ "$steps" -lt 20 ] && steps=20
  rows=()
  for t in 1 2 1 2; do
    rows+=("$("$build/bench/bench_threads" "$n" "$steps" "$t" 1 | tail -1)")
  done
  printf '%s\n' "${rows[@]}" | awk -v n="$n" '
    { t = $3; f = $4; d = $5; mem[t] = $7; fs[t] = fs[t] " " $8; ds[t] = ds[t] " " $9
      if (!(t in bf) || f < bf[t]) bf[t] = f; if (!(t in bd) || d < bd[t]) bd[t] = d
      if (!(t in cf)) { cf[t] = $8; cd[t] = $9 } else if (cf[t] != $8 || cd[t] != $9) bad = 1 }
    END { same = (cf[1] == cf[2] && cd[1] == cd[2] && !bad) ? "yes" : "NO"
          printf "%8d %14.2f %14.2f %7.2fx %14.2f %14.2f %7.2fx %8d %s\n", n, bf[1], bf[2],
                 bf[1] / bf[2], bd[1], bd[2], bd[1] / bd[2], mem[2], same }'
done
