#!/usr/bin/env python3
"""Seed scatter of the small-triaxial regression (the measurement behind the reference
values and tolerances of test_small_triaxial.cpp).

    tests/regression/seed_scatter.py BUILD/solver/pendular-solve FIRST LAST [OUT_DIR]

runs tests/regression/small-triaxial.toml for particles.seed = FIRST..LAST on one thread
and prints, per seed and as mean and sample standard deviation, what the test reads:
porosity at the end of compaction, peak deviator (5-row moving average of the triaxial
stage) and the friction angle at that peak, sin Φ = (σ1 − σ3)/(σ1 + σ3), σ3 the mean of
the lateral stresses. Needs h5py (Debian: python3-h5py).
"""
import math, os, subprocess, sys, tempfile
import h5py
import numpy as np

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "small-triaxial.toml")


def measure(run_h5):
    s = h5py.File(run_h5, "r")["series"]
    stage, porosity, q = s["stage"][...], s["porosity"][...], s["q"][...]
    s1, s3 = s["sigma1"][...], 0.5 * (s["sigma2"][...] + s["sigma3"][...])
    tri = stage == 3
    smooth = lambda v: np.convolve(v[tri], np.ones(5) / 5, mode="valid")
    qs, s1s, s3s = smooth(q), smooth(s1), smooth(s3)
    k = int(np.argmax(qs))
    phi = math.degrees(math.asin((s1s[k] - s3s[k]) / (s1s[k] + s3s[k])))
    return porosity[stage == 1][-1], qs[k], phi


def main():
    solver, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    out = sys.argv[4] if len(sys.argv) > 4 else tempfile.mkdtemp(prefix="pendular-seeds-")
    rows = []
    for seed in range(first, last + 1):
        d = os.path.join(out, "seed-%d" % seed)
        subprocess.run([solver, "run", SCENE, "--out", d, "-q", "--threads", "1",
                        "--set", "particles.seed=%d" % seed], check=True)
        rows.append(measure(os.path.join(d, "run.h5")))
        print("seed %4d  porosity %.4f  q_peak %7.0f Pa  phi %.2f deg" % ((seed,) + rows[-1]))
    a = np.array(rows)
    print("n %d  mean porosity %.5f q_peak %.0f phi %.3f" % ((len(a),) + tuple(a.mean(0))))
    if len(a) > 1:
        print("      sd   porosity %.5f q_peak %.0f phi %.3f" % tuple(a.std(0, ddof=1)))


if __name__ == "__main__":
    main()
