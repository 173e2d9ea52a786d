// Format plugins: shared objects implementing format_plugin.h, found on a
// search path and loaded at run time (docs/INTERFACES.md, Plugins), so the core
// never links a format's library and a new format needs no change here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sphtube/format_plugin.h"

namespace sphtube {

// One loaded plugin; dlclose()d when the last user lets go of it.
class FormatPlugin {
 public:
  FormatPlugin(void* handle, const sphtube_format_api* api, std::string path);
  FormatPlugin(const FormatPlugin&) = delete;
  FormatPlugin& operator=(const FormatPlugin&) = delete;
  ~FormatPlugin();

  const sphtube_format_api& api() const noexcept { return *api_; }
  const std::string& name() const noexcept { return name_; }
  const std::string& path() const noexcept { return path_; }
  bool can(std::uint32_t capability) const noexcept { return (api_->capabilities & capability) != 0; }
  bool has_extension(const std::string& extension) const;

 private:
  void* handle_;
  const sphtube_format_api* api_;
  std::string name_, path_;
};

// The outcome of trying one file: the plugin, or why it cannot be used.
struct PluginCandidate {
  std::string path;
  std::shared_ptr<const FormatPlugin> plugin;  // null when unusable
  std::string problem;                         // "not found", "ABI 2 does not match 1", dlerror text
};

// The directory plugins are installed to, relative to the running
// executable (the same relative path in the build tree and under /usr).
std::string builtin_plugin_dir();
// SPHTUBE_PLUGIN_PATH (an empty element is the built-in directory), then the
// built-in directory unless already named; no directory twice.
std::vector<std::string> plugin_search_path();

// dlopen()s one file and checks its entry symbol and ABI.
PluginCandidate try_load_plugin(const std::string& path);
// Every NAME.so in the search path, in search order, not loaded.
std::vector<std::string> plugin_files();
// Every NAME.so in the search path, in search order (for `sphtube plugins`).
std::vector<PluginCandidate> discover_plugins();
// The first usable NAME.so on the search path; throws PluginError naming
// every path tried, its reason, and the Debian package that provides NAME.
std::shared_ptr<const FormatPlugin> load_format(const std::string& name);
// The Debian package that ships a format's plugin, or "" for a foreign one.
std::string package_providing(const std::string& format);

}  // namespace sphtube
