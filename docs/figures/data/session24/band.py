# The "rigid" sphere's plastic strain by snapshot (session 24): mass share above 1 % plastic
# strain (all cells and pure cells), the largest strain, the density range where vf > 1/2, and
# where the pure cells above 1 % lie relative to the centroid. Usage: band.py RUN_DIR
import glob, sys
import h5py
import numpy as np

mat = 'steel_52100_epp'
for fn in sorted(glob.glob(sys.argv[1] + '/snapshots/*.h5')):
    f = h5py.File(fn, 'r')
    vf = f['volume_fraction_' + mat][:]
    rho = f['density_' + mat][:]
    ep = f['plastic_strain_' + mat][:]
    r, z = f['r_nodes'][:], f['z_nodes'][:]
    rc, zc = 0.5 * (r[1:] + r[:-1]), 0.5 * (z[1:] + z[:-1])
    vol = 2 * np.pi * rc[None, :] * np.diff(r)[None, :] * np.diff(z)[:, None]
    m = vf * rho * vol
    M = m.sum()
    zcen = (m * zc[:, None]).sum() / M
    hi, pure = ep > 0.01, vf > 0.99
    line = '%s t=%.2e s: ep>1%% %.2e of the mass (pure cells %.2e), max ep %.3f, rho(vf>1/2) %.0f-%.0f' % (
        fn.split('/')[-1], f.attrs.get('time', np.nan), m[hi].sum() / M, m[hi & pure].sum() / M,
        ep[vf > 1e-6].max(), rho[vf > 0.5].min(), rho[vf > 0.5].max())
    if (hi & pure).any():
        jj, ii = np.nonzero(hi & pure)
        line += '; pure ep>1%%: r %.3f-%.3f mm, z-z_c %+.3f..%+.3f mm' % (
            rc[ii].min() * 1e3, rc[ii].max() * 1e3, (zc[jj].min() - zcen) * 1e3, (zc[jj].max() - zcen) * 1e3)
    print(line)
