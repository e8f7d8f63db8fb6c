#!/bin/bash
# usage: jc.sh BIN H SPEED OUT [extra]; JC, Yg1, free slip, 4.5 us
cd /work/main
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
bin=$1; h=$2; v=$3; out=$4; shift 4
$bin run examples/steel_on_edm3.toml --set time.end=4.5e-6 --set output.snapshot_interval=0 --set numerics.projectile_slip=true --set numerics.slip_acceleration=free --set objects.projectile.speed=$v --set mesh.cell_size=$h -o $out "$@" > $out.log 2>&1
