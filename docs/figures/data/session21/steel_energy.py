# Session 21 analysis: the steel internal energy in pure (vf > 0.99) and mixed cells, the mass
# of steel with plastic strain above 1e-3 and the range of the steel density where vf > 0.5, per
# snapshot of the run directories given.
import h5py, numpy as np, os, sys
for d in sys.argv[1:]:
    print(d)
    for fn in sorted(os.listdir(d+'/snapshots'))[2::2]:
        f=h5py.File(d+'/snapshots/'+fn)
        r=f['r_nodes'][:]; z=f['z_nodes'][:]
        V=np.pi*np.outer(np.diff(z),(r[1:]**2-r[:-1]**2))
        vf=f['volume_fraction_steel_52100_epp'][:]; rho=f['density_steel_52100_epp'][:]; e=f['sie_steel_52100_epp'][:]; ep=f['plastic_strain_steel_52100_epp'][:]
        m=vf*rho*V; E=m*e
        pure=vf>0.99; mixed=(vf>0)&~pure
        print('  t=%.2f IE pure %.2f mixed %.2f mJ; plastic (eps>1e-3) mass %.2e; rho(vf>0.5) %.0f-%.0f'%(f.attrs['time']*1e6,E[pure].sum()*1e3,E[mixed].sum()*1e3, m[ep>1e-3].sum(), rho[vf>0.5].min(), rho[vf>0.5].max()))
