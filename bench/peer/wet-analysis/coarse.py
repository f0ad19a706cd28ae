# Emulate YADE's interpolation (linear in r between files, linear in P between the file's
# suction nodes, D = 0 block) with coarse suction lists, on the 10k wet packing; fusion with
# the interpolated filling angles. Node values: exact bridges (pendular CLI grid, cubic in log).
import numpy as np, h5py, sys
from scipy.interpolate import RegularGridInterpolator as RGI
g = 0.073
cli = np.load('cligrid.npz')
f = lambda k, tr, itr: (lambda r, u: itr(RGI((cli['r'], np.log(cli['u'])), tr(cli[k]), method='cubic')(np.c_[r, np.log(u)])))
V_ = f('V', np.log, np.exp); D1_ = f('d1', lambda a: a, lambda a: a); D2_ = f('d2', lambda a: a, lambda a: a)
st = h5py.File(__import__('os').environ.get('WETSTATE', '/work/paper/wet-state/state.h5'), 'r')['state']
x, R, p = st['position'][...], st['radius'][...], st['contact_pair'][...]
d = np.linalg.norm(x[p[:, 1]] - x[p[:, 0]], axis=1) - R[p[:, 0]] - R[p[:, 1]]
p = p[d <= 0]; a, b = p[:, 0], p[:, 1]
Vv = np.prod(st['box_max'][...] - st['box_min'][...]) - (4/3*np.pi*R**3).sum()
R1, R2 = np.minimum(R[a], R[b]), np.maximum(R[a], R[b]); r = R2/R1
rf = np.array([1, 1.1, 1.25, 1.5, 1.75, 2.0])
N = len(R); inc = [[] for _ in range(N)]
for k, (i, j) in enumerate(p): inc[i].append(k); inc[j].append(k)
def yade(us, nodes):
    # P linear interpolation inside each r-file, then linear in r
    out = []
    for fn in (V_, D1_, D2_):
        vals = []
        for rr in rf:
            k = np.clip(np.searchsorted(nodes, us), 1, len(nodes) - 1)
            P0, P1 = nodes[k - 1], nodes[k]
            f0, f1 = fn(np.full_like(us, rr), P0), fn(np.full_like(us, rr), P1)
            vals.append(f0 + (f1 - f0)*(us - P0)/(P1 - P0))
        vals = np.array(vals)
        i = np.clip(np.searchsorted(rf, r), 1, len(rf) - 1)
        w = (r - rf[i - 1])/(rf[i] - rf[i - 1])
        idx = np.arange(len(r))
        out.append(vals[i - 1, idx]*(1 - w) + vals[i, idx]*w)
    return out
def fused_frac(d1, d2):
    da = np.where(R[a] <= R[b], d1, d2); db = np.where(R[a] <= R[b], d2, d1)
    fused = np.zeros(len(p), bool)
    for gi in range(N):
        ks = inc[gi]
        if len(ks) < 2: continue
        ks = np.array(ks); other = np.where(a[ks] == gi, b[ks], a[ks]); dg = np.where(a[ks] == gi, da[ks], db[ks])
        v = x[other] - x[gi]; v /= np.linalg.norm(v, axis=1)[:, None]
        ov = np.arccos(np.clip(v @ v.T, -1, 1)) < (dg[:, None] + dg[None, :]); np.fill_diagonal(ov, False)
        fused[ks[ov.any(axis=1)]] = True
    return fused.mean()
for n in [int(s) for s in sys.argv[1:]]:
    nodes = np.geomspace(0.002, 13333, n - 1)   # pendular's writer: 0, then geometric 0.002..u*max (r = 1 list)
    print('n_suctions = %d (node ratio %.2f)' % (n, nodes[1]/nodes[0]))
    print('%8s %8s %8s %6s %10s' % ('du_Pa', 'Sr_exact', 'Sr_yade', 'ratio', 'fused_frac'))
    for du in [8e4, 5e4, 3e4, 2e4, 1.6e4, 1.4e4, 1.2e4, 1e4]:
        us = du*R2/g
        V, d1, d2 = yade(us, nodes)
        Se = 100*(V_(r, us)*R2**3).sum()/Vv; Sy = 100*(V*R2**3).sum()/Vv
        print('%8.0f %8.3f %8.3f %6.2f %10.4f' % (du, Se, Sy, Sy/Se, fused_frac(np.radians(d1), np.radians(d2))), flush=True)
