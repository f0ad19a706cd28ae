# YADE side of the wet peer benchmark: the drained triaxial stage of
# yade_triaxial_steprate.py plus YADE's capillary law, Law2_ScGeom_CapillaryPhys_Capillarity,
# fed with the M(r=...) files that pendular writes (pendular-solve bridge --write-yade-tables),
# so that both codes use the same Young-Laplace data on the same packing.
#
# Run (YADE 2023.02, Debian package), from anywhere:
#   yade -n -j THREADS -x bench/peer/yade_wet_steprate.py STATE.h5 STEPS STRAIN_RATE CONFINEMENT SKIN \
#        TABLE_DIR SUCTION SURFACE_TENSION
#
#   STATE.h5         pendular wet restart file (/state with `meniscus` flags; README.md)
#   STEPS, STRAIN_RATE, CONFINEMENT, SKIN   as yade_triaxial_steprate.py
#   TABLE_DIR        folder holding the 10 files M(r=1) ... M(r=10) (YADE reads them from the
#                    current directory: the script changes into TABLE_DIR before building
#                    the capillary engine and back afterwards)
#   SUCTION          capillary pressure Delta u (Pa)
#   SURFACE_TENSION  gamma (N/m)
#
# Environment: as yade_triaxial_steprate.py (PEER_WARMUP, PEER_VERLET_FACTOR, PEER_DT,
# PEER_LOAD_HISTORY, PEER_SERVO_GAIN, PEER_SERVO_SPEED_FACTOR, PEER_WALL_STIFF).
#
# Capillary set-up (what makes it the same model as pendular's; findings in docs/wet-validation.md):
#   - Ip2_FrictMat_FrictMat_CapillaryPhys (same kn, ks as FrictPhys; checked after step 1);
#   - Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True): a pair that separates keeps its
#     interaction, the capillary law erases it once its bridge has no solution (rupture);
#   - Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=SUCTION, surfaceTension=GAMMA),
#     a GlobalEngine after the InteractionLoop, as in YADE's examples/capillaryLaplaceYoung;
#   - menisci: every pair flagged in the state's `meniscus` gets its interaction created
#     before step 1; if some are stretched (Un > 0, drying-branch states) the law runs step 1
#     with createDistantMeniscii=True (CapillaryPhys.meniscus is read-only from Python), which
#     gives them (and the contacts) a meniscus; afterwards YADE forms menisci at contact
#     (overlap) only, as pendular does (U_creation = 0).
#   No menisci on walls (YADE's law skips non-sphere pairs), fusion off, contact angle 0.
#
# Output: one JSON line {"code": "yade", ...} on stdout with the step rate and the
# saturation Sr = 100 sum(vMeniscus)/(Vbox - Vgrains) and Km = 2 N_menisci / N_spheres after
# step 1 and at the end (N_menisci: interactions with meniscus and vMeniscus > 0).
import json
import math
import os
import sys
import time

import h5py
import numpy as np
from yade import utils


def die(msg):
    sys.stderr.write("yade_wet_steprate: " + msg + "\n")
    sys.stderr.flush()
    os._exit(2)


def log(msg):
    sys.stderr.write("[yade-wet-peer] " + msg + "\n")
    sys.stderr.flush()


args = sys.argv[1:]
if len(args) != 8:
    die("usage: yade -n -j THREADS -x yade_wet_steprate.py STATE.h5 STEPS STRAIN_RATE CONFINEMENT SKIN "
        "TABLE_DIR SUCTION SURFACE_TENSION")
try:
    state_path = args[0]
    steps = int(args[1])
    strain_rate = float(args[2])
    confinement = float(args[3])
    skin_arg = float(args[4])
    table_dir = os.path.abspath(args[5])
    suction = float(args[6])
    gamma = float(args[7])
    warmup = int(os.environ.get("PEER_WARMUP", "100"))
    verlet_factor = float(os.environ.get("PEER_VERLET_FACTOR", "0.5"))
    dt_override = float(os.environ.get("PEER_DT", "0"))
    load_history = os.environ.get("PEER_LOAD_HISTORY", "1") != "0"
    servo_gain = float(os.environ.get("PEER_SERVO_GAIN", "0.5"))
    servo_speed_factor = float(os.environ.get("PEER_SERVO_SPEED_FACTOR", "5"))
    wall_stiff = float(os.environ.get("PEER_WALL_STIFF", "1e8"))
