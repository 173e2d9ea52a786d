// The step's vectorised blocks (lib/src/scheme/step_blocks.hpp) against
// the scalar updates they stand for: the same bits for every particle, on
// values spread over many orders of magnitude (so that each rounding
// shows), and checks that count every kind of bad particle in every lane.
// Every version the processor runs (step_block_versions(): the baseline
// one, and on x86-64-v3 the AVX2 one) is checked.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "scheme/leapfrog.hpp"
#include "scheme/step_blocks.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/terms/h_change.hpp"

using namespace sphtube;

namespace {

constexpr std::size_t kB = kStepBlock;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One block of arrays, with one element in front (order_block reads x[-1]).
struct Arrays {
  std::array<double, kB + 1> storage{};
  double* data() noexcept { return storage.data() + 1; }
  double& operator[](std::size_t b) noexcept { return storage[b + 1]; }
};

// Bitwise equality, which tells -0.0 from 0.0. Where doubles are
// evaluated in wider registers (x87, FLT_EVAL_METHOD 2: i386), GCC 12's C++
// rounds them to double where it pleases, so the block and the scalar
// code agree only to a rounding or two there.
bool same_bits(double a, double b) {
#if FLT_EVAL_METHOD == 0
  return std::memcmp(&a, &b, sizeof a) == 0;
#else
  return a == b || std::abs(a - b) <= 4.0 * DBL_EPSILON * std::max(std::abs(a), std::abs(b));
#endif
}

// Runs check(version) for each version, naming it in failures.
template <class Check>
void for_each_version(Check check) {
  const auto versions = step_block_versions();
  REQUIRE_FALSE(versions.empty());
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  if (versions.size() == 1) WARN("this processor is not x86-64-v3: only the baseline version is checked");
#endif
  for (const StepBlockVersion& version : versions) {
    INFO("version " << version.name);
    check(version);
  }
}

struct Random {
  std::mt19937_64 engine{20261222};
  // Positive, over twelve orders of magnitude.
  double positive() { return std::exp(std::uniform_real_distribution<double>(-14.0, 14.0)(engine)); }
  double any() { return (engine() % 2 == 0 ? 1.0 : -1.0) * positive(); }
  double step() { return std::exp(std::uniform_real_distribution<double>(-12.0, 0.0)(engine)); }
};

}  // namespace

TEST_CASE("the kick and drift blocks give the scalar bits", "[unit][step-blocks]") {
  for_each_version([](const StepBlockVersion& version) {
    Random rnd;
    for (int trial = 0; trial < 500; ++trial) {
      Arrays x, v, u, h, dv_dt, du_dt, dh_dt, x_out, v_out, u_out, h_out;
      for (std::size_t b = 0; b < kB; ++b) {
        x[b] = rnd.any();
        v[b] = rnd.any();
        u[b] = rnd.positive();
        h[b] = rnd.positive();
        dv_dt[b] = rnd.any();
        du_dt[b] = rnd.any();
        // Some steps that the clamp to kMaxHChange stops, some it does not.
        dh_dt[b] = rnd.any() * (trial % 3 == 0 ? 1e6 : 1.0);
      }
      const double dt = rnd.step();
      const bool adaptive = trial % 2 == 0;
      // The largest h folds into what the caller's pass has so far.
      // (trial % 5 == 1: above every h, adaptive or not)
      const double h_before = trial % 5 == 1 ? 1e30 : rnd.positive();
      double h_max = h_before;
      const DriftBlock block{x.data(),     v.data(),     u.data(),     h.data(),
                             dv_dt.data(), du_dt.data(), adaptive ? dh_dt.data() : nullptr,
                             x_out.data(), v_out.data(), u_out.data(), h_out.data()};
      const double bad = version.kick_drift(block, dt, h_max);
      double h_expected = h_before, bad_expected = 0.0;
      for (std::size_t b = 0; b < kB; ++b) {
        INFO("trial " << trial << ", lane " << b);
        const double v_half = Leapfrog::kicked(v[b], dv_dt[b], dt);
        CHECK(same_bits(v_out[b], v_half));
        CHECK(same_bits(u_out[b], Leapfrog::kicked(u[b], du_dt[b], dt)));
        CHECK(same_bits(x_out[b], Leapfrog::drifted(x[b], v_half, dt)));
        CHECK(same_bits(h_out[b], adaptive ? predicted_h(h[b], dt, dh_dt[b]) : h[b]));
        h_expected = std::max(h_expected, h_out[b]);
        if (!std::isfinite(x_out[b])) bad_expected += 1.0;
        if (b > 0 && !(x_out[b] >= x_out[b - 1])) bad_expected += 1.0;
      }
      CHECK(same_bits(h_max, h_expected));
      // Random positions are out of order about every other lane.
      CHECK(bad == bad_expected);
    }
  });
}

