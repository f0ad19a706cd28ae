import numpy as np, sys
from scipy.optimize import brentq
from yl import solve
def contact(r, us):
    dg = min(np.sqrt(2/us), 1.0)
    ds = np.geomspace(0.3*dg, min(4*dg, 1.5), 25)
    prev = None
    for d in ds:
        b = solve(r, us, d)
        if b is None: continue
        if prev is not None and prev['S'] > 0 and b['S'] <= 0:
            d1 = brentq(lambda t: solve(r, us, t)['S'], prev['d1'], d, xtol=1e-13, rtol=1e-12)
            return solve(r, us, d1)
        prev = b
    raise RuntimeError((r, us))
rs = np.linspace(1, 2, 9)
us = np.geomspace(2, 5000, 18)
V = np.zeros((len(rs), len(us)))
for i, r in enumerate(rs):
    for j, u in enumerate(us):
        V[i, j] = contact(r, u)['V']
    print(r, V[i], flush=True)
np.savez('vgrid.npz', r=rs, u=us, V=V)
