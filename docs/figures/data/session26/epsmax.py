# Where the projectile's largest plastic strain sits in a run's last snapshot (cells where its fraction >= 0.5).
# usage: /usr/bin/python3 epsmax.py RUN_DIR [MATERIAL]   (MATERIAL: the projectile's, default steel_52100_jc)
import sys, glob, h5py, numpy as np
run = sys.argv[1]
mat = sys.argv[2] if len(sys.argv) > 2 else 'steel_52100_jc'
f = sorted(glob.glob(run + '/snapshots/*.h5'))[-1]
h = h5py.File(f)
vf = h['volume_fraction_' + mat][...]; ep = h['plastic_strain_' + mat][...]
dm = h['damage_' + mat][...]; rho = h['density_' + mat][...]
r = h['r_nodes'][...]; z = h['z_nodes'][...]
print('shape', vf.shape, 'r', r.shape, 'z', z.shape)
pres = vf >= 0.5
e = np.where(pres, ep, -1)
idx = np.unravel_index(np.argmax(e), e.shape)
print('max eps', e[idx], 'at', idx, 'vf', vf[idx], 'damage', dm[idx])
# neighbours
a, b = idx
sl = (slice(max(a-2,0), a+3), slice(max(b-2,0), b+3))
np.set_printoptions(precision=2, suppress=True, linewidth=150)
print('vf around\n', vf[sl]); print('eps around\n', ep[sl]); print('damage around\n', dm[sl])
# mass-weighted distribution over steel cells (volume in rz ~ r)
rc = 0.5*(r[1:]+r[:-1]) if r.ndim == 1 else None
w = vf * rho
if rc is not None:
    w = w * (rc[None, :] if vf.shape[1] == rc.size else rc[:, None])
tot = w.sum()
for thr in [0.5, 1, 2, 5, 10]:
    print(f'mass fraction with eps > {thr}:', w[ep > thr].sum() / tot, ' present cells:', int(((ep > thr) & pres).sum()))
# connected body: count present cells
print('present cells', int(pres.sum()))
