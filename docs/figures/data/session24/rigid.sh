#!/bin/bash
# usage: rigid.sh BIN H OUT [extra]; the session-22 rigid sphere (EPP Y=30 GPa, no spall) at 1500 m/s, free slip, 4.5 us
cd /work/main
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
bin=$1; h=$2; out=$3; shift 3
$bin run examples/steel_on_edm3.toml --set output.snapshot_interval=0 --set numerics.projectile_slip=true --set numerics.slip_acceleration=free --set objects.projectile.speed=1500 --set objects.projectile.material=steel_52100_epp --set materials.steel_52100_epp.strength.yield=30e9 --set materials.steel_52100_epp.damage.spall_strength=1e12 --set mesh.cell_size=$h --set time.end=4.5e-6 -o $out "$@" > $out.log 2>&1
