#!/bin/bash
# usage: run.sh BIN H TEND OUT [extra --set ...]; env passes through
cd /work/main
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
bin=$1; h=$2; te=$3; out=$4; shift 4
base="--set output.snapshot_interval=0.25e-6 --set numerics.projectile_slip=true --set numerics.slip_acceleration=free --set objects.projectile.speed=1500 --set objects.projectile.material=steel_52100_epp --set materials.steel_52100_epp.strength.yield=30e9 --set materials.steel_52100_epp.damage.spall_strength=1e12"
$bin run examples/steel_on_edm3.toml $base --set mesh.cell_size=$h --set time.end=$te -o $out "$@" > $out.log 2>&1
