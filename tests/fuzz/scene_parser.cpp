// libFuzzer target: a scene file and --set overrides, read as `sphtube init
// --scene FILE --set ...` reads them. The input is the file's text, then
// after each NUL byte one override (section.key=value). A finding is a
// crash, a sanitizer report, an exception that is not sphtube's, an error
// naming neither the file nor the --set, or a scene that reads but whose
// complete INI form (init --print-scene) does not read back the same or
// holds a value no snapshot's metadata line can hold.
#include <optional>
#include <string_view>

#include "fuzz_support.hpp"
#include "sphtube/error.hpp"
#include "sphtube/scene.hpp"

namespace {

constexpr const char* kOrigin = "fuzz.ini";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using sphtube::fuzz::finding;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto nul = input.find('\0');
  const std::string text(input.substr(0, nul));
  std::vector<std::string> overrides;
  for (auto rest = nul; rest != std::string_view::npos;) {
    const auto next = input.find('\0', rest + 1);
    overrides.emplace_back(input.substr(rest + 1, next == std::string_view::npos ? next : next - rest - 1));
    rest = next;
  }
  std::optional<sphtube::Scene> scene;
  try {
    scene = sphtube::Scene::parse(text, kOrigin, overrides);
  } catch (const sphtube::Error& e) {
    const std::string what = e.what();
    if (what.find(kOrigin) == std::string::npos && what.find("--set") == std::string::npos)
      finding("an error naming neither the file nor the --set: '" + what + "'");
    return 0;
  }
  for (const auto& [key, value] : scene->entries())
    if (value.find_first_of(std::string("\n\r\0", 3)) != std::string::npos)
      finding(key + ": a value with a line break or NUL, which a snapshot cannot hold");
  try {
    if (sphtube::Scene::parse(scene->to_ini(), "again.ini").entries() != scene->entries())
      finding("the scene's INI form reads back as another scene");
  } catch (const sphtube::Error& e) {
    finding(std::string("the scene's INI form does not read back: ") + e.what());
  }
  return 0;
}
