// sphtube riemann: the exact solution of a Riemann problem.
#include <cmath>
#include <initializer_list>
#include <iostream>

#include "commands.hpp"
#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/riemann.hpp"
#include "sphtube/scene.hpp"

namespace sphtube::cli {

// 10^7 points is 0.6 GB of CSV, finer than any snapshot a run can make.
constexpr long kMaxPoints = 10'000'000;

int cmd_riemann(const Context&, const Args& args) {
  po::options_description options("Options");
  options.add_options()
      ("scene,s", po::value<std::string>()->default_value("sod"),
       "take states, gamma, x0, domain and time from this scene (built-in name or file)")
      ("left", po::value<std::string>(), "RHO,V,P left of x0 (rho = p = 0: vacuum)")
      ("right", po::value<std::string>(), "RHO,V,P right of x0")
      ("gamma", po::value<double>(), "adiabatic index")
      ("x0", po::value<double>(), "initial position of the jump")
      ("time,t", po::value<double>(), "time to sample at")
      ("xmin", po::value<double>(), "first sample point")
      ("xmax", po::value<double>(), "last sample point")
      ("points", po::value<long>()->default_value(1001), "number of equally spaced points, xmin and xmax included")
      ("star", "print the star state and the waves (one CSV row) instead of samples")
      ("help,h", "print this help and exit");
  const auto vm = parse_options(args, options);
  if (vm.count("help")) {
    print_help("sphtube riemann [--scene NAME|FILE] [--left RHO,V,P] [--right RHO,V,P] [--gamma G] [--x0 X0]\n"
               "                       [--time T] [--xmin A] [--xmax B] [--points N] [--star]",
               "Solves the Riemann problem of an ideal gas exactly (Toro 2009, ch. 4: Newton iteration on p*\n"
               "safeguarded by bracketing, relative tolerance 1e-12), vacuum included. Writes CSV with the\n"
               "header x,rho,v,p,u (u = p / ((gamma - 1) rho), 0 in vacuum). Options override the scene.\n"
               "--star prints p_star,v_star,rho_star_left,rho_star_right, then for each side the wave type\n"
               "and its speed, head and tail, then the contact speed, whether vacuum forms and the speeds of\n"
               "the vacuum fronts.",
               options);
    return 0;
  }
  const SceneParams p = Scene::load(vm["scene"].as<std::string>()).params();
  riemann::State left{p.left.rho, p.left.v, p.left.p}, right{p.right.rho, p.right.v, p.right.p};
  if (vm.count("left")) {
    const auto values = parse_number_list(vm["left"].as<std::string>(), "--left", 3);
    left = {values[0], values[1], values[2]};
  }
  if (vm.count("right")) {
    const auto values = parse_number_list(vm["right"].as<std::string>(), "--right", 3);
    right = {values[0], values[1], values[2]};
  }
  const double gamma = vm.count("gamma") ? vm["gamma"].as<double>() : p.gamma;
  const double x0 = vm.count("x0") ? vm["x0"].as<double>() : p.x0;
  const double t = vm.count("time") ? vm["time"].as<double>() : p.t_end;
  const double xmin = vm.count("xmin") ? vm["xmin"].as<double>() : p.xmin;
  const double xmax = vm.count("xmax") ? vm["xmax"].as<double>() : p.xmax;
  const long points = bounded_option(vm, "points", 2, kMaxPoints);
  if (!(xmin < xmax)) throw UsageError("need --xmin < --xmax");
  if (t < 0.0) throw UsageError("--time must be >= 0");

  // States given as options that the solver rejects are bad option values
  // (exit 2); a scene's own states were checked when it was read.
  const bool states_given = vm.count("left") || vm.count("right") || vm.count("gamma");
  const riemann::Solver solver = [&] {
    try {
      return riemann::Solver(left, right, gamma);
    } catch (const ConfigError& e) {
      if (states_given) throw UsageError(e.what());
      throw;
    }
  }();
  // States whose solution a double cannot hold (p 1e308 | 1e-308) give inf
  // and nan; say so instead of printing them.
  const auto finite = [&](const std::string& where, std::initializer_list<double> values) {
    for (const double value : values)
      if (!std::isfinite(value))
        throw Error("the solution is not finite " + where + " (" + format_double(value) +
                    "): the states are beyond what a double holds");
  };
  std::string out;
  if (vm.count("star")) {
    const auto& s = solver.star();
    finite("in the star state", {s.p_star, s.v_star, s.rho_star_left, s.rho_star_right, s.left.speed, s.left.head,
                                 s.left.tail, s.right.speed, s.right.head, s.right.tail});
    out = "p_star,v_star,rho_star_left,rho_star_right,left_wave,left_speed,left_head,left_tail,"
          "right_wave,right_speed,right_head,right_tail,contact_speed,vacuum,vacuum_front_left,vacuum_front_right\n";
    const auto wave = [&](const riemann::Wave& w) {
      return std::string(riemann::to_string(w.kind)) + "," + format_double(w.speed) + "," + format_double(w.head) +
             "," + format_double(w.tail);
    };
    out += format_double(s.p_star) + "," + format_double(s.v_star) + "," + format_double(s.rho_star_left) + "," +
           format_double(s.rho_star_right) + "," + wave(s.left) + "," + wave(s.right) + "," +
           format_double(s.v_star) + "," + (s.vacuum ? "1" : "0") + "," + format_double(s.vacuum_front_left) + "," +
           format_double(s.vacuum_front_right) + "\n";
  } else {
    out = "x,rho,v,p,u\n";
    for (long k = 0; k < points; ++k) {
      // Equally spaced, both ends included exactly.
      const double x = k + 1 == points ? xmax : xmin + (xmax - xmin) * static_cast<double>(k) / static_cast<double>(points - 1);
      const riemann::State st = solver.sample(x, x0, t);
      finite("at x = " + format_double(x), {st.rho, st.v, st.p, riemann::specific_internal_energy(st, gamma)});
      out += format_double(x) + "," + format_double(st.rho) + "," + format_double(st.v) + "," + format_double(st.p) +
             "," + format_double(riemann::specific_internal_energy(st, gamma)) + "\n";
    }
  }
  std::cout << out << std::flush;
  return 0;  // main checks that stdout took it all
}

}  // namespace sphtube::cli
