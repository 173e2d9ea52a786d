// SphScheme's longer member functions (sph_scheme.hpp).
#pragma once

namespace sphtube {

template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::wrap_and_sort(std::optional<FirstBad> checked) {
  const std::size_t n = s_.size();
  if (!checked) {
    left_.wrap(s_.x, tube_end(scene_, true));
    right_.wrap(s_.x, tube_end(scene_, false));
    // Blocks whose checks all pass (step_blocks.hpp) are done; the first
    // block, whose check reads no x[-1], and a failing one go one by one.
    checked = threads_.parallel_reduce(
        0, (n + kStepBlock - 1) / kStepBlock, FirstBad{},
        [&](std::size_t block, FirstBad& bad) __attribute__((always_inline)) {
          const std::size_t i0 = block * kStepBlock, i1 = std::min(n, i0 + kStepBlock);
          if (i0 > 0 && i1 - i0 == kStepBlock && order_block(&s_.x[i0]) == 0.0) return;
          bad.scan(s_.x, i0, i1, std::max<std::size_t>(i0, 1));
        },
        [](FirstBad a, FirstBad b) { return a.merged(b); });
  }
  const auto [not_finite, unsorted] = *checked;
  // A NaN position would break the sort's ordering: stop here instead.
  if (not_finite != kNoParticle) fail("position is not finite", not_finite);
  if (unsorted == kNoParticle) return;
  // Particles overtook each other (or wrapped): restore x order with a
  // stable sort of every per-particle array. Rare, so not worth more.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) { return s_.x[a] < s_.x[b]; });
  const auto [first, last] = moving_range();
  for (std::size_t i = 0; i < n; ++i)
    if ((i < first || i >= last) && order[i] != i) fail("a particle crossed into a frozen end", order[i]);
  permute(order);
}

template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::permute(const std::vector<std::size_t>& order) {
  // A copy in the new order; its source may be the vector it is assigned to.
  auto sorted = [&order](const std::vector<double>& field) {
    std::vector<double> out(field.size());
    for (std::size_t i = 0; i < field.size(); ++i) out[i] = field[order[i]];
    return out;
  };
  auto sort_field = [&](std::vector<double>& field) { field = sorted(field); };
  // m has one buffer (prepare()): last_good() takes the old order's from here.
  if (previous_.m.empty()) previous_.m = s_.m;
  fluid_masses_at_ = kNoParticle;  // build_fluid copies the new order's
  for (auto* field : {&s_.x, &s_.v, &s_.m, &s_.h, &s_.rho, &s_.u, &s_.p, &s_.cs, &s_.omega, &s_.alpha})
    sort_field(*field);
  // The predictor's rates in the new order, leaving the previous buffer's
  // as they were for last_good(); the pass rewrites rates_ whole.
  const Rates& unsorted = *predictor_rates_;
  sorted_rates_.dv_dt = sorted(unsorted.dv_dt);
  sorted_rates_.du_dt = sorted(unsorted.du_dt);
  sorted_rates_.dh_dt = sorted(unsorted.dh_dt);
  predictor_rates_ = &sorted_rates_;
  pass_->for_each_array(sort_field);
  if (switch_) switch_->for_each_array(sort_field);
}

// The fluid for the current positions: ghosts within `width` of each wall or
// periodic end, and the masses.
template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::build_fluid(double width) {
  Fluid& f = fluid_;
  build_ghost_layer(s_.x, left_, right_, scene_.xmin, scene_.xmax, width, f.layer);
  const std::size_t total = f.size();
  if (!resize_extended(f.m, total)) fluid_masses_at_ = kNoParticle;
  for (auto* field : {&f.v, &f.h, &f.inv_h, &f.rho, &f.u, &f.p, &f.cs, &f.omega}) resize_extended(*field, total);
  if (pass_->smoothed_pressure())
    resize_extended(f.p_grad_h, total);
  else
    f.p_grad_h.clear();
  const std::size_t first_real = f.layer.first_real, end_real = f.real(s_.size());
  // The real masses change only when a sort reorders them (permute), the
  // left ghosts' count shifts them or the array grows, so most steps copy
  // none.
  if (first_real != fluid_masses_at_) {
    std::copy(s_.m.begin(), s_.m.end(), f.m.begin() + first_real);
    fluid_masses_at_ = first_real;
  }
  for (std::size_t k = 0; k < first_real; ++k) f.m[k] = s_.m[f.layer.source(k)];
  for (std::size_t k = end_real; k < total; ++k) f.m[k] = s_.m[f.layer.source(k)];
}

// Density (and h) of every moving particle by summation over the fluid.
// Returns the largest h. The first sums, at the predicted h, block by
// block and banded (summation_density.hpp); from them gas at rest keeps
// its h with no other sum, a shock's particles take one or two more.
template <class Kernel, class Smoothing>
double SphScheme<Kernel, Smoothing>::compute_density() {
  const auto [first, last] = moving_range();
  struct Result {
    double h_max = 0.0;
    std::size_t failed = kNoParticle;  // the first particle whose h did not converge
  };
  constexpr std::size_t kB = kDensityBlock;
  const std::size_t blocks = (last - first + kB - 1) / kB;
  const Result result = threads_.parallel_reduce(
      0, blocks, Result{},
      [&](std::size_t block, Result& r) __attribute__((always_inline)) {
        const std::size_t i0 = first + block * kB, i1 = std::min(last, i0 + kB);
        typename Smoothing::BlockSums sums;
        BlockSteps steps;
        const bool banded = i1 - i0 == kB && Smoothing::Base::block_sums(fluid_, fluid_.real(i0), &s_.h[i0], sums);
        // the first steps written straight into the state; the ones not
        // final solved on from their start, and a block whose every first
        // step was final (most of them) has nothing to solve on
        bool all_final = false;
        if (banded) all_final = smoothing_.first_steps(sums, &s_.h[i0], &s_.rho[i0], &s_.omega[i0], &s_.m[i0], steps);
        if (!all_final)
          for (std::size_t i = i0; i < i1; ++i) {
            const std::size_t k = fluid_.real(i), b = i - i0;
            if (banded && steps.done[b] != 0.0) continue;
            const DensityResult d = banded ? smoothing_.solve(fluid_, k, steps.h_start[b], s_.m[i], sums.at(b))
                                           : smoothing_.solve(fluid_, k, s_.h[i], s_.m[i]);
            if (!d.ok) {
              r.failed = std::min(r.failed, i);  // the run fails: h_max below does not matter
              continue;
            }
            s_.h[i] = d.h;
            s_.rho[i] = d.rho;
            s_.omega[i] = d.omega;
          }
        fold_max(i0, i1, r.h_max, [&](std::size_t i) { return s_.h[i]; });  // as std::max folds, in lanes
      },
      [](Result a, Result b) { return Result{std::max(a.h_max, b.h_max), std::min(a.failed, b.failed)}; });
  if (result.failed != kNoParticle)
    fail("the smoothing length did not converge to a positive grad-h term Omega", result.failed);
  return result.h_max;
}

// Density first, in a ghost layer wide enough for the largest h that
// results. Returns the largest h.
template <class Kernel, class Smoothing>
double SphScheme<Kernel, Smoothing>::solve_density_in_layer(double h_max_start) {
  double width = Kernel::kSupport * h_max_start * kGhostMargin;
  build_fluid(width);
  double h_max = compute_density();
  // Each Newton step changes h by at most kMaxHChange, but several can add
  // up: widen the layer until the supports fit inside it.
  for (int rebuild = 0; Kernel::kSupport * h_max >= width; ++rebuild) {
    if (rebuild == kMaxGhostRebuilds) fail("the smoothing length outgrew the ghost layer", 0);
    width = Kernel::kSupport * h_max * kGhostMargin;
    build_fluid(width);
    h_max = compute_density();
  }
  return h_max;
}

// Every extended particle's fluid values: the real particles at the
// predicted v and u, then the ghosts from their sources; then the terms'
// inputs.
template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::fill_fluid() {
  const auto [first, last] = moving_range();
  Fluid& f = fluid_;
  const Rates& rates = *predictor_rates_;  // the step's first rates
  auto predicted_u = [&](std::size_t i) {
    const bool moving = i >= first && i < last;
    return moving ? Leapfrog::predicted(s_.u[i], rates.du_dt[i], predict_dt_) : s_.u[i];
  };
  auto copy_smoothing = [&](std::size_t k, std::size_t i) {
    f.h[k] = s_.h[i];
    f.inv_h[k] = 1.0 / s_.h[i];
    f.rho[k] = s_.rho[i];
    f.omega[k] = s_.omega[i];
  };
  auto one = [&](std::size_t i, std::size_t& first_bad) __attribute__((always_inline)) {
    const bool moving = i >= first && i < last;
    const double u = predicted_u(i);
    if (!(u >= 0.0) || !(s_.rho[i] > 0.0) || !std::isfinite(s_.rho[i])) {
      first_bad = std::min(first_bad, i);
      return;
    }
    const std::size_t k = f.real(i);
    f.u[k] = u;
    // Also for a force that reads the smoothed pressure, which
    // overwrites them (smooth_pressure): skipping them behind a test
    // cost 14 instructions per particle-step more on the default
    // scheme and 7 more on pressure-energy (valgrind, Sod n = 1800,
    // 2026-12-21), GCC 12 compiling the loop worse.
    f.p[k] = eos_.pressure(s_.rho[i], u);
    f.cs[k] = eos_.sound_speed(s_.rho[i], f.p[k]);
    f.v[k] = moving ? Leapfrog::predicted(s_.v[i], rates.dv_dt[i], predict_dt_) : s_.v[i];
    copy_smoothing(k, i);
  };
  // Blocks of moving particles vectorised (step_blocks.hpp); the rest, and
  // a block with a bad particle (to name the first), one by one.
  const std::size_t n = s_.size();
  const std::size_t bad = threads_.parallel_reduce(
      0, (n + kStepBlock - 1) / kStepBlock, kNoParticle,
      [&](std::size_t block, std::size_t& first_bad) __attribute__((always_inline)) {
        const std::size_t i0 = block * kStepBlock, i1 = std::min(n, i0 + kStepBlock), k0 = f.real(i0);
        if (i1 - i0 == kStepBlock && i0 >= first && i1 <= last &&
            predict_block({.v = &s_.v[i0],
                           .u = &s_.u[i0],
                           .h = &s_.h[i0],
                           .rho = &s_.rho[i0],
                           .omega = &s_.omega[i0],
                           .dv_dt = &rates.dv_dt[i0],
                           .du_dt = &rates.du_dt[i0],
                           .v_out = &f.v[k0],
                           .u_out = &f.u[k0],
                           .p_out = &f.p[k0],
                           .cs_out = &f.cs[k0],
                           .h_out = &f.h[k0],
                           .inv_h_out = &f.inv_h[k0],
                           .rho_out = &f.rho[k0],
                           .omega_out = &f.omega[k0]},
                          predict_dt_, eos_.gamma) == 0.0)
          return;
        for (std::size_t i = i0; i < i1; ++i) one(i, first_bad);
      },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
  if (bad != kNoParticle) {
    const double u = predicted_u(bad);
    if (!(u >= 0.0)) fail("negative internal energy u = " + format_double(u), bad);
    fail("density " + format_double(s_.rho[bad]), bad);
  }
  auto ghost = [&](std::size_t k) {
    const std::size_t i = f.layer.source(k);
    const std::size_t ki = f.real(i);
    copy_smoothing(k, i);
    f.u[k] = f.u[ki];
    f.p[k] = f.p[ki];
    f.cs[k] = f.cs[ki];
    f.v[k] = f.layer.v_sign(k) * f.v[ki];
  };
  for (std::size_t k = 0; k < f.layer.first_real; ++k) ghost(k);
  for (std::size_t k = f.real(s_.size()); k < f.size(); ++k) ghost(k);
  if (pass_->smoothed_pressure()) smooth_pressure(f, s_.size());
  pass_->prepare(s_, f);
}

// The smoothed pressure Pbar = (gamma-1) sum_j m_j u_j W_ij(h_i), its grad-h
// term G and the sound speed from it (pressure_energy_force.hpp), of the
// `count` real particles of f, whose h, rho, Omega and the
// u of every extended particle are set; then the ghosts' from their
// sources. With a fixed h, G = 0.
template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::smooth_pressure(Fluid& f, std::size_t count) const {
  const double gm1 = eos_.gamma - 1.0;
  const std::size_t first = f.layer.first_real;
  threads_.parallel_for(first, first + count, [&](std::size_t k) __attribute__((always_inline)) {
    const auto [sum, dsum_dh] =
        kernel_sum<Kernel>(f, k, f.h[k], [&f](std::size_t j) { return f.m[j] * f.u[j]; });
    f.p[k] = gm1 * sum;
    f.cs[k] = eos_.sound_speed(f.rho[k], f.p[k]);
    // G = h dPbar/dh / ((gamma-1) n Omega), with dPbar/dh = (gamma-1) dsum/dh
    // and the number density n = eta / h that the h solve meets
    if (!f.p_grad_h.empty())
      f.p_grad_h[k] = Smoothing::kAdaptive ? f.h[k] * f.h[k] * dsum_dh / (scene_.eta * f.omega[k]) : 0.0;
  });
  auto ghost = [&](std::size_t k) {
    const std::size_t ki = f.real(f.layer.source(k));
    f.p[k] = f.p[ki];
    f.cs[k] = f.cs[ki];
    if (!f.p_grad_h.empty()) f.p_grad_h[k] = f.p_grad_h[ki];
  };
  for (std::size_t k = 0; k < f.layer.first_real; ++k) ghost(k);
  for (std::size_t k = first + count; k < f.size(); ++k) ghost(k);
}

// p (the smoothed pressure) and cs of state s at its own u: in a ghost
// layer of its own, since s may be the previous buffer (last_good()),
// whose positions are not those of fluid_.
template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::smoothed_pressure_of(ParticleState& s) const {
  Fluid f(Kernel::kSupport);
  double h_max = 0.0;
  for (const double h : s.h) h_max = std::max(h_max, h);
  build_ghost_layer(s.x, left_, right_, scene_.xmin, scene_.xmax, Kernel::kSupport * h_max * kGhostMargin, f.layer);
  const std::size_t total = f.size();
  for (auto* field : {&f.m, &f.h, &f.rho, &f.u, &f.p, &f.cs, &f.omega}) field->resize(total);
  for (std::size_t k = 0; k < total; ++k) {
    const std::size_t i = f.layer.source(k);
    f.m[k] = s.m[i];
    f.h[k] = s.h[i];
    f.rho[k] = s.rho[i];
    f.u[k] = s.u[i];
    f.omega[k] = s.omega[i];
  }
  smooth_pressure(f, s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.p[i] = f.p[f.real(i)];
    s.cs[i] = f.cs[f.real(i)];
  }
}

// The force of the ends on the moving particles: minus the reactions their
// ghosts (where they react: walls) and frozen particles collected. Periodic
// images are the particles themselves, so exert none. Only the extended
// arrays' ends can hold such particles.
template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::collect_reaction() {
  const auto [first, last] = moving_range();
  const Fluid& f = fluid_;
  const std::size_t first_real = f.layer.first_real;
  boundary_force_ = 0.0;
  auto collect = [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const bool ghost = f.layer.is_ghost(k);
      const bool reacting_ghost = ghost && (k < first_real ? left_ : right_).ghosts_react();
      const bool frozen = !ghost && (k - first_real < first || k - first_real >= last);
      if (reacting_ghost || frozen) boundary_force_ -= f.m[k] * pass_->dv_dt(k);
    }
  };
  collect(0, first_real + first);
  collect(first_real + last, f.size());
}

template <class Kernel, class Smoothing>
void SphScheme<Kernel, Smoothing>::compute_forces(double h_max_start) {
  const double h_max = solve_density_in_layer(h_max_start);
  // A support reaching over half a periodic box would meet a particle and
  // its own image: the pair would count twice.
  if (left_.wraps() && 2.0 * Kernel::kSupport * h_max >= scene_.xmax - scene_.xmin)
    fail("the kernel support (" + format_double(Kernel::kSupport * h_max) + ") exceeds half the periodic box", 0);
  fill_fluid();
  TermContext ctx = context();
  dt_allowed_ = pass_->run(ctx);
  collect_reaction();
  // Cold gas at rest with no force limit allows any step: that is no
  // stability condition at all.
  if (!std::isfinite(dt_allowed_) || !(dt_allowed_ > 0.0))
    throw PhysicsError("step " + std::to_string(step_) + ", t = " + format_double(time_) +
                           ": no finite time step (sound speed and forces are all zero)",
                       step_, time_, -1);
}

}  // namespace sphtube
