#!/usr/bin/env python3
"""Bitwise comparison of the /series tables of two run files.

usage: scripts/same-series.py A/run.h5 B/run.h5

Exit 0 when every dataset of /series has the same shape and the same bytes in both files,
1 otherwise (the differing datasets are named), 2 on a usage or read error.

Why not h5diff: `h5diff a.h5 b.h5 /series` reports datasets of different lengths as "not
comparable" and still exits 0, and a change of round-off in a run that ends on a stability
criterion usually changes the number of rows. This is the check behind "same bits" in
docs/performance.md.
"""
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:  # Debian: apt-get install python3-h5py
    sys.exit(f"same-series: needs h5py and numpy ({e}); apt-get install python3-h5py")


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    try:
        a, b = h5py.File(argv[1], "r"), h5py.File(argv[2], "r")
        sa, sb = a["series"], b["series"]
    except (OSError, KeyError) as e:
        print(f"same-series: {e}", file=sys.stderr)
        return 2
    names = sorted(set(sa) | set(sb))
    differ = []
    for name in names:
        if name not in sa or name not in sb:
            differ.append(f"{name} (only in {'A' if name in sa else 'B'})")
            continue
        x, y = np.asarray(sa[name][()]), np.asarray(sb[name][()])
        if x.shape != y.shape:
            differ.append(f"{name} (shape {x.shape} against {y.shape})")
        elif x.dtype != y.dtype or x.tobytes() != y.tobytes():
            differ.append(name)
    rows = len(sa[names[0]]) if names and names[0] in sa else 0
    if differ:
        print(f"series differ: {', '.join(differ)}")
        return 1
    print(f"series identical: {len(names)} datasets, {rows} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