except ValueError as e:
    die("bad argument: %s" % e)
if not (0 < servo_gain <= 1) or servo_speed_factor <= 0:
    die("need 0 < PEER_SERVO_GAIN <= 1 and PEER_SERVO_SPEED_FACTOR > 0")
if suction < 0 or gamma <= 0:
    die("need SUCTION >= 0 and SURFACE_TENSION > 0")
for fn in ("M(r=1)", "M(r=1.1)", "M(r=1.25)", "M(r=1.5)", "M(r=1.75)", "M(r=2)", "M(r=3)", "M(r=4)", "M(r=5)",
           "M(r=10)"):
    if not os.path.isfile(os.path.join(table_dir, fn)):
        die("no capillary file %s in %s (pendular-solve bridge --write-yade-tables DIR)" % (fn, table_dir))
if steps <= 0 or warmup < 0 or confinement <= 0 or strain_rate < 0 or skin_arg == 0 or wall_stiff <= 1:
    die("need STEPS > 0, CONFINEMENT > 0, STRAIN_RATE >= 0, SKIN != 0, PEER_WARMUP >= 0, PEER_WALL_STIFF > 1")

# ---------------------------------------------------------------- read the packing
try:
    with h5py.File(state_path, "r") as f:
        g = f["state"]
        ver = int(g.attrs["format_version"])
        if ver != 1:
            die("%s: /state format_version %d, this script knows 1" % (state_path, ver))
        A = {k: g.attrs[k] for k in ("step", "time", "timestep", "friction_deg", "young_modulus",
                                      "stiffness_ratio", "density", "damping")}
        pos = np.asarray(g["position"], dtype=float)
        vel = np.asarray(g["velocity"], dtype=float)
        angvel = np.asarray(g["angular_velocity"], dtype=float)
        rad = np.asarray(g["radius"], dtype=float)
        box_min = np.asarray(g["box_min"], dtype=float)
        box_max = np.asarray(g["box_max"], dtype=float)
        pairs = np.asarray(g["contact_pair"], dtype=np.int64).reshape(-1, 2) if "contact_pair" in g else np.zeros((0, 2), np.int64)
        shear = np.asarray(g["tangential_force"], dtype=float).reshape(-1, 3) if "tangential_force" in g else np.zeros((0, 3))
        n_hist = len(pairs)
        if "meniscus" not in g:
            die("%s: no /state/meniscus: not a wet state (run a pendular 'wet' stage and save_state)" % state_path)
        men = np.asarray(g["meniscus"], dtype=np.int64).reshape(-1)
        state_suction = float(g.attrs["suction"]) if "suction" in g.attrs else float("nan")
        if len(men) != n_hist:
            die("%s: meniscus has %d flags for %d pairs" % (state_path, len(men), n_hist))
except (OSError, KeyError) as e:
    die("cannot read %s: %s" % (state_path, e))

N = len(rad)
E = float(A["young_modulus"])
alpha = float(A["stiffness_ratio"])
rho = float(A["density"])
phi = math.radians(float(A["friction_deg"]))
damping = float(A["damping"])
dt = float(A["timestep"])
if dt_override > 0:
    if abs(dt_override / dt - 1) > 1e-9:
        log("time step %.6g s (PEER_DT) instead of the state's %.6g s" % (dt_override, dt))
    dt = dt_override
rmin = float(rad.min())
skin = skin_arg if skin_arg > 0 else -skin_arg * rmin
verlet = verlet_factor * skin
if not (abs(state_suction / suction - 1) < 1e-9 if suction > 0 else state_suction == 0):
    log("warning: SUCTION %.6g Pa differs from the state's suction %.6g Pa" % (suction, state_suction))
log("state %s: N=%d step=%d dt=%.4g s E=%.4g Pa Kt/Kn=%g friction=%.3g deg damping=%g rho=%g; "
    "%d contacts in the history (%s)"
    % (state_path, N, int(A["step"]), dt, E, alpha, math.degrees(phi), damping, rho, n_hist,
       "loaded with their tangential forces" if load_history else "ignored: shear forces start at 0"))

