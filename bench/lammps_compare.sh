#!/usr/bin/env bash
# bijam's DEM step against LAMMPS on the same configurations, one core each.
#
#   bench/lammps_compare.sh [BUILD_DIR] [N] [STEPS] [DIMENSION]
#
# bench_dem_throughput prepares each case (N disks at phi = 0.85: delta 0.9 and 0.1 at
# X_S = 0.5, the 50:50 mixture), times bijam and writes the configuration as a LAMMPS
# data file (atom_style sphere, bijam's masses m = 4 r^2) with its dt and skin. LAMMPS
# (Debian's `lammps`: apt-get install -y lammps) then runs the same steps: dimension 2,
# pair_style granular with a Hertz normal force F = (4/3) sqrt(R*) alpha^(3/2) (k_N = 4/3,
# as bijam's E* = 1), Tsuji damping at e = 0.9 and zero tangential force, fix
# nve/sphere disc, the same time step, the same skin, lists checked every step.
# Prints both rates and their ratio, and both virial pressures (same forces?).
# DIMENSION 3 (default 2): spheres at phi = 0.70 in a periodic cube (delta 0.9 X_S 0.5, delta
# 0.4 X_S 0.3, 50:50; X_S by volume), masses (2r)^3, dimension 3, fix nve/sphere without disc.
set -euo pipefail
build=${1:-build}
n=${2:-5000}
steps=${3:-4000}
dimension=${4:-2}
case $dimension in
  2) cases="delta0.9_xs0.5 delta0.1_xs0.5 mix50_50"; integrate="fix 1 all nve/sphere disc
fix 2 all enforce2d" ;;
  3) cases="delta0.9_xs0.5 delta0.4_xs0.3 mix50_50"; integrate="fix 1 all nve/sphere" ;;
  *) echo "DIMENSION must be 2 or 3, not $dimension" >&2; exit 2 ;;
esac
here=$(cd "$(dirname "$0")" && pwd)
bench="$build/bench/bench_dem_throughput"
[ -x "$bench" ] || { echo "no $bench: build the bench_dem_throughput target first" >&2; exit 1; }
command -v lmp > /dev/null || { echo "no lmp on PATH: apt-get install -y lammps" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "== bijam ($bench $n $steps --dimension $dimension)"
"$bench" "$n" "$steps" --dimension "$dimension" --write-lammps "$work/cfg" | tee "$work/bijam.txt"

echo
echo "rates in million particle-steps per CPU second"
printf "%-16s %14s %14s %8s %14s %14s\n" case "bijam" "LAMMPS" ratio \
  "P_vir bijam" "P_vir LAMMPS"
for case in $cases; do
  dt=$(awk '$1=="dt"{print $2}' "$work/cfg_$case.vars")
  skin=$(awk '$1=="skin"{print $2}' "$work/cfg_$case.vars")
  p_bijam=$(awk '$1=="virial_pressure"{print $2}' "$work/cfg_$case.vars")
  cat > "$work/in.$case" << EOF
dimension $dimension
units lj
atom_style sphere
boundary p p p
newton off
comm_modify vel yes
read_data $work/cfg_$case.data
pair_style granular
pair_coeff * * hertz 1.3333333333333333 0.9 tangential linear_nohistory 0.0 0.0 damping tsuji
neighbor $skin bin
neigh_modify delay 0 every 1 check yes
$integrate
timestep $dt
compute pvir all pressure NULL virial
thermo_style custom step c_pvir
thermo_modify norm no
thermo $steps
run $steps
EOF
  OMP_NUM_THREADS=1 lmp -in "$work/in.$case" -log none > "$work/lmp_$case.txt" 2>&1 || {
    cat "$work/lmp_$case.txt" >&2
    exit 1
  }
  # The pressure check: LAMMPS's virial counts every pair force, the dashpot's too, and bijam's
  # the elastic forces only; a zero-step run without damping (e = 1) compares the same forces.
  sed -e 's/hertz 1.3333333333333333 0.9/hertz 1.3333333333333333 1.0/' \
    -e 's/^thermo_modify norm no$/thermo_modify norm no format float %.12g/' \
    -e "s/^run $steps$/run 0/" "$work/in.$case" > "$work/in0.$case"
  OMP_NUM_THREADS=1 lmp -in "$work/in0.$case" -log none > "$work/lmp0_$case.txt" 2>&1 || {
    cat "$work/lmp0_$case.txt" >&2
    exit 1
  }
  loop=$(awk '/^Loop time of/{print $4}' "$work/lmp_$case.txt")
  # Wall time times the "% CPU use" LAMMPS reports: its CPU time, comparable with
  # bijam's CPU-time rate on a machine shared with other work.
  cpu_use=$(awk '/% CPU use/{for (i = 1; i <= NF; ++i) if ($i ~ /%$/) {sub("%", "", $i); print $i; exit}}' \
    "$work/lmp_$case.txt")
  loop=$(awk -v t="$loop" -v u="${cpu_use:-100}" 'BEGIN{print t * u / 100}')
  # The first thermo line (step 0) holds the virial pressure of the start.
  p_lmp=$(awk '/^ *Step/{getline; print $2; exit}' "$work/lmp0_$case.txt")
  rate_lmp=$(awk -v t="$loop" -v n="$n" -v s="$steps" 'BEGIN{printf "%.3f", n*s/t/1e6}')
  rate_bijam=$(awk -v c="$case" '$1==c{print $NF}' "$work/bijam.txt")
  ratio=$(awk -v a="$rate_bijam" -v b="$rate_lmp" 'BEGIN{printf "%.2f", a/b}')
  printf "%-16s %14s %14s %8s %14.10g %14.10g\n" "$case" "$rate_bijam" "$rate_lmp" "$ratio" \
    "$p_bijam" "$p_lmp"
done
