#!/usr/bin/python3
"""Write a synthetic pendular restart file (state.h5) for developing the peer benchmark.

This is a stand-in until pendular-solve writes real compacted packings. It
writes exactly the layout the YADE side reads (group /state, see README.md):

  attributes: format_version=1, step, time, timestep, friction_deg,
              young_modulus, stiffness_ratio, density, damping
  datasets:   position (N,3), velocity (N,3), angular_velocity (N,3),
              radius (N), box_min (3), box_max (3),
              contact_pair (M,2) int32, tangential_force (M,3)

plus what pendular-solve's --from reader (solver/io/state_file.cpp) also needs, so
that both codes can start from the same synthetic file: dataset mass (N),
contact_normal_force (M), wall_force_min/max and wall_stiffness_min/max (3, from the
wall law on the spheres that overlap a wall), attributes wall_work, slip_dissipation,
damping_dissipation, gravity_work (all 0 here). The default time step is
pendular's: 0.3 * min_i sqrt(m_i / (2 E R_i)) (engine.timestep_safety = 0.3).

The packing is a lattice with nearest-neighbour distance 2*R_mean, small
radius dispersion and positional jitter, so that roughly half of the lattice
bonds overlap by ~1e-3 R (contact stresses of the order of 10 kPa with
E = 50 MPa) and each sphere has a few contacts. Default: face-centred cubic
(12 neighbours, flat (100) faces against the walls). `--lattice sc` gives a
simple cubic lattice (6 neighbours); beware that in a simple cubic lattice the
bounding boxes of all 26 surrounding spheres touch, so any Verlet distance > 0
makes YADE carry ~13 (mostly virtual) interactions per sphere, which penalises
YADE compared with a random packing. A few random lattice sites are left empty
so that any N can be asked for. The six walls are placed on the lattice's outer
layers with a small overlap.

This is NOT a physically compacted sample (its fabric is a lattice, its
coordination is low); it is only meant to exercise the benchmark scripts and to
give a YADE step rate at a given N. Use a state written by pendular for the
real comparison.

Usage: /usr/bin/python3 make_test_state.py OUT.h5 [--n 10000] [--seed 1] [--lattice fcc|sc]
       [--radius-mean 2.625e-5] [--dispersion 0.002] [--jitter 5e-4]
       [--wall-overlap 5e-4] [--dt 0 (auto)] [--timestep-safety 0.3]
"""
import argparse
import math
import sys

import h5py
import numpy as np

