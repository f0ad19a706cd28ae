import numpy as np, h5py, sys
from scipy.interpolate import RegularGridInterpolator as RGI
g = 0.073
cli = np.load('cligrid.npz')
L = lambda k, f=np.log: RGI((cli['r'], np.log(cli['u'])), f(cli[k]), method='cubic')
lV, D1, D2 = L('V'), L('d1', lambda a: a), L('d2', lambda a: a)
st = h5py.File(sys.argv[1], 'r')['state']
x, R, p = st['position'][...], st['radius'][...], st['contact_pair'][...]
d = np.linalg.norm(x[p[:, 1]] - x[p[:, 0]], axis=1) - R[p[:, 0]] - R[p[:, 1]]
p = p[d <= 0]; a, b = p[:, 0], p[:, 1]
Vbox = np.prod(st['box_max'][...] - st['box_min'][...]); Vv = Vbox - (4/3*np.pi*R**3).sum()
R1, R2 = np.minimum(R[a], R[b]), np.maximum(R[a], R[b]); r = R2/R1
# incidence lists
N = len(R); inc = [[] for _ in range(N)]
for k, (i, j) in enumerate(p): inc[i].append(k); inc[j].append(k)
print("%9s %8s %8s %8s %10s %10s" % ("du_Pa", "Sr_%", "Sr_nocap", "u*mean", "fused_frac", "pairs_ovl"))
import sys as _s
for du in np.geomspace(float(_s.argv[2]), float(_s.argv[3]), int(_s.argv[4])):
    u = du*R2/g; q = np.c_[r, np.log(u)]
    V = np.exp(lV(q))*R2**3; d1, d2 = np.radians(D1(q)), np.radians(D2(q))
    # filling angle on each end: a's angle is d1 if R[a] is the smaller
    da = np.where(R[a] <= R[b], d1, d2); db = np.where(R[a] <= R[b], d2, d1)
    caps = np.pi/3*((R1/R2)**3*(1-np.cos(d1))**2*(2+np.cos(d1)) + (1-np.cos(d2))**2*(2+np.cos(d2)))*R2**3
    fused = np.zeros(len(p), bool); novl = 0
    for gi in range(N):
        ks = inc[gi]
        if len(ks) < 2: continue
        ks = np.array(ks); other = np.where(a[ks] == gi, b[ks], a[ks]); dg = np.where(a[ks] == gi, da[ks], db[ks])
        v = x[other] - x[gi]; v /= np.linalg.norm(v, axis=1)[:, None]
        ang = np.arccos(np.clip(v @ v.T, -1, 1))
        ov = ang < (dg[:, None] + dg[None, :]); np.fill_diagonal(ov, False)
        novl += ov.sum()//2
        fused[ks[ov.any(axis=1)]] = True
    print('%9.0f %8.3f %8.3f %8.2f %10.4f %10d' % (du, 100*V.sum()/Vv, 100*(V+caps).sum()/Vv, u.mean(), fused.mean(), novl), flush=True)
