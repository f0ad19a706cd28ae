#pragma once
// Arrays of 3-vectors as the n × 3 rows of doubles that run and state files hold. The
// engine's per-sphere arrays are padded to four doubles (engine/vec.hpp), so they are
// never written to a file straight from memory.
#include "engine/vec.hpp"
#include <vector>

namespace pendular::io {

/// V: Vec3 or PaddedVec3.
template <class V> std::vector<double> to_rows(const std::vector<V>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int a = 0; a < 3; ++a) out[3 * i + a] = v[i][a];
  return out;
}

template <class V = Vec3> std::vector<V> from_rows(const std::vector<double>& d) {
  std::vector<V> out(d.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return out;
}

} // namespace pendular::io
