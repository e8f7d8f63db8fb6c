import h5py, numpy as np, sys
nx,ny=280,493; g=4
s=h5py.File('/tmp/s28/snap/c2000/snapshots/snapshot_00001.h5')
rn=s['r_nodes'][...]; zn=s['z_nodes'][...]
i0=np.argmin(abs(rn-float(sys.argv[2])*1e-3)); j0=np.argmin(abs(zn-float(sys.argv[3])*1e-3))
f=h5py.File('/tmp/s28/snap/%s/checkpoint.h5'%sys.argv[1])
for k in ['u','v','slip_u','slip_v']:
    x=f[k][...]; 
    sh=(ny+1+2*g,nx+1+2*g)
    if x.size!=sh[0]*sh[1]: print(k,x.size); continue
    X=x.reshape(sh)[g:-g,g:-g]
    print(k)
    for j in range(j0+2,j0-3,-1): print('  z %.3f '%(zn[j]*1e3)+' '.join('%8.1f'%X[j,i] for i in range(i0-2,i0+3)))
print('r:',' '.join('%.3f'%(rn[i]*1e3) for i in range(i0-2,i0+3)))
