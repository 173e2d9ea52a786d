// The scheme table: the one place where a scene's choices become the
// compile-time list of terms of its force pass (terms/term.hpp), and the
// smoothing rule and kernel become the scheme's types. A new term is one
// header under terms/ and one line here.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

#include "scheme/force_pass.hpp"
#include "scheme/sph_scheme.hpp"
#include "sphtube/scene.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/terms/alpha_switch.hpp"
#include "sphtube/terms/courant_condition.hpp"
#include "sphtube/terms/cullen_dehnen_switch.hpp"
#include "sphtube/terms/fixed_h_force.hpp"
#include "sphtube/terms/godunov_force.hpp"
#include "sphtube/terms/grad_h_force.hpp"
#include "sphtube/terms/monaghan97_viscosity.hpp"
#include "sphtube/terms/morris_monaghan_switch.hpp"
#include "sphtube/terms/price08_conductivity.hpp"
#include "sphtube/terms/pressure_energy_force.hpp"
#include "sphtube/terms/price18_switch.hpp"
#include "sphtube/terms/reconstructed_dissipation.hpp"
#include "sphtube/terms/reconstruction.hpp"
#include "sphtube/terms/riemann_exact.hpp"
#include "sphtube/terms/riemann_hllc.hpp"
#include "sphtube/terms/summation_density.hpp"
#include "sphtube/terms/velocity_divergence.hpp"
#include "sphtube/terms/worksheet_viscosity.hpp"

namespace sphtube {

// A scheme's force pass and its viscosity switch (none without one).
struct SchemeParts {
  std::unique_ptr<ForcePass> pass;
  std::unique_ptr<AlphaSwitch> alpha_switch;
};

// Each stage adds the scene's choice to the list and hands it on; the last
// makes the pass. Terms act on a pair in list order: the force form sets
// the pair force, the others add to it. A viscosity switch is one line in
// with_switch: the switch, and the pass terms it reads.
template <class Kernel>
struct SchemeTable {
  const SceneParams& p;
  Threads threads;

