import numpy as np, h5py, sys
from scipy.interpolate import RegularGridInterpolator as RGI
g = 0.073
cli = np.load('cligrid.npz'); ind = np.load('vgrid.npz')
def mk(d, key='V'):
    return RGI((d['r'], np.log(d['u'])), np.log(d[key]), method='cubic')
lv_cli, lv_ind = mk(cli), mk(ind)
ld1 = RGI((cli['r'], np.log(cli['u'])), cli['d1'], method='cubic')
ld2 = RGI((cli['r'], np.log(cli['u'])), cli['d2'], method='cubic')
def Vstar(r, u, f=lv_cli): return np.exp(f(np.c_[r, np.log(u)]))

def load(path):
    st = h5py.File(path, 'r')['state']
    x, R, p = st['position'][...], st['radius'][...], st['contact_pair'][...]
    d = np.linalg.norm(x[p[:, 1]] - x[p[:, 0]], axis=1) - R[p[:, 0]] - R[p[:, 1]]
    p = p[d <= 0]
    Vbox = np.prod(st['box_max'][...] - st['box_min'][...]); Vg = (4/3*np.pi*R**3).sum()
    Ra, Rb = R[p[:, 0]], R[p[:, 1]]
    return dict(R1=np.minimum(Ra, Rb), R2=np.maximum(Ra, Rb), Vv=Vbox - Vg, N=len(R), n=1 - Vg/Vbox)

pk = load(sys.argv[1])
R1, R2, Vv = pk['R1'], pk['R2'], pk['Vv']; r = R2/R1
print('packing', sys.argv[1], 'N', pk['N'], 'porosity %.4f' % pk['n'], 'contacts', len(r), 'Km %.3f' % (2*len(r)/pk['N']))
# YADE/Scholtes u*max per file (r = 1,1.1,1.25,1.5,1.75,2): largest suction of Scholtes' files (bridge.md)
rf = np.array([1, 1.1, 1.25, 1.5, 1.75, 2, 3]); uf = np.array([1493, 1567, 1781, 2137, 2469, 2849, 4274])
umax = np.interp(r, rf, uf)
paper = {5e6: 0.001, 3e6: 0.01, 8e4: 1, 5e4: 2.5, 3e4: 5.5, 2e4: 10}
rows = []
for du, srp in paper.items():
    u = du*R2/g
    V = Vstar(r, u)*R2**3
    base = 100*V.sum()/Vv
    ind_ = 100*(Vstar(r, u, lv_ind)*R2**3).sum()/Vv
    cut = 100*(V*(u <= umax)).sum()/Vv                         # Scholtes' tables end at u*max
    small = 100*(Vstar(r, du*R1/g)*R1**3).sum()/Vv               # everything scaled by the smaller radius (wrong r-file though)
    half_u = 100*(Vstar(r, u/2)*R2**3).sum()/Vv                  # suction read at half (factor 2 in the Laplace curvature)
    R2cube_wrong = 100*(Vstar(r, u)*R1**3).sum()/Vv              # V* scaled by R1^3 instead of R2^3
    d1, d2 = np.radians(ld1(np.c_[r, np.log(u)])), np.radians(ld2(np.c_[r, np.log(u)]))
    caps = np.pi/3*((R1/R2)**3*(1-np.cos(d1))**2*(2+np.cos(d1)) + (1-np.cos(d2))**2*(2+np.cos(d2)))
    nocaps = 100*((Vstar(r, u) + caps)*R2**3).sum()/Vv
    halfR = 100*(Vstar(r, u/2)*(R2/2)**3).sum()/(Vv/8)           # same packing with radii halved (diameters read as radii)
    rows.append((du, srp, base, ind_, cut, srp/base, half_u, nocaps, halfR, R2cube_wrong, small))
print('%8s %7s %9s %9s %9s %6s | %9s %9s %9s %9s %9s' % ('du_Pa', 'paper', 'exact', 'indepYL', 'cut@u*max', 'ratio',
      'u*/2', 'no_caps', 'R/2', 'V*R1^3', 'all_R1'))
for t in rows:
    print('%8.0f %7.3g %9.4g %9.4g %9.4g %6.2f | %9.4g %9.4g %9.4g %9.4g %9.4g' % t)
