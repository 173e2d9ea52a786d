// Summation density and the smoothing length (Price 2012, JCP 231, 759,
// sect. 2.1, 2.4):
//   rho_i = sum_j m_j W(|x_ij|, h_i)
// with either a fixed h (the worksheet) or h_i = eta m_i / rho_i solved with
// the density by Newton-Raphson, and the grad-h term
//   Omega_i = 1 - (dh_i/drho_i) sum_j m_j dW_ij(h_i)/dh_i,  dh/drho = -h / rho.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <utility>

#include "sphtube/neighbours.hpp"
#include "sphtube/terms/term.hpp"

namespace sphtube {

// sum_j w_j W(|x_kj|, h) and sum_j w_j dW/dh over the extended arrays, self
// term included, for the weights w_j = weight(j) of each weight function
// given (one scan of the neighbours for all): the masses for the density,
// 1 for the number density, m_j u_j for the pressure-energy sum
// (pressure_energy_force.hpp). With W = sigma/h f(q) and
// dW/dh = -sigma/h^2 (f + q f'), the sums are taken over f and f + q f' and
// scaled once.
template <class Kernel, class... Weights>
[[gnu::always_inline]] inline std::array<std::pair<double, double>, sizeof...(Weights)> kernel_sums(
    const Fluid& f, std::size_t k, double h, Weights... weights) {
  constexpr std::size_t kCount = sizeof...(Weights);
  const double inv_h = 1.0 / h;
  std::array<double, kCount> sum_f{weights(k) * Kernel::f(0.0)...};
  std::array<double, kCount> sum_g = sum_f;  // f(0) + 0 f'(0)
  for_each_neighbour(std::span<const double>(f.layer.x), k, Kernel::kSupport * h, [&](std::size_t j, double r) {
    const double q = r * inv_h;
    const double w = Kernel::f(q);
    const double g = w + q * Kernel::df(q);
    std::size_t c = 0;
    ((sum_f[c] += weights(j) * w, sum_g[c] += weights(j) * g, ++c), ...);
  });
  const double scale = Kernel::kSigma * inv_h;
  std::array<std::pair<double, double>, kCount> out;
  for (std::size_t c = 0; c < kCount; ++c) out[c] = {scale * sum_f[c], -scale * inv_h * sum_g[c]};
  return out;
}

template <class Kernel, class Weight>
[[gnu::always_inline]] inline std::pair<double, double> kernel_sum(const Fluid& f, std::size_t k, double h,
                                                                  Weight weight) {
  return kernel_sums<Kernel>(f, k, h, weight)[0];
}

// rho and drho/dh: the sum with the masses.
template <class Kernel>
std::pair<double, double> density_sum(const Fluid& f, std::size_t k, double h) {
  return kernel_sum<Kernel>(f, k, h, [&f](std::size_t j) { return f.m[j]; });
}

// A Newton step changes h by at most this factor, which keeps it positive and
// inside the ghost layer (force_pass.hpp widens the layer by it).
inline constexpr double kMaxHChange = 1.5;

// What a density solve gives one particle.
struct DensityResult {
  double h, rho, omega;
  bool ok;  // false: h did not converge, or Omega <= 0 (which would flip the pressure force)
};

template <class Kernel>
struct FixedSmoothing {
  static constexpr bool kAdaptive = false;
  [[gnu::flatten]] DensityResult solve(const Fluid& f, std::size_t k, double h, double) const {
    return {h, density_sum<Kernel>(f, k, h).first, 1.0, true};
  }
};

// kByNumber false: h = eta m / rho, from the mass density (Price 2012,
// sect. 2.4). true: h = eta / n, from the number density
// n = sum_j W(|x_kj|, h) (Hopkins 2013, MNRAS 428, 2840, sect. 2), the same
// for equal masses, and the same h on both sides of a contact of equally
// spaced particles of unequal masses (pressure_energy_force.hpp). Omega is
// then n's grad-h term, 1 + (h / n) dn/dh, and rho the mass density at
// that h. A template parameter, so that the mass-density solve of every
// other scheme carries no trace of it.
template <class Kernel, bool kByNumber = false>
struct AdaptiveSmoothing {
  static constexpr bool kAdaptive = true;
  // From the predicted h nearly every particle needs one sum (1.02 per
  // particle-step on Sod, n = 1800); a shock takes two or three.
  static constexpr int kMaxNewtonIterations = 60;
  double eta;
  double linear_tolerance;  // sqrt of the scene's h tolerance: see below

  [[gnu::flatten]] DensityResult solve(const Fluid& f, std::size_t k, double h, double m) const {
    auto mass = [&f](std::size_t j) { return f.m[j]; };
    for (int it = 0; it < kMaxNewtonIterations; ++it) {
      // By number: the number density's sums and, in the same scan, the
      // mass density's at the same h.
      const auto sums = [&] {
        if constexpr (kByNumber)
          return kernel_sums<Kernel>(f, k, h, [](std::size_t) { return 1.0; }, mass);
        else
          return kernel_sums<Kernel>(f, k, h, mass);
      }();
      const auto [y_sum, dy_dh] = sums[0];
      const double h_new = newton_step(h, kByNumber ? 1.0 : m, y_sum, dy_dh);
      const double dh = h_new - h;
      // Newton's error after the step is of order (dh / h)^2: once that is
      // below the tolerance, take h_new with rho_sum(h_new) to first order,
      // rho_sum + drho/dh dh, instead of summing again.
      if (std::abs(dh) < linear_tolerance * h) {
        // Omega = 1 - (dh/drho) sum m dW/dh with dh/drho = -h / rho
        // (n, sum dW/dh and dh/dn = -h / n by number)
        const double y = y_sum + dy_dh * dh;
        const double omega = 1.0 + h_new / y * dy_dh;
        if constexpr (kByNumber) {
          // the mass density at the same h, to the same first order
          const auto [mass_sum, dmass_dh] = sums[1];
          return {h_new, mass_sum + dmass_dh * dh, omega, omega > 0.0};
        } else {
          return {h_new, y, omega, omega > 0.0};
        }
      }
      h = h_new;
    }
    return {h, 0.0, 0.0, false};
  }

  // The Newton step of y_sum(h) = eta w / h, w the particle's own weight
  // (its mass, or 1 by number): F(h) = y_sum - eta w / h,
  // F'(h) = sum_j w_j dW/dh + eta w / h^2.
  double newton_step(double h, double w, double y_sum, double dy_dh) const noexcept {
    const double y_h = eta * w / h;
    const double residual = y_sum - y_h;
    const double slope = dy_dh + y_h / h;
    // residual < 0: h too small (the self term alone is below eta w / h);
    // > 0: too large. Where the residual is not increasing, Newton's step
    // points nowhere useful: step the factor the sign asks for.
    const double h_new = slope > 0.0 ? h - residual / slope : (residual > 0.0 ? h / kMaxHChange : h * kMaxHChange);
    return std::clamp(h_new, h / kMaxHChange, h * kMaxHChange);
  }

  // The start of the next solve, h + dt dh/dt, kept within a Newton step.
  static double predict(double h, double dt, double dh_dt) noexcept {
    return std::clamp(h + dt * dh_dt, h / kMaxHChange, h * kMaxHChange);
  }
};

}  // namespace sphtube