# ---------------------------------------------------------------- scene
# Spheres: Ip2_FrictMat_FrictMat_FrictPhys gives kn = E1 D1 E2 D2 / (E1 D1 + E2 D2)
# = 2 E R1 R2 / (R1 + R2) for equal E (paper eq. E), ks = same with E*poisson, i.e.
# ks = poisson * kn: poisson carries the paper's alpha = Kt/Kn.
sphere_mat = O.materials.append(FrictMat(young=E, poisson=alpha, frictionAngle=phi, density=rho,
                                         label="grains"))
# Walls: frictionless (tan 0 = 0 caps the shear force at 0, Ip2 takes the min angle); a
# Box contact is a virtual sphere of the same radius R, so kn = 2 R E Ew / (E + Ew) -> 2 E R
# when Ew >> E (relative error E/Ew).
wall_mat = O.materials.append(FrictMat(young=wall_stiff * E, poisson=alpha, frictionAngle=0.0,
                                       density=rho, label="walls"))
span = box_max - box_min
thick = 0.1 * float(span.min())
# aabbWalls: inner faces at the given extrema, order minX,maxX,minY,maxY,minZ,maxZ, which is
# the TriaxialStressController default (left,right,bottom,top,back,front = ids 0..5) when the
# walls are appended before the spheres.
walls = utils.aabbWalls([tuple(box_min), tuple(box_max)], thickness=thick, oversizeFactor=1.5,
                        material=wall_mat)
wall_ids = O.bodies.append(walls)
assert wall_ids == list(range(6)), wall_ids
for a in range(3):
    inner_lo = O.bodies[wall_ids[2 * a]].state.pos[a] + O.bodies[wall_ids[2 * a]].shape.extents[a]
    inner_hi = O.bodies[wall_ids[2 * a + 1]].state.pos[a] - O.bodies[wall_ids[2 * a + 1]].shape.extents[a]
    if abs(inner_lo - box_min[a]) > 1e-9 * span[a] or abs(inner_hi - box_max[a]) > 1e-9 * span[a]:
        die("aabbWalls did not put the inner faces at box_min/box_max on axis %d" % a)
sph = [utils.sphere(tuple(pos[i]), float(rad[i]), material=sphere_mat) for i in range(N)]
sph_ids = O.bodies.append(sph)
b = O.bodies[sph_ids[0]]
m = rho * 4.0 / 3.0 * math.pi * rad[0] ** 3
if abs(b.state.mass / m - 1) > 1e-12 or abs(b.state.inertia[0] / (0.4 * m * rad[0] ** 2) - 1) > 1e-12:
    die("sphere mass/inertia differ from rho*4/3*pi*R^3 and 2/5*m*R^2")
for k, i in enumerate(sph_ids):
    s = O.bodies[i].state
    s.vel = tuple(vel[k])
    s.angVel = tuple(angvel[k])

# YADE's capillary engine reads M(r=...) from the current directory when it is constructed
# (postLoad); the files are opened there and kept in memory.
_cwd = os.getcwd()
os.chdir(table_dir)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=verlet, label="collider"),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_CapillaryPhys()],
        [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)],
    ),
    Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=suction, surfaceTension=gamma,
                                          fusionDetection=False, createDistantMeniscii=False, label="cap"),
    # Continuum sign convention (traction > 0): goals are negative for compression.
    # strainDamping=0: the z walls move at exactly 0.5*rate*current_height from the first
    # step (YADE's default 0.99 ramps the wall velocity up over a few hundred steps).
    # stressMask = 1|2: axes 1 (x) and 2 (y) stress controlled, axis 3 (z) strain-rate controlled.
    TriaxialStressController(internalCompaction=False, stressMask=3,
                             goal1=-confinement, goal2=-confinement, goal3=-strain_rate,
                             thickness=thick, strainDamping=0.0, stressDamping=1.0 - servo_gain,
                             label="tsc"),
    NewtonIntegrator(damping=damping, gravity=(0, 0, 0), label="newton"),
]
os.chdir(_cwd)
O.dt = dt
# Lateral speed cap as pendular's (servo_speed_factor x axial wall speed, eps_rate*H0/2).
# YADE scales max_vel per axis by 3*L_axis/(W+H+D), i.e. ~1 for a near-cubic box.
if strain_rate > 0:
    tsc.max_vel = servo_speed_factor * 0.5 * strain_rate * float(span[2])

