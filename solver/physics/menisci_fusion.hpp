#pragma once
// Menisci fusion detection, Scholtès et al. (2009) "numerical procedure for menisci
// fusion": on grain g, the menisci it shares with grains i and j overlap when the angle
// O_i O_g O_j is smaller than δ_gi + δ_gj, with δ_gi the filling angle of meniscus (g, i)
// *on grain g* (δ1 if g is the smaller sphere of that pair, δ2 otherwise). The pendular
// assumption holds while fused menisci are rare; forces are not altered.
#include "engine/vec.hpp"
#include <cstdint>
#include <vector>

namespace pendular::physics {

struct MeniscusGeometry {
  std::uint32_t first, second;      // grains
  double delta_first, delta_second; // filling angle on each grain, rad
};

/// fused[m] = 1 if meniscus m overlaps another meniscus on either of its grains.
std::vector<std::uint8_t> detect_fused_menisci(const SphereVectors& position,
                                               const std::vector<MeniscusGeometry>& menisci);

} // namespace pendular::physics