E = 50e6          # Pa, paper
ALPHA = 0.5       # Kt/Kn, paper
RHO = 2600.0      # kg/m3, paper
FRICTION = 30.0   # deg, triaxial stage (paper)
DAMPING = 0.2     # Cundall local damping (paper/issue default)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--n", type=int, default=10000, help="number of spheres")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--lattice", choices=("fcc", "sc"), default="fcc",
                   help="face-centred cubic (default) or simple cubic")
    p.add_argument("--radius-mean", type=float, default=2.625e-5,
                   help="mean radius (m); default = mean of the paper's 0.035-0.07 mm diameters")
    p.add_argument("--dispersion", type=float, default=2e-3,
                   help="radii uniform in R_mean*(1 +- dispersion)")
    p.add_argument("--jitter", type=float, default=5e-4,
                   help="positional jitter, uniform in +- jitter*R_mean per axis")
    p.add_argument("--wall-overlap", type=float, default=5e-4,
                   help="wall overlap of the outer layers, in units of R_mean")
    p.add_argument("--dt", type=float, default=0.0,
                   help="time step (s); 0 = safety * min_i sqrt(m_i/(2 E R_i)) (pendular's formula)")
    p.add_argument("--timestep-safety", type=float, default=0.3,
                   help="safety factor of the automatic time step (pendular's engine.timestep_safety)")
    a = p.parse_args(argv)
    if a.n < 8:
        sys.exit("--n must be >= 8")

    rng = np.random.default_rng(a.seed)
    rm = a.radius_mean
    if a.lattice == "sc":
        h = 2.0 * rm                      # grid step = nearest-neighbour distance
        n = math.ceil(a.n ** (1.0 / 3.0))
        nx = ny = n
        nz = math.ceil(a.n / (nx * ny))
        offsets = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
        on_lattice = lambda i, j, k: True
    else:
        h = math.sqrt(2.0) * rm           # grid step a/2; neighbours at (1,1,0)*h = 2 R_mean
        n = math.ceil((2.0 * a.n) ** (1.0 / 3.0))
        nx = ny = n
        nz = math.ceil(2.0 * a.n / (nx * ny))
        while sum(1 for i in range(nx) for j in range(ny) for k in range(nz) if (i + j + k) % 2 == 0) < a.n:
            nz += 1
        offsets = ((1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1))
        on_lattice = lambda i, j, k: (i + j + k) % 2 == 0
    sites = np.array([(i, j, k) for k in range(nz) for j in range(ny) for i in range(nx)
                      if on_lattice(i, j, k)], dtype=np.int64)
    keep = np.sort(rng.choice(len(sites), size=a.n, replace=False))
    ijk = sites[keep]

    pos = ijk.astype(np.float64) * h + rm
    pos += rng.uniform(-a.jitter * rm, a.jitter * rm, size=pos.shape)
    rad = rm * (1.0 + rng.uniform(-a.dispersion, a.dispersion, size=a.n))

    # walls: inner faces touching the outermost layers with a small overlap
    ov = a.wall_overlap * rm
    box_min = np.zeros(3) + ov
    box_max = (np.array([nx, ny, nz], dtype=np.float64) - 1.0) * h + 2.0 * rm - ov

    # contacts (Un <= 0) between lattice nearest neighbours (jitter << gap to the others)
    index = -np.ones((nx, ny, nz), dtype=np.int64)
    index[ijk[:, 0], ijk[:, 1], ijk[:, 2]] = np.arange(a.n)
    pairs = []
    for d in offsets:
        sl_a = tuple(slice(max(0, -c), n_ - max(0, c)) for c, n_ in zip(d, (nx, ny, nz)))
        sl_b = tuple(slice(max(0, c), n_ - max(0, -c)) for c, n_ in zip(d, (nx, ny, nz)))
        a_idx = index[sl_a].ravel()
        b_idx = index[sl_b].ravel()
        ok = (a_idx >= 0) & (b_idx >= 0)
        pairs.append(np.stack([a_idx[ok], b_idx[ok]], axis=1))
    pairs = np.concatenate(pairs)
    dist = np.linalg.norm(pos[pairs[:, 1]] - pos[pairs[:, 0]], axis=1)
    un = dist - rad[pairs[:, 0]] - rad[pairs[:, 1]]
    pairs = pairs[un <= 0.0].astype(np.int32)
    pairs.sort(axis=1)
    pairs = pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]

    mass = RHO * 4.0 / 3.0 * math.pi * rad ** 3
    dt = a.dt
    if dt <= 0.0:
        # pendular's critical step: min over spheres of sqrt(m / Kn_wall), Kn_wall = 2 E R
        dt = a.timestep_safety * float(np.min(np.sqrt(mass / (2.0 * E * rad))))
    kn = 2.0 * E * rad[pairs[:, 0]] * rad[pairs[:, 1]] / (rad[pairs[:, 0]] + rad[pairs[:, 1]])
    ip, jp = pairs[:, 0].astype(np.int64), pairs[:, 1].astype(np.int64)
    overlap = rad[ip] + rad[jp] - np.linalg.norm(pos[jp] - pos[ip], axis=1)
    normal_force = kn * overlap

    with h5py.File(a.out, "w") as f:
        g = f.create_group("state")
        g.attrs["format_version"] = np.int32(1)
        g.attrs["step"] = np.int64(0)
        g.attrs["time"] = np.float64(0.0)
        g.attrs["timestep"] = np.float64(dt)
        g.attrs["friction_deg"] = np.float64(FRICTION)
        g.attrs["young_modulus"] = np.float64(E)
        g.attrs["stiffness_ratio"] = np.float64(ALPHA)
        g.attrs["density"] = np.float64(RHO)
        g.attrs["damping"] = np.float64(DAMPING)
        for k in ("wall_work", "slip_dissipation", "damping_dissipation", "gravity_work"):
            g.attrs[k] = np.float64(0.0)
        g.create_dataset("position", data=pos)
        g.create_dataset("velocity", data=np.zeros_like(pos))
        g.create_dataset("angular_velocity", data=np.zeros_like(pos))
        g.create_dataset("radius", data=rad)
        g.create_dataset("mass", data=mass)
        g.create_dataset("box_min", data=box_min)
        g.create_dataset("box_max", data=box_max)
        g.create_dataset("contact_pair", data=pairs.reshape(-1, 2))
        g.create_dataset("tangential_force", data=np.zeros((len(pairs), 3)))
        g.create_dataset("contact_normal_force", data=normal_force)
        # The wall forces and stiffnesses of the state's last evaluation, which the servo of
        # the next step reads: the wall law Kn = 2 E R on every sphere that overlaps a wall.
        kw = 2.0 * E * rad
        un_lo = (pos - box_min) - rad[:, None]
        un_hi = (box_max - pos) - rad[:, None]
        g.create_dataset("wall_force_min", data=np.sum(np.where(un_lo < 0.0, -kw[:, None] * un_lo, 0.0), axis=0))
        g.create_dataset("wall_force_max", data=np.sum(np.where(un_hi < 0.0, -kw[:, None] * un_hi, 0.0), axis=0))
        g.create_dataset("wall_stiffness_min", data=np.sum(np.where(un_lo < 0.0, kw[:, None], 0.0), axis=0))
        g.create_dataset("wall_stiffness_max", data=np.sum(np.where(un_hi < 0.0, kw[:, None], 0.0), axis=0))

    wall_contacts = int(np.sum(pos - rad[:, None] <= box_min) + np.sum(pos + rad[:, None] >= box_max))
    print(f"wrote {a.out}: N={a.n} {a.lattice} grid {nx}x{ny}x{nz} contacts={len(pairs)} "
          f"(z={2.0 * len(pairs) / a.n:.2f}) wall_contacts={wall_contacts} dt={dt:.4g}s "
          f"box={(box_max - box_min).tolist()}")


if __name__ == "__main__":
    main()
