#!/bin/bash
# The paper's own experiment (docs/paper-comparison.md): the commands that run it and the ones
# that turn its outputs into this folder's tables and figures.
#
#   docs/paper-comparison/make.sh run     STUDY_DIR   # run (or resume) every part; hours
#   docs/paper-comparison/make.sh collect STUDY_DIR   # merge what is done, diagrams, tables
#
# STUDY_DIR holds the HDF5 outputs (hundreds of MB: keep it outside the repository). Every part
# is a shard of a preset grid, so the work splits over sittings and machines; a killed part
# resumes with the same command. The default (portable) build gives the same numbers on any
# x86-64 machine, so a part regenerated elsewhere is the same part.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mode=${1:?give run or collect}
study=${2:?give the study folder}
bijam=${BIJAM:-$root/build/bijam}
mkdir -p "$study"
cd "$study"

# The paper's grid by DEM (seed 1 at all 320 points) in 8 shards; seeds 2-3 on the corner
# delta <= 0.4, X_S <= 0.3 in 2 and along the valley delta >= 0.65 in 2; FIRE on the corner,
# seeds 1-3, in 3 (shard k = seed k); FIRE on the equivalence grid at N = 1000 in 4.
parts=()
for k in 1 2 3 4 5 6 7 8; do parts+=("paper-dem paper-dem $k/8"); done
for k in 1 2; do parts+=("paper-dem-corner paper-dem-corner $k/2"); done
for k in 1 2 3; do parts+=("paper-fire-corner paper-fire-corner $k/3"); done
for k in 1 2 3 4; do parts+=("crosscheck/fire crosscheck-fire $k/4"); done
for k in 1 2; do parts+=("paper-dem-valley paper-dem-valley $k/2"); done

# The rate study: paper damping at four corner points, N = 1000, eight seeds, four rates (five
# at the first two); and N = 5000 at two of them.
rate_points=("0.15 0.1 3e-4,1e-4,3e-5,1e-5,3e-6" "0.2 0.08 3e-4,1e-4,3e-5,1e-5,3e-6"
  "0.1 0.15 3e-4,1e-4,3e-5,1e-5" "0.25 0.1 3e-4,1e-4,3e-5,1e-5")
big_points=("0.15 0.1" "0.2 0.08")

if [ "$mode" = run ]; then
  for part in "${parts[@]}"; do
    set -- $part
    "$bijam" sweep "$root/sweeps/$1.toml" -o "$2-${3%/*}.h5" --shard "$3" --jobs 1 --resume
  done
  for p in "${rate_points[@]}"; do
    set -- $p
    "$bijam" converge --delta "$1" --xs "$2" -N 1000 --seeds 1-8 --rates "$3" \
      --damping paper -o "rate-d$1-x$2.h5" --jobs 1 --resume
  done
  for p in "${big_points[@]}"; do
    set -- $p
    "$bijam" converge --delta "$1" --xs "$2" -N 5000 --seeds 1-4 --rates 1e-4,1e-5 \
      --damping paper -o "rate5000-d$1-x$2.h5" --jobs 1 --resume
  done
  exit 0
fi

[ "$mode" = collect ] || { echo "make.sh: the mode is run or collect, not '$mode'" >&2; exit 2; }
data="$here/data"
mkdir -p "$data"
# A finished shard (no parts folder left) joins its merge; an unfinished one is left out.
finished() {
  local out=()
  for f in "$@"; do [ -f "$f" ] && [ ! -d "$f.parts" ] && out+=("$f"); done
  echo "${out[@]:-}"
}
merge() { # output inputs...
  local out=$1
  shift
  local have
  have=$(finished "$@")
  [ -n "$have" ] || return 1
  rm -f "$out"
  # shellcheck disable=SC2086
  "$bijam" merge "$out" $have >/dev/null
}
for grid in paper-dem paper-dem-corner paper-dem-valley paper-fire-corner; do
  if merge "$grid.h5" "$grid"-[0-9].h5; then
    "$bijam" table "$grid.h5" --csv >"$data/$grid.csv"
  fi
done
if merge crosscheck-fire.h5 crosscheck-fire-[0-9].h5; then
  "$bijam" table crosscheck-fire.h5 --csv >"$data/crosscheck-fire.csv"
fi

report() { # name inputs...
  local name=$1
  shift
  rm -rf "$name"
  "$bijam" diagram "$@" -o "$name" --json >"$data/$name-claims.json"
  cp "$name/fig1c_map.png" "$here/$name-fig1c.png"
  cp "$name/fig2_fractions.png" "$here/$name-fig2.png"
  cp "$name/report.md" "$data/$name-report.md"
}
[ -f paper-dem.h5 ] && report dem5000 paper-dem.h5 $(for g in paper-dem-corner paper-dem-valley; do
  [ -f $g.h5 ] && echo $g.h5
done)
[ -f paper-fire-corner.h5 ] && report fire5000-corner paper-fire-corner.h5
[ -f crosscheck-fire.h5 ] && report fire1000 crosscheck-fire.h5

# The rate studies as they stand: their tables, and their verdicts made again by reanalyse
# (which re-locates the stored runs and simulates nothing).
for f in rate-d*.h5 rate5000-d*.h5; do
  [ -f "$f" ] || continue
  case $f in *-verdicts.h5) continue ;; esac
  name=${f%.h5}
  /usr/bin/python3 "$here/summarise.py" table "$f" >"$data/$name.csv"
  "$bijam" reanalyse "$f" -o "$name-verdicts.h5" --force --json >"$data/$name-verdicts.json"
done
/usr/bin/python3 "$here/rate_units.py" >"$here/rate_units.md"
/usr/bin/python3 "$here/summarise.py" "$data" >"$here/summary.md"
echo "collected into $here"
