// Snapshots through format plugins: the Snapshot <-> sphtube_snapshot
// translation, the choice of format, and snapshot selection. What a snapshot
// means (time, step, scene) is checked here once for every format; where a
// value sits in the file is checked by the plugin, which knows lines and
// columns.
#include "sphtube/snapshot.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <fstream>

#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/plugins.hpp"

namespace sphtube {

const std::vector<std::string>& snapshot_columns() {
  static const std::vector<std::string> columns = {"x", "v", "m", "h", "rho", "u", "p", "cs"};
  return columns;
}

const std::vector<std::string>& restart_columns() {
  static const std::vector<std::string> columns = {"alpha", "dv_dt", "du_dt", "dh_dt", "div_v"};
  return columns;
}

std::optional<std::string> Snapshot::info_value(const std::string& key) const {
  for (const auto& [k, value] : info)
    if (k == key) return value;
  return std::nullopt;
}

void Snapshot::set_info(const std::string& key, const std::string& value) {
  for (auto& [k, v] : info)
    if (k == key) {
      v = value;
      return;
    }
  info.emplace_back(key, value);
}

namespace {

constexpr const char* kDefaultFormat = "csv";
constexpr std::size_t kErrorSize = 4096;          // plugin messages longer than this are cut
constexpr std::size_t kProbeBytes = 64;           // enough for every format's magic
constexpr double kMaxCount = 1e12;                // a step count beyond this is a typo, not a run
const std::vector<std::string> kPositiveFields = {"m", "h", "rho"};
const std::vector<std::string> kNonNegativeFields = {"u", "p", "alpha"};
// The last pass's scalars, as metadata entries.
constexpr const char* kDtAllowed = "dt_allowed";
constexpr const char* kBoundaryForce = "boundary_force";

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

// Throws the sphtube::Error that a plugin's status stands for.
[[noreturn]] void raise(const FormatPlugin& plugin, int status, const char* message) {
  const std::string what = message;
  switch (status) {
    case SPHTUBE_INPUT_ERROR: throw InputError(what);
    case SPHTUBE_IO_ERROR: throw IoError(what);
    case SPHTUBE_CONFIG_ERROR: throw ConfigError(what);
    default: throw Error("the " + plugin.name() + " plugin (" + plugin.path() + ") failed: " + what);
  }
}

void check(const FormatPlugin& plugin, int status, const char* message) {
  if (status != SPHTUBE_OK) raise(plugin, status, message);
}

[[noreturn]] void input_error(const std::string& origin, std::size_t line, const std::string& what) {
  if (line == 0) throw InputError(origin, what);
  throw InputError(origin, line, what);
}

// The arrays of snapshot_columns(), in that order (const or not, as p is).
template <class State>
auto field_arrays(State& p) {
  return std::array{&p.x, &p.v, &p.m, &p.h, &p.rho, &p.u, &p.p, &p.cs};
}

// The arrays of restart_columns(), in that order: each written where it
// holds a value per particle.
template <class State, class Last>
auto restart_arrays(State& particles, Last& last) {
  return std::array{&particles.alpha, &last.rates.dv_dt, &last.rates.du_dt, &last.rates.dh_dt, &last.div_v};
}

unsigned field_flags(const std::string& name) {
  return (listed(kPositiveFields, name) ? SPHTUBE_FIELD_POSITIVE : 0u) |
         (listed(kNonNegativeFields, name) ? SPHTUBE_FIELD_NON_NEGATIVE : 0u);
}

std::string extension_of(const std::string& path) {
  const auto slash = path.rfind('/');
  const auto dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot + 1);
}

// The first usable plugin with the capability whose extension matches, or
// (for reading, given the file's first bytes) whose probe recognises them.
std::shared_ptr<const FormatPlugin> guess_format(const std::string& path, std::uint32_t capability,
                                                 const std::string& head) {
  const std::string extension = extension_of(path);
  // Loaded one by one, in search order, as far as the first that fits: a
  // CSV on stdin loads no netCDF library (about 10 ms of every command).
  const std::vector<std::string> files = plugin_files();
  std::vector<PluginCandidate> loaded;
  auto candidate = [&](std::size_t k) -> const PluginCandidate& {
    while (loaded.size() <= k) loaded.push_back(try_load_plugin(files[loaded.size()]));
    return loaded[k];
  };
  if (!extension.empty())
    for (std::size_t k = 0; k < files.size(); ++k) {
      const PluginCandidate& c = candidate(k);
      if (c.plugin && c.plugin->can(capability) && c.plugin->has_extension(extension)) return c.plugin;
    }
  // The extension of a format the project ships names that format even when
  // its plugin is missing, so the error names the plugin and its package
  // instead of CSV being written into a .nc file.
  static const std::map<std::string, std::string> kShippedExtensions = {
      {"csv", "csv"}, {"nc", "netcdf"}, {"nc4", "netcdf"}};
  if (const auto it = kShippedExtensions.find(extension); it != kShippedExtensions.end())
    return load_format(it->second);
  if (!head.empty())
    for (std::size_t k = 0; k < files.size(); ++k) {
      const PluginCandidate& c = candidate(k);
      if (c.plugin && c.plugin->can(capability) &&
          c.plugin->api().probe(reinterpret_cast<const unsigned char*>(head.data()), head.size()))
        return c.plugin;
    }
  return load_format(kDefaultFormat);
}

class PluginWriter final : public SnapshotWriter {
 public:
  PluginWriter(std::shared_ptr<const FormatPlugin> plugin, const std::string& path,
               const std::vector<std::pair<std::string, std::string>>& options, std::vector<std::string> fields)
      : plugin_(std::move(plugin)), chosen_(std::move(fields)) {
    std::vector<sphtube_option> c_options;
    for (const auto& [key, value] : options) c_options.push_back({key.c_str(), value.c_str()});
    char error[kErrorSize] = "";
    check(*plugin_, plugin_->api().open_writer(path.c_str(), c_options.data(), c_options.size(), &writer_, error,
                                               sizeof error),
          error);
  }
  PluginWriter(const PluginWriter&) = delete;
  PluginWriter& operator=(const PluginWriter&) = delete;
  ~PluginWriter() override {
    if (writer_) plugin_->api().close_writer(writer_);
  }
  using SnapshotWriter::write;
  void write(const Snapshot& s, const ParticleState& particles, const LastPass& last_pass) override {
    // The strings the C view points into live until the call returns.
    std::vector<std::pair<std::string, std::string>> text;
    std::vector<int> kinds;
    const auto add = [&](sphtube_meta_kind kind, const std::string& key, const std::string& value) {
      text.emplace_back(key, value);
      kinds.push_back(kind);
    };
    add(SPHTUBE_META_SOURCE, "source", s.source);
    for (const auto& line : s.history) add(SPHTUBE_META_HISTORY, "history", line);
    for (const auto& [key, value] : s.scene.entries()) add(SPHTUBE_META_SCENE, key, value);
    add(SPHTUBE_META_TIME, "time", format_double(s.time));
    add(SPHTUBE_META_STEP, "step", std::to_string(s.step));
    add(SPHTUBE_META_PARTICLES, "particles", std::to_string(particles.size()));
    for (const auto& [key, value] : s.info) add(SPHTUBE_META_INFO, key, value);
    if (!last_pass.empty()) {
      add(SPHTUBE_META_INFO, kDtAllowed, format_double(last_pass.dt_allowed));
      add(SPHTUBE_META_INFO, kBoundaryForce, format_double(last_pass.boundary_force));
    }
    std::vector<sphtube_meta> meta;
    for (std::size_t k = 0; k < text.size(); ++k)
      meta.push_back({text[k].first.c_str(), text[k].second.c_str(), kinds[k], 0});
    std::vector<sphtube_field> fields;
    const auto arrays = field_arrays(particles);
    for (std::size_t c = 0; c < arrays.size(); ++c)
      fields.push_back({snapshot_columns()[c].c_str(), arrays[c]->data()});
    const auto extra = restart_arrays(particles, last_pass);
    for (std::size_t c = 0; c < extra.size(); ++c)
      if (extra[c]->size() == particles.size()) fields.push_back({restart_columns()[c].c_str(), extra[c]->data()});
    if (!chosen_.empty()) {
      std::vector<sphtube_field> picked;
      for (const auto& name : chosen_)
        for (const auto& field : fields)
          if (name == field.name) picked.push_back(field);
      fields.swap(picked);
    }
    const sphtube_snapshot view{"", 0, meta.data(), meta.size(), particles.size(), fields.data(), fields.size()};
    char error[kErrorSize] = "";
    check(*plugin_, plugin_->api().write(writer_, &view, error, sizeof error), error);
  }
  void commit() override {
    char error[kErrorSize] = "";
    check(*plugin_, plugin_->api().commit(writer_, error, sizeof error), error);
  }