# Contact history: pendular stores, per pair (i < j), the tangential force on j
# (solver/physics/elastic_coulomb.hpp). YADE's FrictPhys.shearForce is the shear force on
# body id2 (Law2 applies -(normalForce + shearForce) to id1), so it is copied as is when
# id1 is i's body and negated otherwise. Pairs no longer overlapping are skipped.
n_loaded = 0
n_men = 0
n_stretched = 0
for k in range(n_hist):
    a_, b_ = int(pairs[k, 0]), int(pairs[k, 1])
    touching = np.linalg.norm(pos[b_] - pos[a_]) < rad[a_] + rad[b_]
    if not (touching and load_history) and not men[k]:
        continue
    inter = utils.createInteraction(sph_ids[a_], sph_ids[b_])
    if touching and load_history:
        ft = shear[k] if inter.id1 == sph_ids[a_] else -shear[k]
        inter.phys.shearForce = Vector3(float(ft[0]), float(ft[1]), float(ft[2]))
        n_loaded += 1
    if men[k]:
        n_men += 1
        n_stretched += 0 if touching else 1
# CapillaryPhys.meniscus is read-only from Python: on step 1 the law is told to give a
# meniscus to every real sphere-sphere interaction (createDistantMeniscii), i.e. to the
# state's contacts and its flagged stretched pairs (a wet state has a meniscus at every
# contact); from step 2 on menisci form only at contact, as in pendular.
cap.createDistantMeniscii = n_stretched > 0
log("contact history: %d of %d pairs created with their tangential force; %d menisci in the state (Km %.4g), "
    "%d of them stretched (Un > 0)" % (n_loaded, n_hist, n_men, 2.0 * n_men / N, n_stretched))


def machine_busy_seconds():
    """CPU seconds spent non-idle by the whole machine (all cores), from /proc/stat."""
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        return (sum(v) - v[3] - (v[4] if len(v) > 4 else 0)) / float(os.sysconf("SC_CLK_TCK"))
    except (OSError, ValueError, IndexError):
        return float("nan")


def own_cpu_seconds():
    import resource
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def wall_stresses():
    """Compressive stresses (Pa, > 0) from the wall forces of the last step and the current
    inner-face box (own computation, independent of the controller's bookkeeping)."""
    lo = [O.bodies[wall_ids[2 * a]].state.pos[a] + 0.5 * thick for a in range(3)]
    hi = [O.bodies[wall_ids[2 * a + 1]].state.pos[a] - 0.5 * thick for a in range(3)]
    L = [hi[a] - lo[a] for a in range(3)]
    s = []
    for a in range(3):
        area = L[(a + 1) % 3] * L[(a + 2) % 3]
        f_minus = O.forces.f(wall_ids[2 * a])[a]      # pushed towards -a by the grains
        f_plus = O.forces.f(wall_ids[2 * a + 1])[a]   # pushed towards +a
        s.append(0.5 * (f_plus - f_minus) / area)
    return s, L


V_grains = float(sum(4.0 / 3.0 * math.pi * float(rr) ** 3 for rr in rad))


def wet_state():
    """Sr (%), Km, number of menisci, mean capillary force (N), from YADE's interactions and
    the current inner-face box."""
    lo = [O.bodies[wall_ids[2 * a]].state.pos[a] + 0.5 * thick for a in range(3)]
    hi = [O.bodies[wall_ids[2 * a + 1]].state.pos[a] - 0.5 * thick for a in range(3)]
    vbox = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])
    vw, nm, fsum = 0.0, 0, 0.0
    for i in O.interactions:
        if not i.isReal or i.id1 < 6 or i.id2 < 6:
            continue
        if i.phys.meniscus and i.phys.vMeniscus > 0:
            vw += i.phys.vMeniscus
            nm += 1
            fsum += i.phys.fCap.norm()
    return 100.0 * vw / (vbox - V_grains), 2.0 * nm / N, nm, (fsum / nm if nm else 0.0)


# ---------------------------------------------------------------- one step: check the stiffnesses
O.run(1, True)
cap.createDistantMeniscii = False
err_ss, err_ws, ks_ratio, nss, nws = 0.0, 0.0, [], 0, 0
for i in O.interactions:
    if not i.isReal:
        continue
    b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
    if i.id1 >= 6 and i.id2 >= 6:
        r1, r2 = b1.shape.radius, b2.shape.radius
        kn = 2.0 * E * r1 * r2 / (r1 + r2)
        err_ss = max(err_ss, abs(i.phys.kn - kn) / kn)
        ks_ratio.append(i.phys.ks / i.phys.kn)
        nss += 1
    else:
        r = (b2 if i.id1 < 6 else b1).shape.radius
        kn = 2.0 * E * r
        err_ws = max(err_ws, abs(i.phys.kn - kn) / kn)
        if i.phys.tangensOfFrictionAngle != 0.0:
            die("wall contact with nonzero friction")
        nws += 1
