// The capillary law's view of the bridge tables: dimensional, one suction.
//
// For one imposed suction Δu, surface tension γ and contact angle θ, and grains with radii in
// [R_min, R_max], a pair (Ra, Rb) at separation Un has r = R2/R1 and u* = Δu·R2/γ with
// R2 = max(Ra, Rb). Since u* is proportional to R2, the table is built over
// (ln r, ln u*, ξ) with u* in [Δu·R_min/γ, Δu·R_max/γ]: its u* axis *is* the R2 axis,
// shifted by ln(Δu/γ), so polydisperse pairs are exact up to interpolation error, whatever Δu
// (docs/bridge.md §4.3). Δu = 0 gives a table with a single u* = 0 node.
//
// Hot-loop contract: `at` and `rupture_separation` are const, noexcept, allocation-free,
// reentrant (call them from any number of threads), and make no virtual call. A pair outside
// the radius range falls back to the exact solver (slow, still allocation-free) and is counted.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "bridge/table.hpp"

namespace pendular::bridge {

/// How the capillary law gets a bridge: interpolated in the table of Young-Laplace solutions
/// (the DEM default), solved exactly at every evaluation (verification: milliseconds per
/// meniscus-step), or from the toroidal approximation at every evaluation (docs/bridge.md).
enum class BridgeModel { table, exact, toroidal };

struct CapillaryConditions {
  double suction = 0.0;         ///< Δu = u_gas − u_liquid, Pa, >= 0
  double surface_tension = 0.0; ///< γ, N/m, > 0
  double contact_angle = 0.0;   ///< θ, radians, [0, π/2); tables: <= max_table_contact_angle_deg
  std::string validate() const;
};

/// Table resolution as the largest node spacings; the defaults (9 × 5 × 33 nodes for radii
/// within a factor 2) keep |ΔF|/F below ~1e-5 (docs/accuracy.md).
struct CapillaryResolution {
  double max_ln_r_spacing = 0.09; ///< r in [1, 2]: 9 nodes
  double max_ln_u_spacing = 0.18; ///< a factor-2 radius range: 5 nodes
  int n_xi = 33;
  double node_tolerance = 1e-8;
};

/// The meniscus of one pair, SI units. Filling angles are per argument: delta_a on the sphere
/// passed first (Ra), delta_b on the second.
struct PairBridge {
  bool exists = false;
  double force = 0.0;                  ///< N, attractive positive, along the line of centres
  double volume = 0.0;                 ///< m³
  double delta_a = 0.0, delta_b = 0.0; ///< rad
};

/// The capillary law's per-meniscus cache (filled by CapillaryTable::force on first use): what
/// a lookup at the pair's fixed radii needs, so that a step does a 1-D interpolation in ξ
/// (stretched bridge) or nothing at all (Un ≤ 0: the contact force). A pure function of the
/// pair's radii, the table and the current ξ cell: it may be dropped (reset to {}) at any
/// time, and must be reset when the table changes.
struct MeniscusProfile {
  double R2 = 0.0;            ///< m, larger radius; 0: not filled yet
  double s_rup = 0.0;         ///< S*_rup(r, u*); −1: pair outside the radius range (exact solver)
  double contact_force = 0.0; ///< N, the force at Un ≤ 0
  BridgeTable::ForceWindow window;
};

class CapillaryTable {
public:
  /// Throws std::invalid_argument (message names the quantity and range) on invalid input.
  static CapillaryTable build(const CapillaryConditions& c, double radius_min, double radius_max,
                              const CapillaryResolution& res = {});
  /// No table: every lookup solves the bridge with `model` (exact or toroidal), for any
  /// pair; the table model is refused (use build).
  static CapillaryTable solved(const CapillaryConditions& c, double radius_min, double radius_max,
                               BridgeModel model);
  /// From a stored dimensionless table (HDF5); checks that it covers the radius range.
  static CapillaryTable from_table(const CapillaryConditions& c, double radius_min,
                                   double radius_max, BridgeTable table);

  // Copyable and movable (a suction path rebuilds the table at each stage); the fallback
  // counter is carried over.
  CapillaryTable(const CapillaryTable& o)
      : cond_(o.cond_), rmin_(o.rmin_), rmax_(o.rmax_), model_(o.model_), table_(o.table_),
        fallbacks_(o.fallbacks()) {}
  CapillaryTable(CapillaryTable&& o) noexcept
      : cond_(o.cond_), rmin_(o.rmin_), rmax_(o.rmax_), model_(o.model_),
        table_(std::move(o.table_)), fallbacks_(o.fallbacks()) {}
  CapillaryTable& operator=(CapillaryTable o) noexcept {
    cond_ = o.cond_;
    rmin_ = o.rmin_;
    rmax_ = o.rmax_;
    model_ = o.model_;
    table_ = std::move(o.table_);
    fallbacks_.store(o.fallbacks(), std::memory_order_relaxed);
    return *this;
  }

  /// Largest Un (m) at which the pair's bridge exists: the capillary law's reach.
  double rupture_separation(double Ra, double Rb) const noexcept;
  /// The bridge at separation Un (m); Un <= 0 gives the value at Un = 0; exists = false for
  /// Un > rupture_separation(Ra, Rb). Hot kernel: reads the table (BridgeTable::at), writes
  /// only the returned value (and the fallback counter for out-of-range pairs).
  PairBridge at(double Ra, double Rb, double Un) const noexcept;
  /// The force only (N, attractive), negative beyond rupture: the DEM step's lookup. Equal
  /// to at(Ra, Rb, Un).force where the bridge exists.
  double force(double Ra, double Rb, double Un) const noexcept;
  /// force(Ra, Rb, Un) through the pair's profile `p` (filled on first use, then reused; see
  /// MeniscusProfile). Exists exactly where force(Ra, Rb, Un) does; the force agrees with it
  /// to round-off (tests/wet). Hot kernel: reads `p` (and the table when ξ changes cell),
  /// writes `p` only.
  double force(double Ra, double Rb, double Un, MeniscusProfile& p) const noexcept;
  /// Largest rupture separation over all pairs in the radius range (neighbour-grid reach).
  double max_rupture_separation() const noexcept;

  /// Whether the table answers this pair (false for every pair of a solved model).
  bool covers(double Ra, double Rb) const noexcept;
  BridgeModel model() const { return model_; }
  const CapillaryConditions& conditions() const { return cond_; }
  double radius_min() const { return rmin_; }
  double radius_max() const { return rmax_; }
  const BridgeTable& table() const { return table_; }
  /// Lookups answered by solving the bridge (pairs outside the radius range, or every
  /// lookup of a solved model) so far.
  std::uint64_t fallbacks() const { return fallbacks_.load(std::memory_order_relaxed); }

private:
  CapillaryTable() = default;
  /// The bridge solved for this pair with the exact solver (table model: the fallback
  /// outside the radius range) or the toroidal approximation.
  PairBridge exact(double Ra, double Rb, double Un) const noexcept;
  void fill_profile(double Ra, double Rb, MeniscusProfile& p) const noexcept;
  CapillaryConditions cond_;
  double rmin_ = 0.0, rmax_ = 0.0;
  BridgeModel model_ = BridgeModel::table;
  BridgeTable table_;
  mutable std::atomic<std::uint64_t> fallbacks_{0};
};

} // namespace pendular::bridge