 private:
  std::shared_ptr<const FormatPlugin> plugin_;
  std::vector<std::string> chosen_;  // WriteOptions::fields
  sphtube_writer* writer_ = nullptr;
};

class PluginReader final : public SnapshotReader {
 public:
  PluginReader(std::shared_ptr<const FormatPlugin> plugin, const std::string& path) : plugin_(std::move(plugin)) {
    std::vector<sphtube_field_spec> specs;
    for (const auto& name : snapshot_columns()) specs.push_back({name.c_str(), field_flags(name)});
    for (const auto& name : restart_columns()) specs.push_back({name.c_str(), field_flags(name) | SPHTUBE_FIELD_OPTIONAL});
    char error[kErrorSize] = "";
    check(*plugin_, plugin_->api().open_reader(path.c_str(), specs.data(), specs.size(), &reader_, error,
                                               sizeof error),
          error);
  }
  PluginReader(const PluginReader&) = delete;
  PluginReader& operator=(const PluginReader&) = delete;
  ~PluginReader() override {
    if (reader_) plugin_->api().close_reader(reader_);
  }

  std::optional<Snapshot> next() override {
    sphtube_snapshot view{};
    char error[kErrorSize] = "";
    const int status = plugin_->api().read(reader_, &view, error, sizeof error);
    if (status == SPHTUBE_END) return std::nullopt;
    check(*plugin_, status, error);
    return translate(view);
  }

