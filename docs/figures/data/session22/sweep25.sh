#!/bin/bash
cd /work/main
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
/tmp/crater_s22d sweep examples/steel_on_edm3.toml --param objects.projectile.speed=1100,1500,1800,2000,2300,2685,3000,3200,3500,4500 --set mesh.cell_size=25e-6 --set time.end=4.5e-6 --set output.snapshot_interval=0 --set numerics.projectile_slip=true --set numerics.slip_acceleration=free --jobs ${1:-1} -o out/s22/sweep25_final > out/s22/sweep25_final.log 2>&1