  template <class... Terms>
  SchemeParts pass(std::unique_ptr<AlphaSwitch> alpha_switch, Terms... terms) const {
    const CourantCondition courant{{}, p.courant, p.beta, p.courant_speed == CourantSpeed::kSound};
    const ForceCondition force{{}, p.force};
    return {std::make_unique<ForcePassOf<Kernel, Terms..., CourantCondition, ForceCondition>>(threads, terms..., courant,
                                                                                             force),
            std::move(alpha_switch)};
  }
  // Alpha: the viscosity's alpha (void without a viscosity). A switch sets
  // each particle's (ParticleAlpha); so only these lists get one.
  template <class Alpha, class Force, class... Terms>
  SchemeParts with_switch(Force force, Terms... terms) const {
    // adaptive h (the grad-h force, or gsph with adaptive h) needs div v for dh/dt
    constexpr bool kAdaptive = Force::kAdaptiveH;
    const VelocityDivergence div_v{{}, kAdaptive, true, {}};  // for a switch
    if constexpr (std::is_same_v<Alpha, ParticleAlpha>) {
      const double a_max = p.alpha, a_min = p.alpha_min;
      switch (p.viscosity_switch) {
        case ViscositySwitch::kNone:
          break;
        case ViscositySwitch::kMorrisMonaghan:
          return pass(std::make_unique<MorrisMonaghanSwitch>(a_max, a_min), force, terms..., div_v);
        case ViscositySwitch::kCullenDehnen:
          return pass(std::make_unique<CullenDehnenSwitch>(a_max, a_min, Kernel::kSupport), force, terms..., div_v,
                      CullenDehnenSignal{});
        case ViscositySwitch::kPrice18:
          return pass(std::make_unique<Price18Switch>(a_max, a_min), force, terms..., div_v);
      }
      throw ConfigError("a per-particle alpha needs a viscosity switch");
    } else {
      if (p.viscosity_switch != ViscositySwitch::kNone) throw ConfigError("a viscosity switch needs a viscosity");
      if constexpr (kAdaptive)
        return pass(nullptr, force, terms..., VelocityDivergence{{}, kAdaptive, false, {}});
      else
        return pass(nullptr, force, terms...);
    }
  }
  // kLinear: the conductivity of the reconstructed jump, as the viscosity's.
  template <class Alpha, bool kLinear = false, class... Terms>
  SchemeParts with_conductivity(Terms... terms) const {
    if constexpr (kLinear) {
      if (p.conductivity == ConductivityForm::kPrice08)
        return with_switch<Alpha>(terms..., ReconstructedPrice08Conductivity{{}, p.alpha_u, linear_jump()});
    } else {
      if (p.conductivity == ConductivityForm::kPrice08)
        return with_switch<Alpha>(terms..., Price08Conductivity{{}, p.alpha_u});
    }
    return with_switch<Alpha>(terms...);
  }
  // eta_crit: the mean spacing in units of h (reconstructed_dissipation.hpp)
  LinearJump linear_jump() const { return LinearJump{1.0 / p.eta}; }
  template <class Force, class Alpha>
  SchemeParts with_viscosity(Force force, Alpha alpha) const {
    switch (p.viscosity) {
      case ViscosityForm::kNone:
        return with_conductivity<void>(force);
      case ViscosityForm::kWorksheet:
        return with_conductivity<Alpha>(force, WorksheetViscosity<Alpha>{{}, alpha, p.beta, p.epsilon});
      case ViscosityForm::kMonaghan97:
        if (p.dissipation_reconstruction == DissipationReconstruction::kLinear)
          return with_conductivity<Alpha, true>(
              force, ReconstructedMonaghan97Viscosity<Alpha>{{}, alpha, p.beta, linear_jump()});
        return with_conductivity<Alpha>(force, Monaghan97Viscosity<Alpha>{{}, alpha, p.beta});
    }
    throw ConfigError("unknown viscosity form");
  }
  // Godunov SPH: the scene's Riemann solver and reconstruction as types,
  // and no viscosity or conductivity (scene.cpp refuses them).
  template <bool kAdaptive, class Star>
  SchemeParts with_reconstruction(Star star) const {
    if (p.reconstruction == Reconstruction::kFirst)
      return with_switch<void>(GodunovForce<Star, FirstOrder, kAdaptive>{{}, star});
    return with_switch<void>(GodunovForce<Star, SecondOrder, kAdaptive>{{}, star});
  }
  template <bool kAdaptive>
  SchemeParts with_godunov() const {
    if (p.riemann == RiemannSolverKind::kHllc) return with_reconstruction<kAdaptive>(HllcStar{p.gamma});
    return with_reconstruction<kAdaptive>(ExactStar{p.gamma});
  }
  // The scene's force form, with the grad-h (kAdaptive) or fixed-h pressure force.
  template <bool kAdaptive, class Force>
  SchemeParts with_force(Force force) const {
    if (p.sph_force == ForceForm::kGsph) return with_godunov<kAdaptive>();
    if (p.sph_force == ForceForm::kPressureEnergy) return with_alpha(PressureEnergyForce<kAdaptive>{{}, p.gamma});
    return with_alpha(force);
  }
  // A switch gives each particle its alpha; without one every pair has the scene's.
  template <class Force>
  SchemeParts with_alpha(Force force) const {
    if (p.viscosity_switch == ViscositySwitch::kNone) return with_viscosity(force, ConstantAlpha{p.alpha});
    return with_viscosity(force, ParticleAlpha{});
  }
};

// The simulation of `state` with kernel `Kernel` and the scene's scheme.
template <class Kernel>
std::unique_ptr<Simulation> make_sph_scheme(const SceneParams& p, ParticleState state, double time, long step,
                                            ThreadSetting threads, LastPass last) {
  const SchemeTable<Kernel> table{p, Threads(threads.count, !threads.fixed)};
  if (p.smoothing == SmoothingRule::kAdaptive) {
    auto adaptive = [&]<bool kByNumber>() -> std::unique_ptr<Simulation> {
      using Smoothing = AdaptiveSmoothing<Kernel, kByNumber>;
      SchemeParts parts = table.template with_force<true>(GradHForce{});
      return std::make_unique<SphScheme<Kernel, Smoothing>>(
          p, std::move(state), time, step, Smoothing{p.eta, std::sqrt(p.h_tolerance)}, std::move(parts.pass),
          std::move(parts.alpha_switch), table.threads, std::move(last));
    };
    // pressure-energy SPH sets h by the number density (pressure_energy_force.hpp)
    if (p.sph_force == ForceForm::kPressureEnergy) return adaptive.template operator()<true>();
    return adaptive.template operator()<false>();
  }
  SchemeParts parts = table.template with_force<false>(FixedHForce{});
  return std::make_unique<SphScheme<Kernel, FixedSmoothing<Kernel>>>(p, std::move(state), time, step,
                                                                     FixedSmoothing<Kernel>{}, std::move(parts.pass),
                                                                     std::move(parts.alpha_switch), table.threads,
                                                                     std::move(last));
}

}  // namespace sphtube
