// sphtube init: the initial particles of a scene.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "sphtube/init.hpp"
#include "sphtube/scene.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube::cli {

namespace {

std::string scene_key_help() {
  std::string out = "Scene keys (section.key, default: meaning):\n";
  for (const auto& key : scene_keys())
    out += "  " + std::string(key.name) + " (" + key.default_value + "): " + key.help + "\n";
  return out;
}

}  // namespace

int cmd_init(const Context& ctx, const Args& args) {
  po::options_description options("Options");
  options.add_options()
      ("scene,s", po::value<std::string>()->default_value("sod"), "built-in scene name or scene file")
      ("set", po::value<std::vector<std::string>>()->composing(),
       "override a scene key: --set section.key=value (repeatable)")
      ("n,n", po::value<long>(), "number of particles (same as --set particles.n=N)")
      ("list", "list the built-in scenes and exit")
      ("print-scene", po::value<std::string>(), "print a scene (built-in or file) as a complete INI file and exit")
      ("help,h", "print this help and exit");
  add_output_options(options);
  const auto vm = parse_options(args, options);
  if (vm.count("help")) {
    print_help("sphtube init [--scene NAME|FILE] [--set section.key=value ...] [-n N] [-o FILE] [--format NAME]",
               "Writes the initial snapshot of a scene: particles on a lattice each side of domain.x0, with the\n"
               "jump exactly at x0 and masses set so that the kernel-summation density equals the scene's\n"
               "density away from the jump. The snapshot carries the complete scene, so 'sphtube run' knows\n"
               "the problem and the scheme.",
               options, scene_key_help());
    return 0;
  }
  if (vm.count("list")) {
    for (const auto& scene : builtin_scenes()) {
      // One column wide enough for the longest name, and at least one space.
      constexpr std::size_t kNameColumn = 20;
      std::string name = scene.name;
      name.resize(std::max(kNameColumn, name.size() + 1), ' ');
      std::cout << name << scene.summary << "\n";
    }
    return 0;
  }
  if (vm.count("print-scene")) {
    const Scene scene = Scene::load(vm["print-scene"].as<std::string>());
    for (const auto& builtin : builtin_scenes())
      if (vm["print-scene"].as<std::string>() == builtin.name) {
        std::cout << builtin.ini;  // the built-in with its comments
        return 0;
      }
    std::cout << scene.to_ini();
    return 0;
  }
  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();
  if (vm.count("n")) overrides.push_back("particles.n=" + std::to_string(vm["n"].as<long>()));
  const Scene scene = load_scene(vm["scene"].as<std::string>(), overrides);
  const SignalGuard stop;
  Snapshot snapshot = make_initial_snapshot(scene);
  add_history(snapshot, ctx, vm);
  if (SignalGuard::signal()) return exit_status_after(ctx, SignalGuard::signal());
  auto writer = open_snapshot_writer(vm["output"].as<std::string>(), write_options(vm));
  writer->write(snapshot);
  // Uncommitted, the writer removes its temporary file.
  if (SignalGuard::signal()) return exit_status_after(ctx, SignalGuard::signal());
  writer->commit();
  // After the snapshot is written: a command that fails says only why.
  for (const std::string& warning : placement_warnings(scene.params())) ctx.log->warn("{}", warning);
  ctx.log->debug("{} particles for scene '{}'", snapshot.particles.size(), scene.params().name);
  return 0;
}

}  // namespace sphtube::cli