 private:
  Snapshot translate(const sphtube_snapshot& view) const {
    const std::string origin = view.origin ? view.origin : "";
    Snapshot s;
    std::vector<std::pair<std::string, std::string>> scene_entries;
    std::optional<double> time;
    std::optional<long> step;
    // A number of the last pass: finite, and dt_allowed > 0.
    const auto last_pass_value = [&](const sphtube_meta& m, bool positive) {
      const auto number = parse_double(m.value);
      if (!number || !std::isfinite(*number) || (positive && !(*number > 0.0)))
        input_error(origin, m.line, std::string(m.key) + ": '" + m.value + "' is not a finite number" +
                                        (positive ? " > 0" : ""));
      return *number;
    };
    for (std::size_t k = 0; k < view.n_meta; ++k) {
      const sphtube_meta& m = view.meta[k];
      const std::string key = m.key, value = m.value;
      if (key == "source") {
        s.source = value;
      } else if (key == "history") {
        s.history.push_back(value);
      } else if (key == "time") {
        time = parse_double(value);
        if (!time || !std::isfinite(*time)) input_error(origin, m.line, "time: '" + value + "' is not a finite number");
      } else if (key == "step") {
        const auto number = parse_double(value);
        if (!number || *number < 0 || *number != std::floor(*number) || *number > kMaxCount)
          input_error(origin, m.line, "step: '" + value + "' is not a whole number >= 0");
        step = static_cast<long>(*number);
      } else if (key == kDtAllowed) {
        s.last_pass.dt_allowed = last_pass_value(m, true);
      } else if (key == kBoundaryForce) {
        s.last_pass.boundary_force = last_pass_value(m, false);
      } else if (key == "particles") {
        // The count is the plugin's business: it handed over that many.
      } else if (is_scene_key(key)) {
        scene_entries.emplace_back(key, value);
      } else {
        s.info.emplace_back(key, value);
      }
    }
    if (!time) input_error(origin, view.line, "metadata has no 'time'");
    if (!step) input_error(origin, view.line, "metadata has no 'step'");
    try {
      s.scene = Scene::from_entries(scene_entries, origin + " (scene in the metadata)");
    } catch (const ConfigError& e) {
      input_error(origin, view.line, e.what());
    }
    s.time = *time;
    s.step = *step;

    const auto& columns = snapshot_columns();
    const auto& extra = restart_columns();
    if (view.n_fields != columns.size() + extra.size())
      throw Error("the " + plugin_->name() + " plugin returned " + std::to_string(view.n_fields) + " fields, not " +
                  std::to_string(columns.size() + extra.size()));
    const auto field = [&](std::size_t c, const std::string& name) {
      if (name != view.fields[c].name)
        throw Error("the " + plugin_->name() + " plugin returned the field '" + view.fields[c].name + "' for '" +
                    name + "'");
      return view.fields[c].values;
    };
    // Each array copied once from the plugin's, not zero-filled first.
    ParticleState& p = s.particles;
    const auto arrays = field_arrays(p);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double* values = field(c, columns[c]);
      if (!values) throw Error("the " + plugin_->name() + " plugin returned no values for '" + columns[c] + "'");
      arrays[c]->assign(values, values + view.n_particles);
    }
    const auto extra_arrays = restart_arrays(s.particles, s.last_pass);
    for (std::size_t c = 0; c < extra.size(); ++c)
      if (const double* values = field(columns.size() + c, extra[c]))
        extra_arrays[c]->assign(values, values + view.n_particles);
    p.omega.assign(view.n_particles, 1.0);
    check_particles(s, origin, view.line);
    return s;
  }

