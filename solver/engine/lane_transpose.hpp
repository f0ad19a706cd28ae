#pragma once
// Moves between a sphere's padded 3-vector (PaddedVec3, x y z 0: a "row") and the pair
// loop's lane columns (PairLanes: one column per component, lane q at index q), four lanes
// at a time, and arithmetic on whole rows. With AVX a 4 × 4 transpose does a move in about
// a dozen instructions where element-wise copies take 24; without AVX the same moves are
// made one double at a time. The moves do no arithmetic and the row operations are the
// scalar operations per component, so the bits do not depend on which version is built.
#include <cstddef>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace pendular::lanes {

#if defined(__AVX__)
/// x, y, z = the first three components of the rows a, b, c, d (lane 0 from a).
inline void transpose_rows(__m256d a, __m256d b, __m256d c, __m256d d, __m256d& x, __m256d& y,
                           __m256d& z) {
  const __m256d ab_even = _mm256_unpacklo_pd(a, b);   // a0 b0 a2 b2
  const __m256d ab_odd = _mm256_unpackhi_pd(a, b);    // a1 b1 a3 b3
  const __m256d cd_even = _mm256_unpacklo_pd(c, d);   // c0 d0 c2 d2
  const __m256d cd_odd = _mm256_unpackhi_pd(c, d);    // c1 d1 c3 d3
  x = _mm256_permute2f128_pd(ab_even, cd_even, 0x20); // a0 b0 c0 d0
  y = _mm256_permute2f128_pd(ab_odd, cd_odd, 0x20);   // a1 b1 c1 d1
  z = _mm256_permute2f128_pd(ab_even, cd_even, 0x31); // a2 b2 c2 d2
}
#endif

/// x[0..3], y[0..3], z[0..3] = components of the rows base + at[0..3] (rows and columns
/// 32-byte aligned).
inline void rows_to_columns(const double* base, const std::size_t at[4], double* x, double* y,
                            double* z) {
  const double* const r[4] = {base + at[0], base + at[1], base + at[2], base + at[3]};
#if defined(__AVX__)
  __m256d cx, cy, cz;
  transpose_rows(_mm256_load_pd(r[0]), _mm256_load_pd(r[1]), _mm256_load_pd(r[2]),
                 _mm256_load_pd(r[3]), cx, cy, cz);
  _mm256_store_pd(x, cx);
  _mm256_store_pd(y, cy);
  _mm256_store_pd(z, cz);
#else
  for (int q = 0; q < 4; ++q) x[q] = r[q][0], y[q] = r[q][1], z[q] = r[q][2];
#endif
}

/// Rows base + at[0..3] = (x[q], y[q], z[q], 0) (rows and columns 32-byte aligned).
inline void columns_to_rows(const double* x, const double* y, const double* z, double* base,
                            const std::size_t at[4]) {
#if defined(__AVX__)
  const __m256d a = _mm256_load_pd(x), b = _mm256_load_pd(y), c = _mm256_load_pd(z);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d xy_even = _mm256_unpacklo_pd(a, b);    // x0 y0 x2 y2
  const __m256d xy_odd = _mm256_unpackhi_pd(a, b);     // x1 y1 x3 y3
  const __m256d z0_even = _mm256_unpacklo_pd(c, zero); // z0 0 z2 0
  const __m256d z0_odd = _mm256_unpackhi_pd(c, zero);  // z1 0 z3 0
  _mm256_store_pd(base + at[0], _mm256_permute2f128_pd(xy_even, z0_even, 0x20));
  _mm256_store_pd(base + at[1], _mm256_permute2f128_pd(xy_odd, z0_odd, 0x20));
  _mm256_store_pd(base + at[2], _mm256_permute2f128_pd(xy_even, z0_even, 0x31));
  _mm256_store_pd(base + at[3], _mm256_permute2f128_pd(xy_odd, z0_odd, 0x31));
#else
  for (int q = 0; q < 4; ++q) {
    double* const r = base + at[q];
    r[0] = x[q], r[1] = y[q], r[2] = z[q], r[3] = 0.0;
  }
#endif
}

/// rows[q] = (x[q], y[q], z[q], 0) for q = 0..3 (rows: 4 × 4 doubles, 32-byte aligned).
inline void columns_to_rows(const double* x, const double* y, const double* z, double (*rows)[4]) {
  const std::size_t at[4] = {0, 4, 8, 12};
  columns_to_rows(x, y, z, rows[0], at);
}

/// A padded row as one value (GCC/Clang vector extension: one AVX register when built for
/// it, two SSE2 ones otherwise). Its arithmetic is per component, the scalar operations on
/// each of the four doubles, so the bits are those of the scalar code; a scalar operand is
/// applied to every component.
typedef double Row __attribute__((vector_size(32), __may_alias__));
inline Row load_row(const double* p) {
  return *reinterpret_cast<const Row*>(p);
}
inline void store_row(double* p, Row r) {
  *reinterpret_cast<Row*>(p) = r;
}

/// sum += row, or sum -= row, on 32-byte aligned rows (a padded vector's padding stays 0).
inline void add_row(double* sum, const double* row) {
  store_row(sum, load_row(sum) + load_row(row));
}
inline void subtract_row(double* sum, const double* row) {
  store_row(sum, load_row(sum) - load_row(row));
}
/// sum += scale · row (the product rounded, then the sum: two operations per component).
inline void add_scaled_row(double* sum, double scale, const double* row) {
  store_row(sum, load_row(sum) + scale * load_row(row));
}

} // namespace pendular::lanes
