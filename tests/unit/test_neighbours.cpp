// The O(N) neighbour search against the O(N^2) oracle.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "sphtube/neighbours.hpp"

using namespace sphtube;
using PairSet = std::set<std::pair<std::size_t, std::size_t>>;

namespace {

// Every pair i < j with |x_i - x_j| < max(reach_i, reach_j), by brute force.
PairSet oracle_pairs(const std::vector<double>& x, const std::vector<double>& reach) {
  PairSet pairs;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (std::abs(x[i] - x[j]) < std::max(reach[i], reach[j])) pairs.insert({i, j});
  return pairs;
}

// The search's reach is support * h: h = reach / support, exact for a power of 2.
PairSet fast_pairs(const std::vector<double>& x, const std::vector<double>& reach, double support,
                   std::size_t& calls) {
  std::vector<double> h(reach.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = reach[i] / support;
  PairSet pairs;
  calls = 0;
  for_each_pair(std::span<const double>(x), std::span<const double>(h), support, [&](std::size_t i, std::size_t j) {
    ++calls;
    pairs.insert({std::min(i, j), std::max(i, j)});
  });
  return pairs;
}

void check_against_oracle(std::vector<double> x, std::vector<double> reach) {
  // Sort positions, carrying the reaches along.
  std::vector<std::size_t> order(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return x[a] < x[b]; });
  std::vector<double> xs, rs;
  for (auto i : order) {
    xs.push_back(x[i]);
    rs.push_back(reach[i]);
  }
  const PairSet slow = oracle_pairs(xs, rs);
  for (const double support : {1.0, 2.0}) {
    std::size_t calls = 0;
    const PairSet fast = fast_pairs(xs, rs, support, calls);
    CHECK(fast == slow);
    CHECK(calls == fast.size());  // each pair exactly once
  }
}

}  // namespace

TEST_CASE("pair search matches the O(N^2) oracle on random sets", "[neighbours]") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> position(0.0, 1.0), reach(0.001, 0.05);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(400), r(400);
    for (auto& v : x) v = position(rng);
    for (auto& v : r) v = reach(rng);
    check_against_oracle(x, r);
  }
}

TEST_CASE("pair search matches the oracle on clustered sets with very different h", "[neighbours]") {
  std::mt19937_64 rng(777);
  std::normal_distribution<double> cluster_a(0.3, 0.002), cluster_b(0.7, 0.05);
  std::vector<double> x, r;
  for (int i = 0; i < 300; ++i) {
    x.push_back(cluster_a(rng));
    r.push_back(0.0005);
    x.push_back(cluster_b(rng));
    r.push_back(0.02);
  }
  // Coincident particles and a lone particle with a huge reach.
  x.push_back(0.3);
  r.push_back(0.0005);
  x.push_back(0.3);
  r.push_back(0.0005);
  x.push_back(0.5);
  r.push_back(0.3);
  check_against_oracle(x, r);
}

TEST_CASE("periodic ghosts give the minimum-image pairs", "[neighbours]") {
  std::mt19937_64 rng(4242);
  const double xmin = -0.5, xmax = 0.5, length = xmax - xmin;
  std::uniform_real_distribution<double> position(xmin, xmax), reach(0.005, 0.03);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> x(300), r(300);
    for (auto& v : x) v = position(rng);
    std::sort(x.begin(), x.end());
    for (auto& v : r) v = reach(rng);
    const double r_max = *std::max_element(r.begin(), r.end());
    GhostLayer layer;
    build_ghost_layer(x, Boundary::kPeriodic, Boundary::kPeriodic, xmin, xmax, r_max, layer);
    std::vector<double> ext_reach(layer.x.size());
    for (std::size_t k = 0; k < layer.x.size(); ++k) ext_reach[k] = r[layer.source(k)];
    REQUIRE(std::is_sorted(layer.x.begin(), layer.x.end()));
    // Pairs touching a real particle, mapped back to real indices.
    PairSet found;
    std::size_t cross = 0;
    for_each_pair(std::span<const double>(layer.x), std::span<const double>(ext_reach), 1.0, [&](std::size_t a, std::size_t b) {
      if (layer.is_ghost(a) && layer.is_ghost(b)) return;
      const auto i = layer.source(a), j = layer.source(b);
      if (layer.is_ghost(a) || layer.is_ghost(b)) ++cross;
      found.insert({std::min(i, j), std::max(i, j)});
    });
    PairSet expected;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j) {
        double d = std::abs(x[i] - x[j]);
        d = std::min(d, length - d);
        if (d < std::max(r[i], r[j])) expected.insert({i, j});
      }
    CHECK(found == expected);
    CHECK(cross > 0);  // the set does wrap
  }
}

TEST_CASE("wall ghosts mirror the particles next to each wall", "[neighbours]") {
  const std::vector<double> x = {0.05, 0.15, 0.25, 0.5, 0.75, 0.85, 0.95};
  GhostLayer layer;
  build_ghost_layer(x, Boundary::kWall, Boundary::kWall, 0.0, 1.0, 0.2, layer);
  REQUIRE(layer.first_real == 2);
  REQUIRE(layer.x.size() == x.size() + 4);
  CHECK(layer.x[0] == Approx(-0.15));
  CHECK(layer.x[1] == Approx(-0.05));
  CHECK(layer.source(0) == 1);
  CHECK(layer.v_sign(0) == -1.0);
  CHECK(layer.source(2) == 0);
  CHECK(layer.v_sign(2) == 1.0);
  CHECK(layer.x.back() == Approx(1.15));
  CHECK(layer.source(layer.x.size() - 1) == 5);
  CHECK(layer.v_sign(layer.x.size() - 1) == -1.0);
  GhostLayer frozen;
  build_ghost_layer(x, Boundary::kFrozen, Boundary::kFrozen, 0.0, 1.0, 0.2, frozen);
  CHECK(frozen.x.size() == x.size());
}

TEST_CASE("an extended array that grows by a few ghosts at a time stays near its size", "[neighbours]") {
  // std::vector's own resize doubles the capacity when it grows past it:
  // 2x the memory of every ghost-padded array (issue 10).
  const std::size_t n = 100000;
  std::vector<double> a;
  for (std::size_t k = 0; k <= 1000; k += 7) {
    resize_extended(a, n + k);
    REQUIRE(a.size() == n + k);
    CHECK(a.capacity() <= (n + k) + (n + k) / 256 + 64);
  }
}

TEST_CASE("an extended array says whether it kept its values", "[neighbours]") {
  // The scheme keeps the fluid's real masses between steps and writes them
  // again only when this says they were dropped (issue 10).
  std::vector<double> a;
  CHECK_FALSE(resize_extended(a, 1000));
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<double>(i);
  const std::size_t capacity = a.capacity();
  REQUIRE(capacity > 1000);
  CHECK(resize_extended(a, 990));     // shrinking keeps the first 990
  CHECK(resize_extended(a, capacity));  // so does growing inside the slack
  CHECK(a[989] == 989.0);
  CHECK_FALSE(resize_extended(a, capacity + 1));  // past it, nothing is kept
  CHECK(a.size() == capacity + 1);
}