log("after step 1: %d sphere-sphere interactions (contacts and stretched menisci), max |kn/(2E R1R2/(R1+R2)) - 1| = %.2e, ks/kn in [%.6g, %.6g]; "
    "%d wall contacts, max |kn/(2E R) - 1| = %.2e, wall friction 0"
    % (nss, err_ss, min(ks_ratio) if ks_ratio else float("nan"), max(ks_ratio) if ks_ratio else float("nan"),
       nws, err_ws))
sr1, km1, nm1, fm1 = wet_state()
log("after step 1: Sr = %.5g %%, Km = %.5g (%d menisci), mean capillary force %.5g N" % (sr1, km1, nm1, fm1))
if err_ss > 1e-9 or err_ws > 10.0 / wall_stiff or (ks_ratio and abs(max(ks_ratio) - alpha) > 1e-9):
    die("contact stiffnesses do not match the pendular model (see message above)")

# ---------------------------------------------------------------- warm-up (untimed), then timed steps
if warmup > 1:
    O.run(warmup - 1, True)
s0, _ = wall_stresses()
log("after warm-up (%d steps): sigma_x=%.4g sigma_y=%.4g sigma_z=%.4g Pa (goal lateral %.4g), verletDist=%.4g m"
    % (O.iter, s0[0], s0[1], s0[2], confinement, collider.verletDist))
it0 = O.iter
coll0 = collider.numAction
busy0, cpu0 = machine_busy_seconds(), own_cpu_seconds()
t0 = time.perf_counter()
O.run(steps, True)
wall = time.perf_counter() - t0
cpu = own_cpu_seconds() - cpu0
other = machine_busy_seconds() - busy0 - cpu
if other > 0.05 * wall:
    log("warning: other processes used %.1f CPU-s during the %.1f s timed window: the machine was busy, "
        "this step rate is not clean" % (other, wall))
done = O.iter - it0
sr2, km2, nm2, fm2 = wet_state()
s, L = wall_stresses()
ncontacts = sum(1 for i in O.interactions if i.isReal)
ninter = len(O.interactions)
out = {
    "code": "yade",
    "version": yade.config.version,
    "threads": int(O.numThreads),
    "particles": N,
    "steps": done,
    "wall_seconds": wall,
    "particle_steps_per_second": N * done / wall,
    "sigma_axial": s[2],
    "sigma_lateral": 0.5 * (s[0] + s[1]),
    "sigma_lateral_goal": confinement,
    "dt": O.dt,
    "strain_rate": strain_rate,
    "strain_rate_measured": -float(tsc.strainRate()[2]),
    # the controller's own measure (stress vectors, < 0 in compression on both walls)
    "tsc_sigma_axial": -0.5 * (float(tsc.stress(4)[2]) + float(tsc.stress(5)[2])),
    "tsc_sigma_lateral": -0.25 * sum(float(tsc.stress(k)[k // 2]) for k in range(4)),
    "skin": skin,
    "verlet_dist": collider.verletDist,
    "warmup_steps": warmup,
    "history_contacts_loaded": n_loaded,
    "contacts": ncontacts,
    "interactions": ninter,          # incl. virtual ones (overlapping bounds, no contact)
    "collider_runs": collider.numAction - coll0,
    "cpu_seconds": cpu,              # this process, timed window (all its threads)
    "other_cpu_seconds": other,      # the rest of the machine in the timed window (should be ~0)
    "box": L,
    "state": os.path.abspath(state_path),
    "suction": suction,
    "surface_tension": gamma,
    "tables": table_dir,
    "menisci_loaded": n_men,
    "sr_step1": sr1, "km_step1": km1, "menisci_step1": nm1, "mean_fcap_step1": fm1,
    "sr_end": sr2, "km_end": km2, "menisci_end": nm2, "mean_fcap_end": fm2,
}
sys.stdout.write(json.dumps(out) + "\n")
sys.stdout.flush()
