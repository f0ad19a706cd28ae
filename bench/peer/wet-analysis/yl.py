# Independent Young-Laplace bridge (theta = 0) in the y(x) form of the paper's eq. Laplace:
#   y'' = (1 + y'^2)/y + u* (1 + y'^2)^{3/2}
# Lengths in units of the larger radius R2 = 1; small sphere radius R1 = 1/r centred at x = 0.
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

def solve(r, us, d1):
    R1 = 1.0 / r
    x0, y0, yp0 = R1*np.cos(d1), R1*np.sin(d1), -1/np.tan(d1)
    def f(x, s):
        y, yp, v = s
        q = 1 + yp*yp
        return [yp, q/y + us*q**1.5, np.pi*y*y]
    def g(x, s):   # tangency with a unit sphere whose centre lies on the axis (theta = 0)
        y, yp, v = s
        return (y - 1/np.sqrt(1 + yp*yp)) if yp > 0 else -1.0
    g.terminal = True; g.direction = 1
    def pinch(x, s): return s[0] - 1e-9
    pinch.terminal = True
    h = 1e-4 * R1*np.sin(d1)
    sol = solve_ivp(f, [x0, x0 + 6], [y0, yp0, 0.0], events=[g, pinch], method='DOP853',
                    rtol=1e-12, atol=1e-14, first_step=h, max_step=0.02)
    if len(sol.t_events[0]) == 0:
        return None
    xe = sol.t_events[0][0]; ye, ype, ve = sol.y_events[0][0]
    sd2 = 1/np.sqrt(1 + ype*ype); cd2 = ype*sd2
    d2 = np.arctan2(sd2, cd2)
    c2 = xe + cd2
    S = c2 - R1 - 1.0
    cap1 = np.pi*R1**3*(1-np.cos(d1))**2*(2+np.cos(d1))/3
    cap2 = np.pi*(1-cd2)**2*(2+cd2)/3
    V = ve - cap1 - cap2
    # neck radius: min y; force from first integral at the start: F* = R1 sin d1 sin d1 + u* R1^2 sin^2 d1 / 2
    F = R1*np.sin(d1)**2 + us*(R1*np.sin(d1))**2/2
    return dict(S=S, V=V, d1=d1, d2=d2, F=F)

def contact(r, us):
    """stable-branch bridge at S = 0"""
    ds = np.radians(np.geomspace(0.05, 85, 200))
    prev = None
    for d in ds:
        b = solve(r, us, d)
        if b is None: continue
        if prev is not None and prev['S'] > 0 and b['S'] <= 0:
            d1 = brentq(lambda t: solve(r, us, t)['S'], prev['d1'], d, xtol=1e-14, rtol=1e-13)
            return solve(r, us, d1)
        prev = b
    return None

if __name__ == '__main__':
    import sys
    for r in [1.0, 1.5, 2.0]:
        for us in [1, 10, 100, 1000, 10000]:
            b = contact(r, us)
            print(r, us, b['V'], b['F'], np.degrees(b['d1']), np.degrees(b['d2']))
