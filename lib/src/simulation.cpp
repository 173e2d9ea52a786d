// make_simulation: the kernel becomes a type here, and each kernel's schemes
// live in their own translation unit (scheme/scheme_kernel.cpp.in).
#include "sphtube/simulation.hpp"

#include "sphtube/kernel.hpp"

namespace sphtube {

// Defined in scheme/scheme_table.hpp and instantiated once per kernel, in
// that kernel's translation unit.
template <class Kernel>
std::unique_ptr<Simulation> make_sph_scheme(const SceneParams& p, ParticleState state, double time, long step,
                                            ThreadSetting threads, LastPass last);

std::unique_ptr<Simulation> make_simulation(const Scene& scene, ParticleState state, double time, long step,
                                            ThreadSetting threads, LastPass last) {
  const SceneParams& p = scene.params();
  return with_kernel_type(p.kernel, [&](auto kernel) {
    return make_sph_scheme<decltype(kernel)>(p, std::move(state), time, step, threads, std::move(last));
  });
}

}  // namespace sphtube
