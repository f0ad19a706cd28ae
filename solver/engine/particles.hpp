#pragma once
// Spheres as a structure of arrays. Index = particle id, stable for the whole run
// (generation sorts particles spatially once, before anything is recorded).
#include "engine/vec.hpp"
#include <cstddef>
#include <vector>

namespace pendular {

struct Particles {
  SphereVectors position;         // m
  SphereVectors velocity;         // m/s, at t - dt/2 between steps (leapfrog)
  SphereVectors angular_velocity; // rad/s, at t - dt/2
  SphereVectors force;            // N, resultant of the current step
  SphereVectors torque;           // N·m
  std::vector<double> radius;     // m
  std::vector<double> mass;       // kg
  std::vector<double> inertia;    // kg·m², I = 2/5 m R² (solid sphere)

  std::size_t size() const { return radius.size(); }

  /// Appends a sphere at rest; mass and inertia follow from the density.
  void add(const Vec3& x, double r, double density);
  void resize(std::size_t n);
  /// Reorders every array by `order` (new index k holds old particle order[k]).
  void permute(const std::vector<std::size_t>& order);
};

} // namespace pendular
