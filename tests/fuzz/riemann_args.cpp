// libFuzzer target: the arguments of `sphtube riemann`, one after each NUL
// byte of the input, run through the command itself (cmd/riemann.cpp) with
// stdout captured. A finding is a crash, a sanitizer report, an exception
// main would print that is neither a usage error nor sphtube's, an error
// with an empty message, or nan or inf in the output (but
// for the vacuum fronts of --star).
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string_view>

#include "../../cmd/commands.hpp"
#include "fuzz_support.hpp"
#include "sphtube/error.hpp"
#include "sphtube/text.hpp"

namespace {

// More points only make an input slower: the bound itself (10^7) is a CLI
// test's (tests/cli/test_safe_io.cpp). Without --points the target asks
// for a few, not the default 1001, which would be most of each input's time.
constexpr long kMostPoints = 2000;
constexpr const char* kFewPoints = "--points=11";

// false if the arguments ask for more than kMostPoints; else adds kFewPoints
// where they ask for none.
bool bound_points(std::vector<std::string>& args) {
  bool given = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string_view arg = args[k];
    if (arg.substr(0, 8) != "--points") continue;
    given = true;
    const std::string value = arg.size() > 8 ? std::string(arg.substr(9)) : k + 1 < args.size() ? args[k + 1] : "";
    if (std::strtod(value.c_str(), nullptr) > static_cast<double>(kMostPoints)) return false;
  }
  if (!given) args.emplace_back(kFewPoints);
  return true;
}

// nan or inf among the comma-separated fields of the output, except in
// --star's vacuum fronts, which are -inf and +inf by definition for a side
// that starts as vacuum (lib/include/sphtube/riemann.hpp).
bool prints_non_finite(const std::string& out) {
  constexpr std::size_t kVacuumFronts = 2;
  const bool star = out.rfind("p_star,", 0) == 0;
  for (const auto line : sphtube::split(out, '\n')) {
    const auto fields = sphtube::split(line, ',');
    const std::size_t checked = star ? fields.size() - std::min(fields.size(), kVacuumFronts) : fields.size();
    for (std::size_t k = 0; k < checked; ++k) {
      std::string_view field = fields[k];
      if (!field.empty() && (field.front() == '-' || field.front() == '+')) field.remove_prefix(1);
      if (field == "nan" || field == "inf") return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using sphtube::fuzz::finding;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  for (std::size_t start = 0; start <= input.size();) {
    const auto end = input.find('\0', start);
    args.emplace_back(input.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  if (!bound_points(args)) return 0;
  sphtube::cli::Context ctx;
  ctx.command = "riemann";
  ctx.log = std::make_shared<spdlog::logger>("riemann", std::make_shared<spdlog::sinks::null_sink_mt>());
  std::ostringstream out;
  auto* const stdout_buffer = std::cout.rdbuf(out.rdbuf());
  try {
    sphtube::cli::cmd_riemann(ctx, args);
  } catch (const sphtube::cli::UsageError& e) {
    if (std::string(e.what()).empty()) finding("a usage error with an empty message");
  } catch (const sphtube::Error& e) {
    if (std::string(e.what()).empty()) finding("an error with an empty message");
  }
  std::cout.rdbuf(stdout_buffer);
  if (prints_non_finite(out.str())) finding("nan or inf in the output");
  return 0;
}
