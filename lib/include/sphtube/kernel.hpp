// Smoothing kernels in their 1D forms, W(r, h) = sigma / h * f(q), q = r / h,
// zero for q >= support. Each kernel is a small type with static members, so
// the pair loop inlines it (docs/CODING.md, State and physics).
//
// M4 cubic, M5 quartic and M6 quintic B-splines (Schoenberg 1946; Monaghan
// 2005, Rep. Prog. Phys. 68, 1703, sect. 2.1; Price 2012, JCP 231, 759,
// sect. 2.1.6), with 1D normalisations 2/3, 1/24 and 1/120.
// Wendland C2, C4, C6 in 1D (Wendland 1995, Adv. Comput. Math. 4, 389;
// Dehnen & Aly 2012, MNRAS 425, 1068, table 1), s = r / H with H = 2h here:
//   C2: (1 - s)^3 (1 + 3 s),                     normalisation 5 / (4H)
//   C4: (1 - s)^5 (1 + 5 s + 8 s^2),              normalisation 3 / (2H)
//   C6: (1 - s)^7 (1 + 7 s + 19 s^2 + 21 s^3),    normalisation 55 / (32H)
// The normalisations are checked by the [unit] tests (integral of W is 1).
//
// Default eta: the kernel's standard deviation matched to M4's at eta = 1.2
// (sigma/h: M4 0.577, M5 0.645, M6 0.707, C2 0.617, C4 0.516, C6 0.453),
// times 1.12 for the Wendland kernels, which do not pair and are run with
// more neighbours (Dehnen & Aly 2012, sect. 4).
#pragma once

#include <string_view>
#include <utility>

namespace sphtube {

enum class KernelKind { kM4, kM5, kM6, kWendlandC2, kWendlandC4, kWendlandC6 };

namespace kernel_detail {
constexpr double pow3(double t) noexcept { return t * t * t; }
constexpr double pow4(double t) noexcept { return (t * t) * (t * t); }
constexpr double pow5(double t) noexcept { return pow4(t) * t; }
constexpr double pow6(double t) noexcept { return pow3(t) * pow3(t); }
constexpr double pow7(double t) noexcept { return pow6(t) * t; }
}  // namespace kernel_detail

struct KernelM4 {
  static constexpr const char* kName = "m4";
  static constexpr double kSupport = 2.0;   // W = 0 for r >= 2h
  static constexpr double kSigma = 2.0 / 3.0;
  static constexpr double kEtaDefault = 1.2;  // h = 1.2 m / rho, Price (2012) sect. 2.1.6

  // f(q) = 1 - 3/2 q^2 + 3/4 q^3 (q < 1); 1/4 (2 - q)^3 (1 <= q < 2)
  static double f(double q) noexcept { return q < 1.0 ? f_inner(q) : q < 2.0 ? f_outer(q) : 0.0; }
  // df/dq = -3 q + 9/4 q^2 (q < 1); -3/4 (2 - q)^2 (1 <= q < 2)
  static double df(double q) noexcept { return q < 1.0 ? df_inner(q) : q < 2.0 ? df_outer(q) : 0.0; }
  // The pieces, for a loop that knows which one applies (summation_density.hpp).
  static double f_inner(double q) noexcept { return 1.0 - 1.5 * q * q + 0.75 * q * q * q; }
  static double f_outer(double q) noexcept {
    const double t = 2.0 - q;
    return 0.25 * t * t * t;
  }
  static double df_inner(double q) noexcept { return q * (-3.0 + 2.25 * q); }
  static double df_outer(double q) noexcept {
    const double t = 2.0 - q;
    return -0.75 * t * t;
  }
};

// f(q) = (5/2 - q)^4 - 5 (3/2 - q)^4 + 10 (1/2 - q)^4, each term only where
// its base is positive
struct KernelM5 {
  static constexpr const char* kName = "m5";
  static constexpr double kSupport = 2.5;
  static constexpr double kSigma = 1.0 / 24.0;
  static constexpr double kEtaDefault = 1.1;  // sigma-matched: 1.07

  static double f(double q) noexcept {
    using namespace kernel_detail;
    double sum = 0.0;
    if (q < 2.5) sum += pow4(2.5 - q);
    if (q < 1.5) sum -= 5.0 * pow4(1.5 - q);
    if (q < 0.5) sum += 10.0 * pow4(0.5 - q);
    return sum;
  }
  static double df(double q) noexcept {
    using namespace kernel_detail;
    double sum = 0.0;
    if (q < 2.5) sum -= 4.0 * pow3(2.5 - q);
    if (q < 1.5) sum += 20.0 * pow3(1.5 - q);
    if (q < 0.5) sum -= 40.0 * pow3(0.5 - q);
    return sum;
  }
};

// f(q) = (3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5, each term only where its
// base is positive
struct KernelM6 {
  static constexpr const char* kName = "m6";
  static constexpr double kSupport = 3.0;
  static constexpr double kSigma = 1.0 / 120.0;
  static constexpr double kEtaDefault = 1.0;  // sigma-matched: 0.98 (Price 2012 uses 1.0)

  static double f(double q) noexcept {
    using namespace kernel_detail;
    double sum = 0.0;
    if (q < 3.0) sum += pow5(3.0 - q);
    if (q < 2.0) sum -= 6.0 * pow5(2.0 - q);
    if (q < 1.0) sum += 15.0 * pow5(1.0 - q);
    return sum;
  }
  static double df(double q) noexcept {
    using namespace kernel_detail;
    double sum = 0.0;
    if (q < 3.0) sum -= 5.0 * pow4(3.0 - q);
    if (q < 2.0) sum += 30.0 * pow4(2.0 - q);
    if (q < 1.0) sum -= 75.0 * pow4(1.0 - q);
    return sum;
  }
};

// f(q) = (1 - s)^3 (1 + 3 s), s = q / 2; df/dq = -6 s (1 - s)^2
struct KernelWendlandC2 {
  static constexpr const char* kName = "wendland-c2";
  static constexpr double kSupport = 2.0;
  static constexpr double kSigma = 5.0 / 8.0;  // 5 / (4H) with H = 2h
  static constexpr double kEtaDefault = 1.25;  // sigma-matched: 1.12

