// Tabulated bridges for the DEM hot loop: F*, V*, δ1, δ2 over (r, u*, S*) for one contact
// angle, with the rupture edge preserved exactly (docs/bridge.md §4).
//
// Grid: ln r (n_r nodes) × ln u* (n_u nodes; one node = a single suction, u* may then be 0)
// × ξ (n_xi nodes), where along the stable branch
//     S* = S*_rup(r, u*)·(1 − ξ²),   ξ = 0 at rupture, ξ = 1 at contact.
// The square root makes the tabulated quantities smooth in ξ: near rupture
// S*_rup − S* ∝ (δ1 − δ1_rup)², so they are analytic in ξ, not in S*. A lookup interpolates
// S*_rup(r, u*) first; beyond it there is no bridge, below it the bridge is interpolated with
// 4-point Lagrange (cubic) weights in each direction, on the logarithms of the (positive)
// quantities, which are close to power laws of r and u*. No value is blended towards zero near
// the edge, and no force exists beyond it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bridge/case.hpp"

namespace pendular::bridge {

struct TableSpec {
  double contact_angle = 0.0; ///< θ, radians, in [0, max_table_contact_angle_deg·deg]
  double r_min = 1.0, r_max = 2.0;
  int n_r = 9;
  double u_min = 1.0, u_max = 1.0; ///< u* range; u_min = u_max (n_u = 1) for one suction
  int n_u = 1;
  int n_xi = 33;
  SolverOptions solver{1e-8, 20000}; ///< node accuracy; far below the interpolation error
  /// Empty if valid, else a message naming the field and the accepted range.
  std::string validate() const;
};

/// Values interpolated by BridgeTable::at, dimensionless (DESIGN.md conventions).
struct TableBridge {
  bool exists = false;
  double force = 0.0, volume = 0.0, delta1 = 0.0, delta2 = 0.0;
};

/// Interpolation error measured against the exact solver at random off-grid points.
struct TableError {
  int samples = 0;
  double force_max = 0.0, force_median = 0.0;   ///< |ΔF*|/F*
  double volume_max = 0.0, volume_median = 0.0; ///< |ΔV*|/V*
  double rupture_max = 0.0;                     ///< |ΔS*_rup|/S*_rup
  double delta_max_deg = 0.0;                   ///< max |Δδ1|, |Δδ2| in degrees
  int edge_mismatches =
      0; ///< samples within the rupture error of the edge, exact and table disagreeing on existence
};

class BridgeTable {
public:
  static constexpr int n_fields = 4; ///< F*, V*, δ1, δ2 per node
  enum Field { force_f = 0, volume_f = 1, delta1_f = 2, delta2_f = 3 };

  BridgeTable() = default;
  /// Solve every node (OpenMP over radius ratios). Throws std::invalid_argument on a bad spec
  /// and on a node where the exact solver finds no bridge (naming it): every node holds a
  /// solution, none a placeholder.
  static BridgeTable build(const TableSpec& spec);
  /// Reassemble from stored arrays (HDF5 reader). Throws std::invalid_argument if inconsistent
  /// or if `unreachable_nodes` (nodes stored without a bridge) is not 0.
  static BridgeTable from_arrays(const TableSpec& spec, std::vector<double> rupture,
                                 std::vector<double> nodes, int unreachable_nodes);

  const TableSpec& spec() const { return spec_; }
  /// ln S*_rup at the (n_r × n_u) nodes, u fastest.
  const std::vector<double>& rupture_nodes() const { return rupture_; }
  /// ln of the node values (all positive on the stable branch), index
  /// ((i·n_u + j)·n_xi + k)·n_fields + field.
  const std::vector<double>& node_values() const { return nodes_; }
  /// Nodes without a bridge: always 0, since build and from_arrays refuse such a table (kept
  /// for the file attribute and the benchmarks' reports).
  int unreachable_nodes() const { return 0; }
  double build_seconds() const { return build_seconds_; }

  bool covers(double r, double u_star) const noexcept;
  /// Interpolated S*_rup. Precondition: covers(r, u*) (clamped to the grid otherwise).
  double rupture_separation(double r, double u_star) const noexcept;
  /// Interpolated bridge at S* (S* <= 0 → the value at contact); exists = false beyond rupture.
  /// Hot kernel: reads 16 doubles of rupture_ and 64×4 of nodes_ (contiguous in ξ), writes
  /// nothing; no allocation, reentrant. Precondition: covers(r, u*) (clamped otherwise).
  TableBridge at(double r, double u_star, double S) const noexcept;
  /// The force field only (what the DEM step needs): F* at S*, or a negative value beyond
  /// rupture. Same interpolation as at(), a quarter of its node reads and one exponential.
  double force_at(double r, double u_star, double S) const noexcept;

  /// Per-pair cache of the force lookup at a fixed (r, u*) (one meniscus: its radii never
  /// change): the (r, u*) stencils contracted over the 4 ξ nodes of the current ξ cell,
  /// g_c = Σ_a Σ_b w_a(r)·w_b(u*)·ln F*(a, b, first + c). Refilled when ξ's stencil moves.
  struct ForceWindow {
    int first = -1; ///< first ξ node of the window; -1: empty
    double ln_force[4] = {0.0, 0.0, 0.0, 0.0};
  };
  /// force_at(r, u*, S) for a pair whose S*_rup = rupture_separation(r, u*) is passed in:
  /// the same stencils, but the (r, u*) part of the sum is done once per ξ cell (in `w`)
  /// instead of at every call, so a call costs one ξ stencil, 4 products and one exponential.
  /// Exists exactly where force_at does (same S*_rup, same test); the force agrees with
  /// force_at to round-off (the 64-term sum is reassociated). Writes only `w`.
  double force_at(double r, double u_star, double s_rup, double S, ForceWindow& w) const noexcept;

  /// Compare with the exact solver (tolerance 1e-10) at `samples` random points (fixed seed).
  TableError measure_error(int samples, unsigned seed = 12345) const;

private:
  struct Stencil {
    int first = 0, count = 1;
    double w[4] = {1.0, 0.0, 0.0, 0.0};
  };
  static Stencil stencil(double x, double x0, double dx, int n) noexcept;
  Stencil r_stencil(double r) const noexcept;
  Stencil u_stencil(double u) const noexcept;
  /// Stencil in ξ = √(1 − S*/S*_rup) for S* ≤ S*_rup (S* ≤ 0, in contact, is taken as ξ = 1).
  Stencil xi_stencil(double S, double s_rup) const noexcept;
  /// S*_rup interpolated (in ln S*_rup) with the (r, u*) stencils.
  double rupture_at(const Stencil& sr, const Stencil& su) const noexcept;
  /// Stencils of a lookup at (r, u*, S*); false beyond the interpolated rupture edge.
  bool locate(double r, double u, double S, Stencil& sr, Stencil& su, Stencil& sx) const noexcept;
  /// The n_fields values of node (ir, iu, ixi); the nodes of one (ir, iu) are contiguous in ξ.
  const double* node_fields(int ir, int iu, int ixi) const noexcept {
    return &nodes_[((static_cast<std::size_t>(ir) * spec_.n_u + iu) * spec_.n_xi + ixi) * n_fields];
  }
  double node_r(int i) const;
  double node_u(int j) const;
  double node_xi(int k) const { return static_cast<double>(k) / (spec_.n_xi - 1); }

  TableSpec spec_;
  std::vector<double> rupture_;
  std::vector<double> nodes_;
  double build_seconds_ = 0.0;
};

} // namespace pendular::bridge
