import h5py, numpy as np, sys
nx,ny=280,493; g=4
s=h5py.File('/tmp/s28/snap/c2000/snapshots/snapshot_00001.h5')
rn=s['r_nodes'][...]; zn=s['z_nodes'][...]; rc=0.5*(rn[1:]+rn[:-1]); zc=0.5*(zn[1:]+zn[:-1])
i0=np.argmin(abs(rc-float(sys.argv[2])*1e-3)); j0=np.argmin(abs(zc-float(sys.argv[3])*1e-3))
f=h5py.File('/tmp/s28/snap/%s/checkpoint.h5'%sys.argv[1])
def grid(k): return f[k][...].reshape(ny+2*g,nx+2*g)[g:-g,g:-g]
F={k:grid(k) for k in ['vf_0','vf_1','vf_2','rho_2','damage_2','eps_p_2','sie_2']}
for j in range(j0+2,j0-3,-1):
    print('z %.3f '%(zc[j]*1e3)+' | '.join('s%.3f v%.2f g%.2f rho%.0f D%.2f'%(F['vf_2'][j,i],F['vf_0'][j,i],F['vf_1'][j,i],F['rho_2'][j,i],F['damage_2'][j,i]) for i in range(i0-2,i0+3)))
print('r:',' '.join('%.3f'%(rc[i]*1e3) for i in range(i0-2,i0+3)))