  static double f(double q) noexcept {
    if (q >= 2.0) return 0.0;
    const double s = 0.5 * q;
    return kernel_detail::pow3(1.0 - s) * (1.0 + 3.0 * s);
  }
  static double df(double q) noexcept {
    if (q >= 2.0) return 0.0;
    const double s = 0.5 * q;
    const double t = 1.0 - s;
    return -6.0 * s * t * t;
  }
};

// f(q) = (1 - s)^5 (1 + 5 s + 8 s^2), s = q / 2; df/dq = -7 s (1 - s)^4 (1 + 4 s)
struct KernelWendlandC4 {
  static constexpr const char* kName = "wendland-c4";
  static constexpr double kSupport = 2.0;
  static constexpr double kSigma = 0.75;  // 3 / (2H) with H = 2h
  static constexpr double kEtaDefault = 1.5;  // sigma-matched: 1.34

  static double f(double q) noexcept {
    if (q >= 2.0) return 0.0;
    const double s = 0.5 * q;
    return kernel_detail::pow5(1.0 - s) * (1.0 + s * (5.0 + 8.0 * s));
  }
  static double df(double q) noexcept {
    if (q >= 2.0) return 0.0;
    const double s = 0.5 * q;
    return -7.0 * s * kernel_detail::pow4(1.0 - s) * (1.0 + 4.0 * s);
  }
};

// f(q) = (1 - s)^7 (1 + 7 s + 19 s^2 + 21 s^3), s = q / 2;
// df/dq = -3 s (1 - s)^6 (3 + 18 s + 35 s^2)
struct KernelWendlandC6 {
  static constexpr const char* kName = "wendland-c6";
  static constexpr double kSupport = 2.0;
  static constexpr double kSigma = 55.0 / 64.0;  // 55 / (32H) with H = 2h
  static constexpr double kEtaDefault = 1.7;  // sigma-matched: 1.53

  static double f(double q) noexcept {
    if (q >= 2.0) return 0.0;
    const double s = 0.5 * q;
    return kernel_detail::pow7(1.0 - s) * (1.0 + s * (7.0 + s * (19.0 + 21.0 * s)));
  }
  static double df(double q) noexcept {
    if (q >= 2.0) return 0.0;
    const double s = 0.5 * q;
    return -3.0 * s * kernel_detail::pow6(1.0 - s) * (3.0 + s * (18.0 + 35.0 * s));
  }
};

// Calls fn(Kernel{}) with the kernel type of `kind`: the one place a kernel
// name becomes a type.
template <class Fn>
decltype(auto) with_kernel_type(KernelKind kind, Fn&& fn) {
  switch (kind) {
    case KernelKind::kM4:
      return fn(KernelM4{});
    case KernelKind::kM5:
      return fn(KernelM5{});
    case KernelKind::kM6:
      return fn(KernelM6{});
    case KernelKind::kWendlandC2:
      return fn(KernelWendlandC2{});
    case KernelKind::kWendlandC4:
      return fn(KernelWendlandC4{});
    case KernelKind::kWendlandC6:
      return fn(KernelWendlandC6{});
  }
  return fn(KernelM4{});
}

// Every kernel kind, in documentation order.
inline constexpr KernelKind kAllKernels[] = {KernelKind::kM4,         KernelKind::kM5,         KernelKind::kM6,
                                             KernelKind::kWendlandC2, KernelKind::kWendlandC4, KernelKind::kWendlandC6};

// W(r, h) = sigma / h f(r / h)
template <class Kernel>
double kernel_w(double r, double h) noexcept {
  return Kernel::kSigma / h * Kernel::f(r / h);
}

// dW/dr = sigma / h^2 f'(r / h)
template <class Kernel>
double kernel_dw_dr(double r, double h) noexcept {
  return Kernel::kSigma / (h * h) * Kernel::df(r / h);
}

// dW/dh = -sigma / h^2 (f(q) + q f'(q)) in 1D
template <class Kernel>
double kernel_dw_dh(double r, double h) noexcept {
  const double q = r / h;
  return -Kernel::kSigma / (h * h) * (Kernel::f(q) + q * Kernel::df(q));
}

// Lattice density factor C(eta) = dx sum_j W(j dx, h) on an infinite uniform
// lattice of spacing dx when h solves h = eta m / rho_sum self-consistently
// (rho_sum = C m / dx), or h = eta dx when fixed. init divides the mass by
// it so that the summation density equals the intended density away from a
// jump.
double lattice_density_factor(KernelKind kernel, double eta, bool adaptive);

// The kernel's name, default eta and support (in h); kernel_from_name
// throws ConfigError for an unknown name, listing the known ones.
const char* kernel_name(KernelKind kernel) noexcept;
double kernel_default_eta(KernelKind kernel) noexcept;
double kernel_support(KernelKind kernel) noexcept;
KernelKind kernel_from_name(std::string_view name);
// By name, for callers holding the scene's string.
inline double lattice_density_factor(std::string_view kernel, double eta, bool adaptive) {
  return lattice_density_factor(kernel_from_name(kernel), eta, adaptive);
}
inline double kernel_support(std::string_view kernel) { return kernel_support(kernel_from_name(kernel)); }

}  // namespace sphtube
