# Session 21 analysis (run with /usr/bin/python3 on run directories that have snapshots): the
# projectile (steel) and target (graphite) kinetic and internal energy in each snapshot, from
# cell-averaged velocities (so the totals fall short of the exact ones by the velocity jump of
# the mixed cells), and the graphite internal energy in cells that also hold steel.
import h5py, numpy as np, sys, os, csv
for d in sys.argv[1:]:
    hist = list(csv.DictReader(open(d + '/history.csv')))
    ht = np.array([float(r['time']) for r in hist]); hz = np.array([float(r['projectile_tip_z']) for r in hist]); hv = np.array([float(r['projectile_velocity_z']) for r in hist])
    print(d)
    print('  t_us  tip/dp  v_p   KE_s   IE_s  | KE_g   IE_g  (mixed-cell IE_g)  | total   [mJ]')
    for fn in sorted(os.listdir(d + '/snapshots')):
        f = h5py.File(d + '/snapshots/' + fn)
        t = f.attrs.get('time', None)
        r = f['r_nodes'][:]; z = f['z_nodes'][:]
        V = np.pi * np.outer(np.diff(z), (r[1:]**2 - r[:-1]**2))
        u = f['velocity_r'][:]; w = f['velocity_z'][:]
        ke = 0.5 * (u**2 + w**2)
        out = {}
        vfs = f['volume_fraction_steel_52100_epp'][:]; vfg = f['volume_fraction_edm3_yg1'][:]
        for tag, vf in (('s', vfs), ('g', vfg)):
            name = 'steel_52100_epp' if tag == 's' else 'edm3_yg1'
            m = vf * f['density_' + name][:] * V
            out['KE' + tag] = (m * ke).sum(); out['IE' + tag] = (m * f['sie_' + name][:]).sum()
            if tag == 'g':
                mixed = (vfs > 0) & (vfg > 0)
                out['IEgmix'] = (m * f['sie_' + name][:])[mixed].sum()
        tt = t if t is not None else float('nan')
        i = np.argmin(abs(ht - tt)) if t is not None else 0
        print('  %.2f  %5.2f  %5.0f  %6.2f %6.2f | %6.2f %6.2f (%6.2f) | %6.2f' % (tt * 1e6, -hz[i] / 0.5e-3, -hv[i], out['KEs'] * 1e3, out['IEs'] * 1e3, out['KEg'] * 1e3, out['IEg'] * 1e3, out['IEgmix'] * 1e3, 1e3 * (out['KEs'] + out['IEs'] + out['KEg'] + out['IEg'])))