  // What the plugin cannot know: the rows against the scene, the order of
  // the rows, and (for a plugin older than the flag) u, p >= 0. A row's
  // line is the header's plus its index plus 1 where the format has lines.
  static void check_particles(const Snapshot& s, const std::string& origin, std::size_t header_line) {
    const ParticleState& p = s.particles;
    const auto place = [&](std::size_t i) { return header_line == 0 ? 0 : header_line + 1 + i; };
    const auto particle = [&](std::size_t i) { return header_line == 0 ? "particle " + std::to_string(i) + ": " : ""; };
    if (static_cast<long>(p.size()) != s.scene.params().n)
      input_error(origin, header_line,
                  std::to_string(p.size()) + " particle rows, but the scene's particles.n is " +
                      std::to_string(s.scene.params().n));
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (i > 0 && !(p.x[i] >= p.x[i - 1]))
        input_error(origin, place(i),
                    particle(i) + "particles are not sorted by x (x = " + format_double(p.x[i]) + " after " +
                        format_double(p.x[i - 1]) + ")");
      if (!(p.u[i] >= 0.0)) input_error(origin, place(i), particle(i) + "u must be >= 0, got " + format_double(p.u[i]));
      if (!(p.p[i] >= 0.0)) input_error(origin, place(i), particle(i) + "p must be >= 0, got " + format_double(p.p[i]));
    }
  }

  std::shared_ptr<const FormatPlugin> plugin_;
  sphtube_reader* reader_ = nullptr;
};

// The first bytes of a regular file, "" for anything else.
std::string file_head(const std::string& path) {
  struct stat info {};
  if (path == "-" || stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return "";
  std::ifstream in(path, std::ios::binary);
  std::string head(kProbeBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

}  // namespace

std::unique_ptr<SnapshotWriter> open_snapshot_writer(const std::string& path, const WriteOptions& options) {
  std::shared_ptr<const FormatPlugin> plugin;
  if (!options.format.empty())
    plugin = load_format(options.format);
  else if (path == "-")
    plugin = load_format(kDefaultFormat);
  else
    plugin = guess_format(path, SPHTUBE_CAN_WRITE, "");
  if (!plugin->can(SPHTUBE_CAN_WRITE)) throw ConfigError("the " + plugin->name() + " format cannot write snapshots");
  if (path == "-" && !plugin->can(SPHTUBE_CAN_WRITE_PIPE))
    throw ConfigError("the " + plugin->name() + " format cannot be written to stdout or a pipe: name a file with -o");
  return std::make_unique<PluginWriter>(std::move(plugin), path, options.options, options.fields);
}

std::unique_ptr<SnapshotReader> open_snapshot_reader(const std::string& path, const std::string& format) {
  std::shared_ptr<const FormatPlugin> plugin;
  if (!format.empty())
    plugin = load_format(format);
  else if (path == "-")
    plugin = load_format(kDefaultFormat);
  else
    plugin = guess_format(path, SPHTUBE_CAN_READ, file_head(path));
  if (!plugin->can(SPHTUBE_CAN_READ)) throw ConfigError("the " + plugin->name() + " format cannot read snapshots");
  if (path == "-" && !plugin->can(SPHTUBE_CAN_READ_PIPE))
    throw ConfigError("the " + plugin->name() + " format cannot be read from stdin: name a file");
  return std::make_unique<PluginReader>(std::move(plugin), path);
}

void for_each_snapshot(const std::string& path, const SnapshotSelection& selection,
                       const std::function<void(Snapshot&)>& visit) {
  if (selection.index && *selection.index < 0) throw ConfigError("--snapshot must be >= 0");
  auto reader = open_snapshot_reader(path);
  long count = 0;
  std::optional<Snapshot> nearest;
  for (; auto snapshot = reader->next(); ++count) {
    if (!selection.any() || (selection.index && count == *selection.index)) {
      visit(*snapshot);
    } else if (selection.time &&
               (!nearest || std::abs(snapshot->time - *selection.time) < std::abs(nearest->time - *selection.time))) {
      nearest = std::move(snapshot);  // the earlier snapshot wins a tie
    }
  }
  if (count == 0) throw InputError(display_name(path), 1, "no snapshot in the input (empty stream)");
  if (nearest) visit(*nearest);
  if (selection.index && *selection.index >= count)
    throw ConfigError("--snapshot " + std::to_string(*selection.index) + ": the input has only " +
                      std::to_string(count) + " snapshots (0 to " + std::to_string(count - 1) + ")");
}

std::vector<Snapshot> read_snapshots(const std::string& path, const SnapshotSelection& selection) {
  std::vector<Snapshot> out;
  for_each_snapshot(path, selection, [&](Snapshot& s) { out.push_back(std::move(s)); });
  return out;
}

Snapshot read_snapshot(const std::string& path, const SnapshotSelection& selection) {
  std::optional<Snapshot> last;
  for_each_snapshot(path, selection, [&](Snapshot& s) { last = std::move(s); });
  return std::move(*last);
}

std::vector<Snapshot> read_all_snapshots(const std::string& path) { return read_snapshots(path); }

Snapshot read_last_snapshot(const std::string& path) { return read_snapshot(path); }

}  // namespace sphtube
