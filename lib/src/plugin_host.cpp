// Finding and loading format plugins (docs/INTERFACES.md, Plugins): dlopen with
// RTLD_NOW so a missing symbol or library is reported at load time, not as
// a crash in the middle of a run; RTLD_LOCAL so two plugins' libraries never
// resolve each other's symbols.
#include "sphtube/plugins.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "sphtube/error.hpp"
#include "sphtube/text.hpp"

namespace sphtube {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginPathVariable = "SPHTUBE_PLUGIN_PATH";
constexpr const char* kPluginSuffix = ".so";

// The dynamic loader's error state is per process: read it under one lock.
std::mutex& dl_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::string dl_error_text() {
  const char* text = dlerror();
  return text ? text : "unknown dynamic loader error";
}

}  // namespace

FormatPlugin::FormatPlugin(void* handle, const sphtube_format_api* api, std::string path)
    : handle_(handle), api_(api), name_(api->name), path_(std::move(path)) {}

FormatPlugin::~FormatPlugin() {
  if (handle_) dlclose(handle_);
}

bool FormatPlugin::has_extension(const std::string& extension) const {
  for (const char* const* e = api_->extensions; e && *e; ++e)
    if (extension == *e) return true;
  return false;
}

std::string builtin_plugin_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return SPHTUBE_PLUGIN_RELATIVE_DIR;
  return (exe.parent_path() / SPHTUBE_PLUGIN_RELATIVE_DIR).lexically_normal().string();
}

std::vector<std::string> plugin_search_path() {
  const std::string builtin = builtin_plugin_dir();
  std::vector<std::string> dirs;
  const auto add = [&](std::string dir) {
    if (dir.empty()) dir = builtin;
    if (std::find(dirs.begin(), dirs.end(), dir) == dirs.end()) dirs.push_back(dir);
  };
  if (const char* env = std::getenv(kPluginPathVariable))
    for (const auto dir : split(env, ':')) add(std::string(dir));
  add(builtin);
  return dirs;
}

PluginCandidate try_load_plugin(const std::string& path) {
  PluginCandidate candidate{path, nullptr, ""};
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    candidate.problem = "not found";
    return candidate;
  }
  // dlopen would wait for a writer on a FIFO, and read a device forever.
  if (!fs::is_regular_file(status)) {
    candidate.problem = "not a regular file";
    return candidate;
  }
  const std::lock_guard lock(dl_mutex());
  // RTLD_NODELETE: a plugin, once loaded, stays mapped until exit. Loaded
  // and let go (tried for a format and not chosen), libnetcdf and libhdf5
  // left their thread-local storage behind, and GCC 12's LeakSanitizer
  // crashed on it at exit ("Tracer caught signal 11" after "DTLS"; run
  // a.csv -o b.nc under ASan, 2026-12-18).
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) {
    candidate.problem = dl_error_text();
    return candidate;
  }
  // Closes the handle on every rejection below.
  std::unique_ptr<void, int (*)(void*)> guard(handle, dlclose);
  dlerror();
  const auto entry = reinterpret_cast<sphtube_format_entry>(dlsym(handle, SPHTUBE_FORMAT_ENTRY));
  if (!entry) {
    candidate.problem = std::string("no entry symbol ") + SPHTUBE_FORMAT_ENTRY;
    return candidate;
  }
  const sphtube_format_api* api = entry();
  if (!api) {
    candidate.problem = std::string(SPHTUBE_FORMAT_ENTRY) + " returned no format";
  } else if (api->abi_version != SPHTUBE_FORMAT_ABI_VERSION) {
    candidate.problem = "ABI " + std::to_string(api->abi_version) + " does not match " +
                        std::to_string(SPHTUBE_FORMAT_ABI_VERSION);
  } else if (api->struct_size < sizeof(sphtube_format_api)) {
    candidate.problem = "format struct of " + std::to_string(api->struct_size) + " bytes, ABI " +
                        std::to_string(SPHTUBE_FORMAT_ABI_VERSION) + " needs " +
                        std::to_string(sizeof(sphtube_format_api));
  } else if (!api->name || fs::path(path).stem() != api->name) {
    candidate.problem = "declares the format '" + std::string(api->name ? api->name : "") +
                        "', not the one its file name says";
  } else if (!api->version || !api->summary || !api->probe || !api->open_writer || !api->write || !api->commit ||
             !api->close_writer || !api->open_reader || !api->read || !api->close_reader) {
    candidate.problem = "the format struct has a null member";
  } else {
    candidate.plugin = std::make_shared<const FormatPlugin>(guard.release(), api, path);
  }
  return candidate;
}

std::vector<std::string> plugin_files() {
  std::vector<std::string> found;
  for (const auto& dir : plugin_search_path()) {
    std::error_code ec;
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().extension() == kPluginSuffix) files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    found.insert(found.end(), files.begin(), files.end());
  }
  return found;
}

std::vector<PluginCandidate> discover_plugins() {
  std::vector<PluginCandidate> found;
  for (const auto& file : plugin_files()) found.push_back(try_load_plugin(file));
  return found;
}

std::string package_providing(const std::string& format) {
  static const std::map<std::string, std::string> packages = {{"csv", "sphtube"}, {"netcdf", "sphtube-netcdf"}};
  const auto it = packages.find(format);
  return it == packages.end() ? "" : it->second;
}

std::shared_ptr<const FormatPlugin> load_format(const std::string& name) {
  // A name with a slash or dot would escape the search directories.
  if (name.empty() || name.find_first_of("/.") != std::string::npos)
    throw PluginError("'" + name + "' is not a format name");
  std::string tried;
  for (const auto& dir : plugin_search_path()) {
    const std::string path = (fs::path(dir) / (name + kPluginSuffix)).string();
    auto candidate = try_load_plugin(path);
    if (candidate.plugin) return candidate.plugin;
    tried += (tried.empty() ? "" : "; ") + path + ": " + candidate.problem;
  }
  const std::string package = package_providing(name);
  throw PluginError("no usable plugin for the format '" + name + "' (tried " + tried + "); " +
                    (package.empty() ? "no Debian package of sphtube provides it"
                                     : "it is in the Debian package " + package) +
                    "; 'sphtube plugins' lists the formats found");
}

}  // namespace sphtube
