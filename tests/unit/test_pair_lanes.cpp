// The SIMD lane form of the pair kernel (engine/pair_lanes.hpp) against the pair-by-pair
// Vec3 statement of the same physics (contact point, relative velocity, eqs. Kn, Kt, E with
// the shear carried into the rotated contact plane): both do the same operations in the
// same order and no build contracts them into fused multiply-adds, so every result must be
// equal to the bit. Random pairs cover contact and separation, fresh and carried shear,
// sticking and Coulomb slip, and pairs that just separated (history to be forgotten).
#include "engine/contact_store.hpp"
#include "engine/pair_lanes.hpp"
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <random>

using namespace pendular;

namespace {
constexpr double E = 50e6, kAlpha = 0.5, kDt = 5.5e-8;
const double kMu = std::tan(30.0 * std::numbers::pi / 180.0);

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct Pair {
  Vec3 xi, xj, vi, vj, wi, wj, shear;
  double ri, rj, kn, normal_force;
};

struct Expected {
  Vec3 force, torque_i, torque_j, shear;
  double normal_force, slip;
  bool touching;
};

// The law as Vec3 statements (the pair-by-pair form the step used before the lanes).
Expected reference(const Pair& p) {
  Expected e{};
  const Vec3 d = p.xj - p.xi;
  const double reach = p.ri + p.rj;
  e.touching = !(d.squaredNorm() > reach * reach);
  if (!e.touching) {
    e.shear = p.normal_force != 0.0 ? Vec3::Zero() : p.shear;
    return e;
  }
  const double dist = std::sqrt(d.squaredNorm());
  const Vec3 n = d * (1.0 / dist);
  const double un = dist - reach;
  const double arm_i = p.ri + 0.5 * un, arm_j = p.rj + 0.5 * un;
  const Vec3 vrel = (p.vj - arm_j * p.wj.cross(n)) - (p.vi + arm_i * p.wi.cross(n));
  const Vec3 vt = vrel - vrel.dot(n) * n;
  const double spin = 0.5 * (p.wi + p.wj).dot(n);
  const double kt = kAlpha * p.kn, fn = -p.kn * un;
  Vec3 ft = p.shear;
  const double len2 = ft.squaredNorm();
  if (len2 > 0.0) {
    ft -= ft.dot(n) * n;
    const double l2 = ft.squaredNorm();
    if (l2 > 0.0) ft *= std::sqrt(len2 / l2);
    ft += n.cross(ft) * (spin * kDt);
  }
  ft -= kt * kDt * vt;
  const double ft_max = kMu * fn, ft_len = ft.norm();
  if (ft_len > ft_max) {
    e.slip = ft_max * (ft_len - ft_max) / kt;
    ft *= ft_max / ft_len;
  }
  e.shear = ft;
  e.force = fn * n + ft;
  const Vec3 torque_per_arm = -n.cross(ft);
  e.torque_i = arm_i * torque_per_arm;
  e.torque_j = arm_j * torque_per_arm;
  e.normal_force = std::max(fn, std::numeric_limits<double>::min());
  return e;
}

std::vector<Pair> random_pairs(std::size_t count) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(1.75e-5, 3.5e-5), unit(0.0, 1.0);
  auto vec = [&](double scale) -> Vec3 {
    const double a = u(rng), b = u(rng), c = u(rng);
    return Vec3(a, b, c) * scale;
  };
  std::vector<Pair> pairs(count);
  for (Pair& p : pairs) {
    p.ri = radius(rng), p.rj = radius(rng);
    const double reach = p.ri + p.rj;
    const double gap = 0.01 * reach * u(rng); // two thirds touching
    p.xi = vec(1e-3);
    p.xj = p.xi + vec(1.0).normalized() * (reach + gap - 0.003 * reach);
    p.vi = vec(1e-3), p.vj = vec(1e-3), p.wi = vec(20.0), p.wj = vec(20.0);
    p.kn = 2 * E * p.ri * p.rj / reach;
    // History: none, small (sticks) or beyond the Coulomb limit (slips).
    const double limit = kMu * p.kn * 0.003 * reach, pick = unit(rng);
    const Vec3 shear = vec(1.0).normalized() * limit * (pick < 0.6 ? 0.3 : 3.0);
    p.shear = pick < 0.2 ? Vec3(Vec3::Zero()) : shear;
    p.normal_force = unit(rng) < 0.5 ? 0.0 : 1e-3;
  }
  return pairs;
}
// Pairs k0 .. k0 + count − 1 into lanes 0 .. count − 1, as the step's gather and moves do.
void load_lanes(PairLanes& L, const std::vector<Pair>& pairs, std::size_t k0, std::size_t count) {
  for (std::size_t q = 0; q < count; ++q) {
    const Pair& p = pairs[k0 + q];
    const Vec3 d = p.xj - p.xi;
    L.dx[q] = d.x(), L.dy[q] = d.y(), L.dz[q] = d.z();
    L.radius_i[q] = p.ri, L.radius_j[q] = p.rj;
    L.vix[q] = p.vi.x(), L.viy[q] = p.vi.y(), L.viz[q] = p.vi.z();
    L.vjx[q] = p.vj.x(), L.vjy[q] = p.vj.y(), L.vjz[q] = p.vj.z();
    L.wix[q] = p.wi.x(), L.wiy[q] = p.wi.y(), L.wiz[q] = p.wi.z();
    L.wjx[q] = p.wj.x(), L.wjy[q] = p.wj.y(), L.wjz[q] = p.wj.z();
    L.tx[q] = p.shear.x(), L.ty[q] = p.shear.y(), L.tz[q] = p.shear.z();
    L.kn[q] = p.kn;
    L.normal_force[q] = p.normal_force;
  }
}
} // namespace

