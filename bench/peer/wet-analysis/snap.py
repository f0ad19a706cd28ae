import h5py, numpy as np, sys
f = h5py.File(sys.argv[1], 'r')
s = f['snapshots/0001_suction_path']
x = s['position'][...]; R = s['radius'][...]; bmin = s['box_min'][...]; bmax = s['box_max'][...]
mp = s['meniscus_pair'][...]; mv = s['meniscus_volume'][...]
du = s.attrs['suction']; g = 0.073
Vbox = np.prod(bmax - bmin); Vg = (4/3*np.pi*R**3).sum()
print('suction', du, 'N', len(R), 'Vbox', Vbox, 'porosity', 1 - Vg/Vbox)
print('menisci', len(mv), 'Km', 2*len(mv)/len(R), 'Sr from snapshot volumes', 100*mv.sum()/(Vbox - Vg))
i, j = mp[:, 0], mp[:, 1]
d = np.linalg.norm(x[j] - x[i], axis=1); Un = d - R[i] - R[j]
R2 = np.maximum(R[i], R[j]); R1 = np.minimum(R[i], R[j]); r = R2/R1; us = du*R2/g
print('Un>0 menisci', (Un > 0).sum(), 'max Un/R2', (Un/R2).max())
print('r range', r.min(), r.max(), 'mean r', r.mean(), 'u* range', us.min(), us.max())
Vs = mv/R2**3
print('mean V per meniscus %.4g m3; mean V* %.4g; mean R2 %.4g' % (mv.mean(), Vs.mean(), R2.mean()))
np.savez(sys.argv[2], r=r, us=us, R2=R2, V=mv, Un=Un, Vbox=Vbox, Vg=Vg, N=len(R), du=du)
# contacts in the friction snapshot
s0 = f['snapshots/0000_friction']
print('dry contacts (friction end):', s0['contact_pair'].shape[0], ' -> 2C/N =', 2*s0['contact_pair'].shape[0]/len(R))
