#!/bin/bash
# Issue 26's 3D studies (docs/three-dimensions.md): the commands that run them and the ones that
# copy their reports into this folder.
#
#   docs/three-dimensions/make.sh run     STUDY_DIR [PART...]  # run (or resume) the parts; hours
#   docs/three-dimensions/make.sh collect STUDY_DIR            # reports and tables into data/
#
# PARTS: validation (bijam scaling of the 50:50 mixture and of monodisperse spheres, harmonic,
# and the 50:50 mixture with Hertz; about 30 min on two cores), fire-corner-K and dem-corner-K
# for K = 1..4 (the 3D corner grid, sweeps/sphere-{fire,dem}-corner.toml, in four shards each).
# Without PARTs every part runs, the validation first. STUDY_DIR holds the HDF5 outputs (the
# grid's are hundreds of MB: keep it outside the repository); a killed part resumes with the same
# command, and the portable build gives the same numbers on any x86-64 machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mode=${1:?give run or collect}
study=${2:?give the study folder}
shift 2
bijam=${BIJAM:-$root/build/bijam}
jobs=${JOBS:-2}
mkdir -p "$study"
cd "$study"

fifty=(--dimension 3 --delta 0.714285714 --fn 0.5)
mono=(--dimension 3 --delta 1 --fn 0)
sizes=256,512,1024,2048,4096
shards=4

validation() {
  "$bijam" scaling "${fifty[@]}" --contact harmonic --protocols quench --sizes $sizes \
    --seeds 1-4 --above-points 6 --jobs "$jobs" -o scaling3d-5050-quench.h5 --resume
  "$bijam" scaling "${mono[@]}" --contact harmonic --protocols quench --sizes $sizes \
    --seeds 1-4 --above-points 6 --jobs "$jobs" -o scaling3d-mono-quench.h5 --resume
  "$bijam" scaling "${fifty[@]}" --contact hertz --protocols quench --sizes 1024 \
    --seeds 1-4 --above-points 6 --jobs "$jobs" -o scaling3d-5050-hertz.h5 --resume
}
corner() { # backend shard
  "$bijam" sweep "$root/sweeps/sphere-$1-corner.toml" -o "sphere-$1-corner-$2.h5" \
    --shard "$2/$shards" --jobs "$jobs" --resume
}

if [ "$mode" = run ]; then
  parts=("$@")
  if [ ${#parts[@]} -eq 0 ]; then
    parts=(validation)
    for k in $(seq 1 $shards); do parts+=("fire-corner-$k" "dem-corner-$k"); done
  fi
  for part in "${parts[@]}"; do
    case $part in
      validation) validation ;;
      fire-corner-[1-9] | dem-corner-[1-9]) corner "${part%%-*}" "${part##*-}" ;;
      *) echo "make.sh: no part '$part' (validation, fire-corner-K, dem-corner-K)" >&2; exit 2 ;;
    esac
  done
  exit 0
fi

[ "$mode" = collect ] || { echo "make.sh: the mode is run or collect, not '$mode'" >&2; exit 2; }
data="$here/data"
mkdir -p "$data"
for name in scaling3d-5050-quench scaling3d-mono-quench scaling3d-5050-hertz; do
  [ -f "$name/report.md" ] || continue
  mkdir -p "$data/$name"
  cp "$name"/report.md "$name"/*.dat "$name"/*.gp "$data/$name/"
  cp "$name"/*.png "$data/$name/"
done
# A finished shard (no parts folder left) joins its merge; an unfinished one is left out.
for backend in fire dem; do
  have=()
  for f in sphere-$backend-corner-[0-9].h5; do
    [ -f "$f" ] && [ ! -d "$f.parts" ] && have+=("$f")
  done
  [ ${#have[@]} -gt 0 ] || continue
  rm -f "sphere-$backend-corner.h5"
  "$bijam" merge "sphere-$backend-corner.h5" "${have[@]}" >/dev/null
  "$bijam" table "sphere-$backend-corner.h5" --csv >"$data/sphere-$backend-corner.csv"
  rm -rf "sphere-$backend-corner"
  "$bijam" diagram "sphere-$backend-corner.h5" -o "sphere-$backend-corner" \
    --json >"$data/sphere-$backend-corner-claims.json"
  cp "sphere-$backend-corner/report.md" "$data/sphere-$backend-corner-report.md"
done
echo "collected into $data"
