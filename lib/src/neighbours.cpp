#include "sphtube/neighbours.hpp"

#include <algorithm>

#include "sphtube/boundary.hpp"

namespace sphtube {

void build_ghost_layer(std::span<const double> x, const BoundaryEnd& left, const BoundaryEnd& right, double xmin,
                       double xmax, double width, GhostLayer& out) {
  const std::size_t n = x.size();
  std::vector<Ghost> left_ghosts, right_ghosts;
  left.ghosts(x, TubeEnd{true, xmin, xmax - xmin}, width, left_ghosts);
  right.ghosts(x, TubeEnd{false, xmax, xmax - xmin}, width, right_ghosts);
  // Left ghosts were collected moving away from the end: reverse for x order.
  std::reverse(left_ghosts.begin(), left_ghosts.end());

  const std::size_t total = left_ghosts.size() + n + right_ghosts.size();
  resize_extended(out.x, total);
  out.ghost_sources.resize(left_ghosts.size() + right_ghosts.size());
  out.left_v_sign = left.ghost_v_sign();
  out.right_v_sign = right.ghost_v_sign();
  out.first_real = left_ghosts.size();
  out.n_real = n;
  std::size_t k = 0, g = 0;
  auto add_ghost = [&](const Ghost& ghost) {
    out.x[k++] = ghost.x;
    out.ghost_sources[g++] = ghost.source;
  };
  for (const Ghost& ghost : left_ghosts) add_ghost(ghost);
  std::copy(x.begin(), x.end(), out.x.begin() + static_cast<std::ptrdiff_t>(k));
  k += n;
  for (const Ghost& ghost : right_ghosts) add_ghost(ghost);
}

void build_ghost_layer(std::span<const double> x, Boundary left, Boundary right, double xmin, double xmax,
                       double width, GhostLayer& out) {
  build_ghost_layer(x, boundary_end(left), boundary_end(right), xmin, xmax, width, out);
}

}  // namespace sphtube