TEST(PairLanes, EveryLaneEqualsThePairByPairLawToTheBit) {
  static_assert(327 % PairLanes::kLanes != 0, "a partial chunk too");
  const std::vector<Pair> pairs = random_pairs(327);
  std::size_t touching = 0, slipping = 0, forgotten = 0;
  auto L = std::make_unique<PairLanes>();
  // The lanes' new normal and shear forces, as a dry step leaves them in the contact store.
  ContactStore store;
  store.first.assign(pairs.size(), 0);
  store.normal_force.resize(pairs.size());
  store.friction.resize(pairs.size());
  double force_sum = 0.0; // Σ|F| over the touching pairs, from the reference forces
  for (std::size_t k0 = 0; k0 < pairs.size(); k0 += PairLanes::kLanes) {
    const std::size_t count = std::min(PairLanes::kLanes, pairs.size() - k0);
    load_lanes(*L, pairs, k0, count);
    L->evaluate(count, kAlpha, kMu, kDt);
    for (std::size_t q = 0; q < count; ++q) {
      const Pair& p = pairs[k0 + q];
      const Expected e = reference(p);
      SCOPED_TRACE("pair " + std::to_string(k0 + q));
      store.normal_force[k0 + q] = L->normal_force[q];
      store.friction[k0 + q].shear_force = Vec3(L->shear_x[q], L->shear_y[q], L->shear_z[q]);
      EXPECT_EQ(L->shear_x[q], e.shear.x());
      EXPECT_EQ(L->shear_y[q], e.shear.y());
      EXPECT_EQ(L->shear_z[q], e.shear.z());
      if (!e.touching) {
        EXPECT_EQ(L->normal_force[q], 0.0);
        forgotten += p.normal_force != 0.0 && p.shear != Vec3::Zero();
        continue;
      }
      ++touching;
      slipping += e.slip > 0.0;
      EXPECT_EQ(L->normal_force[q], e.normal_force);
      EXPECT_EQ(L->fx[q], e.force.x());
      EXPECT_EQ(L->fy[q], e.force.y());
      EXPECT_EQ(L->fz[q], e.force.z());
      // The sums add arm · (torque per arm) on each sphere.
      const Vec3 per_arm(L->torque_per_arm_x[q], L->torque_per_arm_y[q], L->torque_per_arm_z[q]);
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(L->arm_i[q] * per_arm[a], e.torque_i[a]);
        EXPECT_EQ(L->arm_j[q] * per_arm[a], e.torque_j[a]);
      }
      EXPECT_EQ(L->slip[q], e.slip);
      force_sum += e.force.norm();
    }
  }
  // After a dry step the store finds Σ|F| from these forces, sqrt(Fn² + |Ft|²) per touching
  // pair: the shear force lies in the contact plane to round-off (a few ulp of n·Ft/|Ft|,
  // whose share of |F|² is 2·Fn·(n·Ft)), so 1e-13 relative leaves a margin of about 100. The
  // pairs apart that keep a shear history must not count.
  store.formed_contact_force_sum = std::nullopt;
  EXPECT_NEAR(store.contact_force_sum(), force_sum, 1e-13 * force_sum);
  // The sample exercises every branch of the law.
  EXPECT_GT(touching, pairs.size() / 2);
  EXPECT_GT(slipping, 20u);
  EXPECT_GT(touching - slipping, 20u);
  EXPECT_GT(forgotten, 10u);
}

