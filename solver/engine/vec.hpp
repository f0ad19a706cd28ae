#pragma once
// Vector types shared by the engine. Eigen's 3-vectors of doubles are not over-aligned,
// and the padded one's 32-byte alignment is honoured by std::allocator (C++17 aligned new),
// so both sit in std::vector without Eigen's aligned allocator.
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products
#include <vector>

namespace pendular {
using Vec3 = Eigen::Vector3d;

/// A sphere's 3-vector in four doubles, 32-byte aligned, the fourth held at 0: the
/// per-sphere arrays of Particles use it, so that the step moves a sphere's vector with one
/// 256-bit load or store (two with SSE2 only) and transposes four of them with a few
/// shuffles (engine/lane_transpose.hpp). It is a Vec3 in every expression. The padding is
/// written only by copies of another PaddedVec3 and by the engine's row operations, which
/// write 0 there (0 ± 0, 0 · finite, transposes that insert 0), so it stays 0 and the SIMD
/// lanes that carry it compute 0s.
///
/// A PaddedVec3* converts to a Vec3* (base class) but does not index like one: arrays of
/// PaddedVec3 are read through PaddedVec3 pointers or element by element.
struct alignas(32) PaddedVec3 : Vec3 {
  PaddedVec3() : Vec3(Vec3::Zero()) {}
  PaddedVec3(double x, double y, double z) : Vec3(x, y, z) {}
  template <class Derived> PaddedVec3(const Eigen::MatrixBase<Derived>& v) : Vec3(v) {}
  template <class Derived> PaddedVec3& operator=(const Eigen::MatrixBase<Derived>& v) {
    Vec3::operator=(v);
    return *this;
  }
  double padding = 0.0;
};
static_assert(sizeof(PaddedVec3) == 4 * sizeof(double) && alignof(PaddedVec3) == 32);

/// One 3-vector per sphere (positions, velocities, spins, forces, torques).
using SphereVectors = std::vector<PaddedVec3>;
} // namespace pendular
