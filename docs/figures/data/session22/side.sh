#!/bin/bash
# usage: side.sh BIN H TEND OUT
cd /work/main
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1 CRATER_EXP_SIDESTATS=1
base="--set output.snapshot_interval=0.25e-6 --set numerics.projectile_slip=true --set numerics.slip_acceleration=free --set objects.projectile.speed=1500 --set objects.projectile.material=steel_52100_epp --set materials.steel_52100_epp.strength.yield=30e9 --set materials.steel_52100_epp.damage.spall_strength=1e12"
$1 run examples/steel_on_edm3.toml $base --set mesh.cell_size=$2 --set time.end=$3 -o $4 > $4.log 2>&1
