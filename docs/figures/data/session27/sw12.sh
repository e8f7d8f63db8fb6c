#!/bin/bash
# usage: sw12.sh OUT SPEEDS [--set ...]; run from the repository root. The session 27 sweeps:
# JC (or --set objects.projectile.material=steel_52100_epp), Yg1, free slip, 12.5 um, 4.5 us.
# The deck's snapshots (every 1 us) are on, which clips the time step at those times: the PPD
# moves by up to 0.4 % and the crater edge by a cell or two against the test's runs without them.
out=$1; sp=$2; shift 2
${CRATER:-build/release/crater} sweep examples/steel_on_edm3.toml --param objects.projectile.speed=$sp \
  --set mesh.cell_size=12.5e-6 --set time.end=4.5e-6 --set numerics.projectile_slip=true \
  --set 'numerics.slip_acceleration="free"' --jobs 2 -o "$out" "$@" > "$out.log" 2>&1
