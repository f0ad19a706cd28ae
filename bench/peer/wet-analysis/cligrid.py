import numpy as np, subprocess, json
import os
B = os.environ.get('PENDULAR', 'build/solver/pendular-solve')
rs = np.linspace(1, 2, 9)
us = np.geomspace(0.5, 30000, 49)
V = np.zeros((len(rs), len(us))); F = V.copy(); D1 = V.copy(); D2 = V.copy()
for i, r in enumerate(rs):
    for j, u in enumerate(us):
        o = json.loads(subprocess.check_output([B, 'bridge', '--radius-ratio', repr(r), '--suction-star', repr(u),
                                                '--separation-star', '0', '--json']))
        V[i, j], F[i, j], D1[i, j], D2[i, j] = o['volume_star'], o['force_star'], o['delta1_deg'], o['delta2_deg']
np.savez('cligrid.npz', r=rs, u=us, V=V, F=F, d1=D1, d2=D2)
print('done')
