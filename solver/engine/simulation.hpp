#pragma once
// The DEM state and one explicit step. Loading stages drive it: they set wall velocities
// and friction, call step(), and read measurements.
#include "engine/contact_store.hpp"
#include "engine/neighbour_grid.hpp"
#include "engine/particles.hpp"
#include "engine/wall_box.hpp"
#include "physics/capillary_law.hpp"
#include "physics/elastic_coulomb.hpp"
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace pendular {

struct EngineParams {
  double damping = 0.2;         // Cundall's local non-viscous damping coefficient λ
  double timestep_safety = 0.3; // dt = safety · dt_crit (see timestep.hpp)
  double skin_ratio = 0.3;      // Verlet skin as a fraction of the smallest radius
  Vec3 gravity = Vec3::Zero();  // m/s²
};

/// Energy bookkeeping accumulated since the start of the run (J).
struct EnergyTally {
  double wall_work = 0.0;        // work done by the walls on the particles
  double slip_dissipation = 0.0; // Coulomb slip
  double damping_dissipation = 0.0;
  double gravity_work = 0.0;
};

/// Thrown when the state stops being a number; names what went wrong.
struct NumericalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Simulation {
public:
  Particles particles;
  WallBox walls;
  ContactStore contacts;
  NeighbourGrid grid;
  physics::ElasticCoulombParams contact_law;
  EngineParams engine;
  double density = 2600.0; // kg/m³
  double timestep = 0.0;   // s
  std::int64_t step_count = 0;
  double time = 0.0;
  EnergyTally energy;

  // Capillary law: null in a dry run, and then no capillary work is done anywhere.
  std::shared_ptr<const bridge::CapillaryTable> capillary;
  physics::CapillaryParams capillary_params;

  /// Sets dt from the critical step and the neighbour skin from the radii.
  void prepare();
  /// One step: neighbour list if needed, pair forces (summed per particle block), the
  /// cross-block sums with walls and the integration (leapfrog with local damping), wall
  /// motion.
  void step();
  /// Switches the capillary law on (or to a new suction): the neighbour search reaches to
  /// the largest rupture distance, and with `stretched` (start of a drying-branch wet
  /// state) menisci form at the next evaluation wherever Un ≤ U_rupture. Existing menisci
  /// are kept; they break where the new rupture distance is exceeded.
  void set_capillary(std::shared_ptr<const bridge::CapillaryTable> table,
                     const physics::CapillaryParams& params, bool stretched);
  /// Changes the interparticle friction; existing shear forces are cut to the new limit.
  void set_friction(double friction_deg);

  // Measurements on the current state (all deterministic reductions).
  double kinetic_energy() const;
  double elastic_energy() const;
  /// Mean |resultant force| over particles / mean |contact force| over contacts.
  double unbalanced_force_ratio() const;
  double solid_volume() const;
  double porosity() const { return 1.0 - solid_volume() / walls.volume(); }
  /// 2·(touching particle pairs)/N; walls are not counted.
  double coordination_number() const;

private:
  template <bool Wet> void compute_pair_forces();
  bool form_stretched_menisci_ = false;
  void sum_walls_and_integrate();
  // The step's sums of force and torque, contacts.sum_rows() rows: the spheres' (copied to
  // particles.force and .torque once complete), then the cross-block pairs' (ContactStore).
  SphereVectors force_rows_, torque_rows_;
};

} // namespace pendular
