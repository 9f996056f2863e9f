#!/bin/bash
# Regenerates the LAMMPS-written configurations `bijam analyse` is tested on
# (tests/test_analyse_cli.cpp), with LAMMPS' own per-atom contact counts and virial
# pressure beside them. Needs Debian's lammps (apt-get install -y lammps) and a
# bijam binary; the outputs are committed, so the test suite needs neither.
#
#   tests/data/lammps/make.sh [BIJAM]
#
# lattice.*: a square lattice (LAMMPS' sq2, constant 0.999) of large disks (d = 1)
#   with a small one (d = 0.42) at each cell's centre: every large disk touches 4
#   large and 4 small, every small 4 large, so Z, the classes and the virial
#   pressure are known in closed form.
# jammed.*: bijam's FIRE J1 state (N = 128, delta 0.5, X_S 0.3, seed 3) read by
#   LAMMPS and compressed affinely by 0.2 % in each direction: disordered, with
#   rattlers.
set -euo pipefail
[ -n "${KEEP:-}" ] && set -x
here=$(cd "$(dirname "$0")" && pwd)
bijam=${1:-$here/../../../build/bijam}
command -v lmp > /dev/null || { echo "no lmp on PATH: apt-get install -y lammps" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# Hertz as bijam's with E* = 1: F = (4/3) sqrt(R*) alpha^(3/2) (bench/lammps_compare.sh).
law='pair_style granular
pair_coeff * * hertz 1.3333333333333333 0.9 tangential linear_nohistory 0.0 0.0 damping tsuji
comm_modify vel yes
neighbor 0.3 bin
compute contacts all contact/atom
compute pvir all pressure NULL virial
thermo_style custom step c_pvir
thermo_modify norm no format float %.17g'

cat > lattice.in <<IN
units si
dimension 2
atom_style sphere
boundary p p p
lattice sq2 0.999
region box block 0 6 0 6 -0.5 0.5
create_box 2 box
create_atoms 1 box basis 1 1 basis 2 2
set type 1 diameter 1.0
set type 2 diameter 0.42
set type * density 1.0
$law
dump snapshot all custom 1 lattice.dump id type x y z radius c_contacts
dump_modify snapshot format float %.17g
run 0
write_data lattice.data
IN

"$bijam" run --backend fire --delta 0.5 --xs 0.3 -N 128 --seed 3 -o run.h5 --quiet > /dev/null
"$bijam" export run.h5 --state J1 -o j1.data > /dev/null
cat > jammed.in <<IN
units si
dimension 2
atom_style sphere
boundary p p p
read_data j1.data
change_box all x scale 0.998 y scale 0.998 remap
$law
dump snapshot all custom 1 jammed.dump id type x y z radius c_contacts
dump_modify snapshot format float %.17g
run 0
write_data jammed.data
IN

: > "$here/lammps_pressure.txt"
for c in lattice jammed; do
  lmp -in $c.in -log $c.log -screen none
  # The thermo line after "Step c_pvir" is step 0's virial pressure.
  p=$(awk '/Step +c_pvir/ {getline; print $2; exit}' $c.log)
  echo "$c $p" >> "$here/lammps_pressure.txt"
  cp $c.data $c.dump "$here/"
done
sed -n 's/.*version \(.*\), timestep.*/LAMMPS \1/p' lattice.data > "$here/lammps_version.txt"
echo "written: $(ls "$here")"