// The wet lanes' meniscus term (PairLanes::add_capillary) and the rows the sums add
// (form_rows) against the per-pair Vec3 statements the step used before the lanes carried
// them: touching, F − f·n and |F| of that; not touching, −f·n and no torque.
// Same operations in the same order, so every double must be equal; each row's padding 0.
TEST(PairLanes, MeniscusTermAndRowsEqualThePairByPairStatementsToTheBit) {
  static_assert(128 % PairLanes::kLanes == 0, "whole chunks");
  const std::vector<Pair> pairs = random_pairs(128);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> meniscus(0.0, 2e-6); // N, about a bridge at 30 kPa
  auto L = std::make_unique<PairLanes>();
  std::size_t touching = 0, apart = 0;
  for (std::size_t k0 = 0; k0 < pairs.size(); k0 += PairLanes::kLanes) {
    const std::size_t count = PairLanes::kLanes;
    load_lanes(*L, pairs, k0, count);
    L->evaluate(count, kAlpha, kMu, kDt);
    double fcap[PairLanes::kLanes];
    for (std::size_t q = 0; q < count; ++q) L->meniscus_force[q] = fcap[q] = meniscus(rng);
    // The contact results before the meniscus term, as the former code read them.
    std::vector<Vec3> f(count), ti(count), tj(count);
    for (std::size_t q = 0; q < count; ++q) {
      f[q] = Vec3(L->fx[q], L->fy[q], L->fz[q]);
      const Vec3 per_arm(L->torque_per_arm_x[q], L->torque_per_arm_y[q], L->torque_per_arm_z[q]);
      ti[q] = L->arm_i[q] * per_arm;
      tj[q] = L->arm_j[q] * per_arm;
    }
    L->add_capillary(count);
    L->form_rows(count);
    for (std::size_t q = 0; q < count; ++q) {
      SCOPED_TRACE("pair " + std::to_string(k0 + q));
      double norm = std::numeric_limits<double>::quiet_NaN();
      if (L->normal_force[q] > 0.0) { // the former touching branch
        f[q] -= fcap[q] * Vec3(L->nx[q], L->ny[q], L->nz[q]);
        norm = f[q].norm();
        ++touching;
      } else { // attractive along the centre line, no torque
        f[q] = -fcap[q] * Vec3(L->nx[q], L->ny[q], L->nz[q]);
        ti[q].setZero();
        tj[q].setZero();
        ++apart;
      }
      // The torque rows as the sums use them (arm · row): the transposes place the lane's
      // columns, and apart the row is +0, so the torques added are +0 as the former zero
      // torques were (the first test checks the torques against the reference law).
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(L->force_row[q][a], f[q][a]);
        EXPECT_TRUE(same_bits(L->arm_i[q] * L->torque_per_arm_row[q][a], ti[q][a]));
        EXPECT_TRUE(same_bits(L->arm_j[q] * L->torque_per_arm_row[q][a], tj[q][a]));
      }
      EXPECT_EQ(L->force_row[q][3], 0.0);
      EXPECT_EQ(L->torque_per_arm_row[q][3], 0.0);
      if (L->normal_force[q] > 0.0) {
        EXPECT_EQ(L->force_norm[q], norm);
      }
    }
  }
  EXPECT_GT(touching, 40u);
  EXPECT_GT(apart, 20u);
}
