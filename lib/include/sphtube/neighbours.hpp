// Neighbour finding on x-sorted particles, apart from the physics: O(N)
// per sweep for a bounded number of neighbours, no N x N array (docs/CODING.md, State and physics).
// The O(N^2) search exists only as the test oracle.
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "sphtube/scene.hpp"

namespace sphtube {

// Calls pair(i, j), i < j, exactly once for every pair of sorted positions
// with x_j - x_i < max(reach_i, reach_j), reach_k = support h_k (the
// kernel's support in units of h times each particle's h, which saves the
// scheme an array of reaches). Particle i scans right for j within its own
// reach, and left for j within its reach but beyond j's (the pairs j did
// not find).
// The pairs that particles [begin, end) find: calls for disjoint ranges
// cover disjoint sets of pairs, so threads can take one range each.
template <class PairFn>
void for_each_pair(std::span<const double> x, std::span<const double> h, double support, std::size_t begin,
                   std::size_t end, PairFn&& pair) {
  const std::size_t n = x.size();
  for (std::size_t i = begin; i < end; ++i) {
    const double reach_i = support * h[i];
    for (std::size_t j = i + 1; j < n && x[j] - x[i] < reach_i; ++j) pair(i, j);
    for (std::size_t j = i; j-- > 0;) {
      const double r = x[i] - x[j];
      if (r >= reach_i) break;
      if (r >= support * h[j]) pair(j, i);
    }
  }
}

template <class PairFn>
void for_each_pair(std::span<const double> x, std::span<const double> h, double support, PairFn&& pair) {
  for_each_pair(x, h, support, 0, x.size(), std::forward<PairFn>(pair));
}

// Calls neighbour(j, r) for every j != k with r = |x_j - x_k| < radius.
template <class NeighbourFn>
void for_each_neighbour(std::span<const double> x, std::size_t k, double radius, NeighbourFn&& neighbour) {
  for (std::size_t j = k + 1; j < x.size(); ++j) {
    const double r = x[j] - x[k];
    if (r >= radius) break;
    neighbour(j, r);
  }
  for (std::size_t j = k; j-- > 0;) {
    const double r = x[k] - x[j];
    if (r >= radius) break;
    neighbour(j, r);
  }
}

// Resizes an array of the extended particles to n. The ghost count moves by
// a few from step to step, and std::vector's own growth would then double
// the capacity of every such array (it did: 160 B per particle for the
// fluid's ten arrays, issue 10); a reallocation here leaves a slack of
// 1/256 instead. A reallocation does not keep the old values; the return
// says whether the first min(old size, n) were kept, so that a caller that
// keeps a part between steps (the fluid's real masses) knows when to
// write it again without knowing how the array grows.
template <class T>
bool resize_extended(std::vector<T>& a, std::size_t n) {
  const bool kept = a.capacity() >= n;
  if (!kept) {
    a.clear();
    a.reserve(n + n / 256 + 64);
  }
  a.resize(n);
  return kept;
}

// Ghost particles for walls (mirror images, velocity reversed) and periodic
// ends (images across the domain), and the extended sorted position array:
// left ghosts, the n real particles, right ghosts.
// Only the ghosts store their source: a real particle's is its own index,
// and an end's ghosts share one velocity sign (8 + 8 B per particle less
// than arrays of both for every extended particle, issue 10).
struct GhostLayer {
  std::vector<double> x;                   // extended positions, sorted
  std::vector<std::size_t> ghost_sources;  // the real index behind each ghost: left ghosts, then right
  double left_v_sign = 1.0, right_v_sign = 1.0;  // -1 for a wall's mirror images, else +1
  std::size_t first_real = 0;
  std::size_t n_real = 0;
  bool is_ghost(std::size_t k) const noexcept { return k < first_real || k >= first_real + n_real; }
  // The real index behind extended particle k.
  std::size_t source(std::size_t k) const noexcept {
    if (k < first_real) return ghost_sources[k];
    if (k < first_real + n_real) return k - first_real;
    return ghost_sources[k - n_real];
  }
  // The sign of v_source that extended particle k carries.
  double v_sign(std::size_t k) const noexcept {
    return k < first_real ? left_v_sign : k < first_real + n_real ? 1.0 : right_v_sign;
  }
};

class BoundaryEnd;

// Ghosts of every particle within `width` of an end that has them (walls and
// periodic ends: boundary.hpp).
void build_ghost_layer(std::span<const double> x, const BoundaryEnd& left, const BoundaryEnd& right, double xmin,
                       double xmax, double width, GhostLayer& out);
void build_ghost_layer(std::span<const double> x, Boundary left, Boundary right, double xmin, double xmax,
                       double width, GhostLayer& out);

}  // namespace sphtube
