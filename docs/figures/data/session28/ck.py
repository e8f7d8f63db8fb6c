import h5py, numpy as np, sys
nx,ny=280,493; g=4
s=h5py.File('/tmp/s28/snap/c2000/snapshots/snapshot_00001.h5')
rn=s['r_nodes'][...]; zn=s['z_nodes'][...]; rc=0.5*(rn[1:]+rn[:-1]); zc=0.5*(zn[1:]+zn[:-1])
def grid(f,k): return f[k][...].reshape(ny+2*g,nx+2*g)[g:-g,g:-g]
for name in sys.argv[1:]:
    f=h5py.File('/tmp/s28/snap/%s/checkpoint.h5'%name)
    D=grid(f,'damage_2'); vf=grid(f,'vf_2'); rho=grid(f,'rho_2'); e=grid(f,'eps_p_2')
    idx=np.argwhere((D>=0.5)&(vf>0))
    m=vf*rho
    print(name,'failed steel cells',len(idx), 'steel cells', (vf>0).sum(), 'D>0 cells', ((D>0)&(vf>0)).sum())
    for j,i in idx[:30]:
        print('   r %.3f z %.3f mm vf %.3g D %.3f rho %.0f eps %.2f vf_g %.3g vf_void %.3g'%(rc[i]*1e3,zc[j]*1e3,vf[j,i],D[j,i],rho[j,i],e[j,i],grid(f,'vf_1')[j,i],grid(f,'vf_0')[j,i]))