TEST_CASE("the kick and drift block checks the order of its own new positions", "[unit][step-blocks]") {
  for_each_version([](const StepBlockVersion& version) {
    Arrays x, v, u, h, dv_dt, du_dt, x_out, v_out, u_out, h_out;
    auto drift = [&] {
      double h_max = 0.0;
      return version.kick_drift({x.data(), v.data(), u.data(), h.data(), dv_dt.data(), du_dt.data(), nullptr,
                                 x_out.data(), v_out.data(), u_out.data(), h_out.data()},
                                1e-3, h_max);
    };
    for (std::size_t b = 0; b < kB; ++b) {
      x[b] = 0.1 * static_cast<double>(b);
      u[b] = h[b] = 1.0;
    }
    x[0] = 5.0;               // above x[1]: lane 1 is out of order
    x_out.storage[0] = 9.0;  // x_out[-1], never read: the block's first is checked against nothing before it
    CHECK(drift() == 1.0);
    x[0] = 0.0;
    x[7] = x[6];  // equal neighbours are in order
    CHECK(drift() == 0.0);
    x[20] = 1.0;  // below x[19] = 1.9
    CHECK(drift() == 1.0);
    x[20] = 2.0;
    v[31] = kInf;  // x_out[31] = inf: in order, not finite
    CHECK(drift() == 1.0);
    v[31] = kNaN;  // not finite, and not >= x_out[30]
    CHECK(drift() == 2.0);
    v[31] = 0.0;
    x[9] = -kInf;  // not finite, and below x[8]; x[10] is above it
    CHECK(drift() == 2.0);
  });
}

TEST_CASE("the kick and drift block's largest h passes over a NaN h as max_h does", "[unit][step-blocks]") {
  for_each_version([](const StepBlockVersion& version) {
    Arrays x, v, u, h, dv_dt, du_dt, x_out, v_out, u_out, h_out;
    for (std::size_t b = 0; b < kB; ++b) {
      x[b] = static_cast<double>(b);
      u[b] = 1.0;
      h[b] = 1.0 + 0.01 * static_cast<double>(b % 7);
    }
    h[3] = kNaN;
    h[20] = 2.5;
    const DriftBlock block{x.data(),     v.data(),     u.data(),     h.data(),     dv_dt.data(), du_dt.data(),
                           nullptr,      x_out.data(), v_out.data(), u_out.data(), h_out.data()};
    double h_max = 0.5;
    version.kick_drift(block, 1e-3, h_max);
    CHECK(h_max == 2.5);
    h[31] = kNaN;  // the last lane too
    h_max = 0.5;
    version.kick_drift(block, 1e-3, h_max);
    CHECK(h_max == 2.5);
  });
}

TEST_CASE("the predictor block gives the scalar bits and counts bad particles", "[unit][step-blocks]") {
  for_each_version([](const StepBlockVersion& version) {
    Random rnd;
    const IdealGas eos{5.0 / 3.0};
    for (int trial = 0; trial < 500; ++trial) {
      Arrays v, u, h, rho, omega, dv_dt, du_dt, v_out, u_out, p_out, cs_out, h_out, inv_h_out, rho_out, omega_out;
      for (std::size_t b = 0; b < kB; ++b) {
        v[b] = rnd.any();
        u[b] = rnd.positive();
        h[b] = rnd.positive();
        rho[b] = rnd.positive();
        omega[b] = rnd.positive();
        dv_dt[b] = rnd.any();
        // Small enough that the predicted u stays positive.
        du_dt[b] = 0.5 * u[b] * (rnd.engine() % 2 == 0 ? 1.0 : -1.0);
      }
      const double dt = std::min(1.0, rnd.step() * 100.0);
      const PredictBlock block{v.data(),      u.data(),     h.data(),         rho.data(),     omega.data(),
                               dv_dt.data(),  du_dt.data(), v_out.data(),     u_out.data(),   p_out.data(),
                               cs_out.data(), h_out.data(), inv_h_out.data(), rho_out.data(), omega_out.data()};
      CHECK(version.predict(block, dt, eos.gamma) == 0.0);
      for (std::size_t b = 0; b < kB; ++b) {
        INFO("trial " << trial << ", lane " << b);
        const double u_b = Leapfrog::predicted(u[b], du_dt[b], dt);
        const double p = eos.pressure(rho[b], u_b);
        CHECK(same_bits(u_out[b], u_b));
        CHECK(same_bits(p_out[b], p));
        CHECK(same_bits(cs_out[b], eos.sound_speed(rho[b], p)));
        CHECK(same_bits(v_out[b], Leapfrog::predicted(v[b], dv_dt[b], dt)));
        CHECK(same_bits(h_out[b], h[b]));
        CHECK(same_bits(inv_h_out[b], 1.0 / h[b]));
        CHECK(same_bits(rho_out[b], rho[b]));
        CHECK(same_bits(omega_out[b], omega[b]));
      }
      // One bad particle, of each kind, in a lane that moves with the trial.
      const std::size_t lane = static_cast<std::size_t>(trial) % kB;
      const double u_lane = u[lane], rho_lane = rho[lane];
      u[lane] = -u_lane;
      CHECK(version.predict(block, dt, eos.gamma) > 0.0);
      u[lane] = u_lane;
      for (const double bad_rho : {0.0, -rho_lane, kInf, kNaN}) {
        rho[lane] = bad_rho;
        INFO("rho = " << bad_rho << " in lane " << lane);
        CHECK(version.predict(block, dt, eos.gamma) > 0.0);
      }
      rho[lane] = rho_lane;
      CHECK(version.predict(block, dt, eos.gamma) == 0.0);
    }
  });
}

TEST_CASE("the second kick block gives the scalar bits and counts bad particles", "[unit][step-blocks]") {
  for_each_version([](const StepBlockVersion& version) {
    Random rnd;
    for (int trial = 0; trial < 500; ++trial) {
      Arrays v, u, dv_dt, du_dt, x, rho, v_kicked, u_kicked;
      for (std::size_t b = 0; b < kB; ++b) {
        v[b] = rnd.any();
        u[b] = rnd.positive();
        dv_dt[b] = rnd.any();
        du_dt[b] = 0.5 * u[b] * (rnd.engine() % 2 == 0 ? 1.0 : -1.0);
        x[b] = rnd.any();
        rho[b] = rnd.positive();
      }
      const double dt = std::min(1.0, rnd.step() * 100.0);
      const bool walls = trial % 2 == 0;
      const double lowest = walls ? -1e7 : -kInf, highest = walls ? 1e7 : kInf;
      auto kick = [&](Arrays v_in, Arrays u_in) {
        v_kicked = v_in;
        u_kicked = u_in;
        return version.kick(
            {v_kicked.data(), u_kicked.data(), dv_dt.data(), du_dt.data(), x.data(), rho.data(), lowest, highest}, dt);
      };
      CHECK(kick(v, u) == 0.0);
      for (std::size_t b = 0; b < kB; ++b) {
        INFO("trial " << trial << ", lane " << b);
        CHECK(same_bits(v_kicked[b], Leapfrog::kicked(v[b], dv_dt[b], dt)));
        CHECK(same_bits(u_kicked[b], Leapfrog::kicked(u[b], du_dt[b], dt)));
      }
      const std::size_t lane = static_cast<std::size_t>(trial / 2) % kB;  // walls or none in every lane
      auto counts_bad = [&](Arrays& field, double value) {
        const double kept = field[lane];
        field[lane] = value;
        INFO("trial " << trial << ", lane " << lane << ", value " << value);
        CHECK(kick(v, u) > 0.0);
        field[lane] = kept;
      };
      counts_bad(x, kNaN);
      counts_bad(x, kInf);
      counts_bad(v, kNaN);
      counts_bad(v, -kInf);
      counts_bad(u, -4.0 * u[lane]);  // negative after the kick
      counts_bad(rho, 0.0);
      counts_bad(rho, kNaN);
      counts_bad(rho, kInf);
      if (walls) {
        counts_bad(x, -2e7);
        counts_bad(x, 2e7);
      }
      CHECK(kick(v, u) == 0.0);
    }
  });
}

TEST_CASE("the order block counts unsorted and non-finite positions", "[unit][step-blocks]") {
  for_each_version([](const StepBlockVersion& version) {
    Random rnd;
    for (int trial = 0; trial < 200; ++trial) {
      Arrays x;
      x.storage[0] = -1e6;
      for (std::size_t b = 0; b < kB; ++b) x[b] = x.storage[b] + rnd.positive() * (trial % 4 == 0 ? 0.0 : 1.0);
      CHECK(version.order(x.data()) == 0.0);  // sorted, equal neighbours allowed
      const std::size_t lane = static_cast<std::size_t>(trial) % kB;
      const double kept = x[lane];
      for (const double bad : {kNaN, kInf, std::nextafter(x.storage[lane], -kInf)}) {
        x[lane] = bad;
        INFO("trial " << trial << ", lane " << lane << ", x = " << bad);
        CHECK(version.order(x.data()) > 0.0);
      }
      x[lane] = kept;
      // x[-1] is read: above x[0], the block is out of order.
      x.storage[0] = std::nextafter(x[0], kInf);
      CHECK(version.order(x.data()) > 0.0);
    }
  });
}
