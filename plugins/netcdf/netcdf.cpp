// netCDF snapshots (docs/INTERFACES.md, netCDF): one file holds a run. Dimensions
// time (unlimited) and particle; double time(time); each particle field
// (time, particle) with long_name, units and coordinates; per snapshot also
// step(time) and each run statistic as a variable of its own over time
// (double, or string where its value is text, as status). Global attributes
// Conventions = "CF-1.8", title, source, history (one line per entry, oldest
// first, a derived file appending its own) and every scene key, its section
// joined by '_' (scene_gamma), since CF names hold letters, digits and
// underscores; so the file reads back as the CSV stream does. Layout 1 (the
// statistics as "key = value" lines in run_info(time), scene keys with a
// '.') is still read.
// netCDF-4 (HDF5) for chunking (1, N), Fletcher-32 checksums and optional
// deflate. The C API is
// used directly: every call is checked and reported with nc_strerror.
#include <netcdf.h>
#include <sys/stat.h>

#include <map>
#include <memory>
#include <vector>

#include "plugin_support.hpp"

using namespace sphtube_plugin;

namespace {

constexpr const char* kTimeDim = "time";
constexpr const char* kParticleDim = "particle";
constexpr const char* kStepVar = "step";
constexpr const char* kInfoVar = "run_info";  // layout 1
constexpr const char* kConventions = "CF-1.8";
constexpr const char* kFormatAttribute = "sphtube_netcdf_format";
constexpr const char* kFormatVersion = "2";  // of this layout
constexpr const char* kFirstFormatVersion = "1";
constexpr int kMaxDeflate = 9;               // zlib's highest level
constexpr double kDeflateMaxRatio = 1032.0;  // deflate's best compression (see Reader)
// Byte shuffling before deflate groups the exponent bytes of the doubles,
// which is what compresses; it is only applied with deflate.
constexpr int kShuffle = 1;
constexpr int kDeflate = 1;
// Scenes are in dimensionless code units; CF writes dimensionless as "1".
constexpr const char* kDimensionless = "1";

// long_name of each glossary field (state.hpp).
const std::map<std::string, std::string>& long_names() {
  static const std::map<std::string, std::string> names = {
      {"x", "position"},         {"v", "velocity"},
      {"m", "particle mass"},    {"h", "smoothing length"},
      {"rho", "density"},        {"u", "specific internal energy"},
      {"p", "pressure"},         {"cs", "sound speed"},
      {"alpha", "viscosity parameter of the particle"},
      {"dv_dt", "acceleration of the last force pass"},
      {"du_dt", "heating rate of the last force pass"},
      {"dh_dt", "rate of change of the smoothing length of the last force pass"},
      {"div_v", "velocity divergence of the last force pass"},
  };
  return names;
}

// Attributes the layout owns; every other global text attribute is metadata.
bool is_layout_attribute(const std::string& name) {
  return name == "Conventions" || name == "title" || name == "source" || name == "history" ||
         name == kFormatAttribute;
}

// A scene key as a CF attribute name: "viscosity.alpha_min" is
// "viscosity_alpha_min". No section has a '_', so the first one splits it
// back.
std::string attribute_name(const std::string& key) {
  std::string name = key;
  if (const auto dot = name.find('.'); dot != std::string::npos) name[dot] = '_';
  return name;
}
std::string scene_key(const std::string& attribute) {
  std::string key = attribute;
  if (const auto underscore = key.find('_'); underscore != std::string::npos) key[underscore] = '.';
  return key;
}

// A name CF allows: a letter, then letters, digits and underscores.
bool cf_name(const std::string& name) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  return !name.empty() && letter(name[0]) &&
         std::all_of(name.begin(), name.end(), [&](char c) { return letter(c) || digit(c) || c == '_'; });
}

// Throws the failure of a netCDF call, with its nc_strerror text.
void nc_check(int status, const std::string& what, sphtube_status kind = SPHTUBE_IO_ERROR) {
  if (status != NC_NOERR) throw Failure(kind, what + ": " + nc_strerror(status));
}

// An open netCDF dataset, closed (and its errors reported) by close(), or
// closed without a word by the destructor on the error path.
class NcFile {
 public:
  NcFile() = default;
  explicit NcFile(int id) : id_(id) {}
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  NcFile& operator=(NcFile&& other) noexcept {
    std::swap(id_, other.id_);
    return *this;
  }
  ~NcFile() {
    if (id_ >= 0) nc_close(id_);
  }
  int id() const noexcept { return id_; }
  bool is_open() const noexcept { return id_ >= 0; }
  void close(const std::string& name) {
    const int id = std::exchange(id_, -1);
    nc_check(nc_close(id), "cannot finish '" + name + "'");
  }

 private:
  int id_ = -1;
};

void put_text(int file, int var, const std::string& name, const std::string& value, const std::string& where) {
  nc_check(nc_put_att_text(file, var, name.c_str(), value.size(), value.data()),
           "cannot write the attribute '" + name + "' of '" + where + "'");
}

class Writer {
 public:
  Writer(const std::string& path, const sphtube_option* options, std::size_t n_options) : path_(path) {
    for (std::size_t k = 0; k < n_options; ++k) {
      const std::string key = options[k].key, value = options[k].value;
      if (key != "deflate") fail_config("the netcdf format takes no option '" + key + "' (it knows: deflate)");
      const auto level = parse_double(value);
      if (!level || *level < 0 || *level > kMaxDeflate || *level != static_cast<int>(*level))
        fail_config("deflate: '" + value + "' is not a level from 0 to " + std::to_string(kMaxDeflate));
      deflate_ = static_cast<int>(*level);
    }
    // netCDF seeks and rewrites its header; to a pipe it fails misleadingly
    // (an empty file and exit status 0), so refuse before creating anything.
    const std::string hint = ": netCDF needs a regular file it can seek in; use --format csv for a pipe";
    if (path_ == "-") fail_config("cannot write netCDF to stdout ('-')" + hint);
    struct stat info {};
    if (stat(path_.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
      fail_config("cannot write netCDF to '" + path_ + "', which is not a regular file" + hint);
    temp_.emplace(path_);
    temp_->close_fd();  // netCDF opens the file by name
  }

  void write(const sphtube_snapshot& s) {
    if (!file_.is_open()) define(s);
    check_same_run(s);
    const std::size_t k = count_;
    const std::size_t at[] = {k, 0};
    const std::size_t one[] = {1, particles_};
    double time = 0;
    long long step = 0;
    for (std::size_t m = 0; m < s.n_meta; ++m) {
      const auto& meta = s.meta[m];
      if (meta.kind == SPHTUBE_META_TIME) time = parse_double(meta.value).value_or(0.0);
      if (meta.kind == SPHTUBE_META_STEP) step = static_cast<long long>(parse_double(meta.value).value_or(0.0));
    }
    const int id = file_.id();
    nc_check(nc_put_vara_double(id, time_var_, at, one, &time), "cannot write the time of '" + path_ + "'");
    nc_check(nc_put_vara_longlong(id, step_var_, at, one, &step), "cannot write the step of '" + path_ + "'");
    for (std::size_t m = 0; m < s.n_meta; ++m)
      if (s.meta[m].kind == SPHTUBE_META_INFO) write_info(s, s.meta[m].key, s.meta[m].value, k);
    for (std::size_t c = 0; c < s.n_fields; ++c)
      nc_check(nc_put_vara_double(id, field_vars_[c], at, one, s.fields[c].values),
               std::string("cannot write '") + s.fields[c].name + "' to '" + path_ + "'");
    ++count_;
  }

  void commit() {
    if (!file_.is_open()) fail_config("no snapshot to write to '" + path_ + "'");
    file_.close(path_);
    temp_->commit();
  }

 private:
  // A run statistic: its variable over time, defined where it first
  // appears (a double if its value is a number then, else a string); a
  // snapshot without it leaves the fill value, which reads as no entry.
  void write_info(const sphtube_snapshot& s, const std::string& key, const std::string& value, std::size_t k) {
    const int id = file_.id();
    auto it = info_vars_.find(key);
    if (it == info_vars_.end()) {
      bool taken = key == kTimeDim || key == kStepVar || key == kParticleDim;
      for (std::size_t c = 0; c < s.n_fields; ++c) taken = taken || key == s.fields[c].name;
      if (!cf_name(key) || taken)
        fail_config("cannot store the metadata entry '" + key + "' in netCDF: " +
                    (taken ? "a variable has that name" : "a netCDF name is a letter, then letters, digits and '_'"));
      const auto number = parse_double(value);
      const bool numeric = number && std::isfinite(*number);
      int var = -1;
      nc_check(nc_redef(id), "cannot add '" + key + "' to '" + path_ + "'");
      nc_check(nc_def_var(id, key.c_str(), numeric ? NC_DOUBLE : NC_STRING, 1, &time_dim_, &var),
               "cannot define '" + key + "' in '" + path_ + "'");
      put_text(id, var, "long_name", "run statistic " + key, path_);
      if (numeric) put_text(id, var, "units", kDimensionless, path_);
      nc_check(nc_enddef(id), "cannot add '" + key + "' to '" + path_ + "'");
      it = info_vars_.emplace(key, InfoVar{var, numeric}).first;
    }
    const std::size_t at[] = {k};
    const std::size_t one[] = {1};
    if (it->second.numeric) {
      const auto number = parse_double(value);
      if (!number || !std::isfinite(*number))
        fail_config("a netCDF file holds one run: '" + key + "' of snapshot " + std::to_string(k) + " is '" + value +
                    "', not a number as before");
      nc_check(nc_put_vara_double(id, it->second.var, at, one, &*number), "cannot write '" + key + "' of '" + path_ + "'");
    } else {
      const char* text = value.c_str();
      nc_check(nc_put_vara_string(id, it->second.var, at, one, &text), "cannot write '" + key + "' of '" + path_ + "'");
    }
  }

  // The run-wide part of a snapshot: what becomes global attributes.
  static std::string run_signature(const sphtube_snapshot& s) {
    std::string out;
    for (std::size_t m = 0; m < s.n_meta; ++m)
      if (s.meta[m].kind == SPHTUBE_META_SOURCE || s.meta[m].kind == SPHTUBE_META_HISTORY ||
          s.meta[m].kind == SPHTUBE_META_SCENE)
        out += std::string(s.meta[m].key) + " = " + s.meta[m].value + "\n";
    for (std::size_t c = 0; c < s.n_fields; ++c) out += std::string(s.fields[c].name) + ",";
    return out;
  }

  void check_same_run(const sphtube_snapshot& s) const {
    if (s.n_particles != particles_)
      fail_config("a netCDF file holds one run: snapshot " + std::to_string(count_) + " has " +
                  std::to_string(s.n_particles) + " particles, the first " + std::to_string(particles_));
    if (run_signature(s) != signature_)
      fail_config("a netCDF file holds one run: snapshot " + std::to_string(count_) +
                  " has another scene, source, history or fields than the first");
  }

  void define(const sphtube_snapshot& s) {
    int id = -1;
    nc_check(nc_create(temp_->path().c_str(), NC_CLOBBER | NC_NETCDF4, &id),
             "cannot create '" + temp_->path() + "'");
    file_ = NcFile(id);
    particles_ = s.n_particles;
    signature_ = run_signature(s);
    const std::string& where = temp_->path();
    int time_dim = -1, particle_dim = -1;
    nc_check(nc_def_dim(id, kTimeDim, NC_UNLIMITED, &time_dim), "cannot define the time dimension in '" + where + "'");
    time_dim_ = time_dim;
    nc_check(nc_def_dim(id, kParticleDim, particles_, &particle_dim),
             "cannot define the particle dimension in '" + where + "'");
    nc_check(nc_def_var(id, kTimeDim, NC_DOUBLE, 1, &time_dim, &time_var_), "cannot define time in '" + where + "'");
    put_text(id, time_var_, "long_name", "time", where);
    put_text(id, time_var_, "units", kDimensionless, where);
    nc_check(nc_def_var(id, kStepVar, NC_INT64, 1, &time_dim, &step_var_), "cannot define step in '" + where + "'");
    put_text(id, step_var_, "long_name", "time step number", where);

    const int dims[] = {time_dim, particle_dim};
    // One snapshot of one field per chunk: a reader of one snapshot touches
    // only its chunks.
    const std::size_t chunk[] = {1, particles_};
    for (std::size_t c = 0; c < s.n_fields; ++c) {
      const std::string name = s.fields[c].name;
      int var = -1;
      nc_check(nc_def_var(id, name.c_str(), NC_DOUBLE, 2, dims, &var), "cannot define '" + name + "' in '" + where + "'");
      nc_check(nc_def_var_chunking(id, var, NC_CHUNKED, chunk), "cannot chunk '" + name + "' in '" + where + "'");
      // A checksum per chunk, so a damaged file is an error on reading, not
      // wrong numbers.
      nc_check(nc_def_var_fletcher32(id, var, NC_FLETCHER32), "cannot checksum '" + name + "' in '" + where + "'");
      if (deflate_ > 0)
        nc_check(nc_def_var_deflate(id, var, kShuffle, kDeflate, deflate_), "cannot deflate '" + name + "' in '" + where + "'");
      const auto long_name = long_names().find(name);
      put_text(id, var, "long_name", long_name == long_names().end() ? name : long_name->second, where);
      put_text(id, var, "units", kDimensionless, where);
      // x is the coordinate itself; every other field is located by it.
      if (name != "x") put_text(id, var, "coordinates", "x", where);
      field_vars_.push_back(var);
    }

    std::string source, history, scene_name;
    for (std::size_t m = 0; m < s.n_meta; ++m) {
      const auto& meta = s.meta[m];
      if (meta.kind == SPHTUBE_META_SOURCE) source = meta.value;
      if (meta.kind == SPHTUBE_META_HISTORY) history += (history.empty() ? "" : "\n") + std::string(meta.value);
      if (meta.kind == SPHTUBE_META_SCENE && std::string(meta.key) == "scene.name") scene_name = meta.value;
    }
    put_text(id, NC_GLOBAL, "Conventions", kConventions, where);
    put_text(id, NC_GLOBAL, "title", "sphtube snapshots of the scene '" + scene_name + "'", where);
    put_text(id, NC_GLOBAL, "source", source, where);
    put_text(id, NC_GLOBAL, "history", history, where);
    put_text(id, NC_GLOBAL, kFormatAttribute, kFormatVersion, where);
    for (std::size_t m = 0; m < s.n_meta; ++m)
      if (s.meta[m].kind == SPHTUBE_META_SCENE)
        put_text(id, NC_GLOBAL, attribute_name(s.meta[m].key), s.meta[m].value, where);
    nc_check(nc_enddef(id), "cannot finish the definitions of '" + where + "'");
  }

  std::string path_;
  int deflate_ = 0;
  std::optional<TempFile> temp_;
  NcFile file_;
  std::size_t particles_ = 0, count_ = 0;
  std::string signature_;
  int time_dim_ = -1, time_var_ = -1, step_var_ = -1;
  std::vector<int> field_vars_;
  struct InfoVar {
    int var;
    bool numeric;
  };
  std::map<std::string, InfoVar> info_vars_;
};

class Reader {
 public:
  Reader(const std::string& path, std::vector<sphtube_field_spec> specs) : name_(path), specs_(std::move(specs)) {
    struct stat info {};
    if (stat(path.c_str(), &info) != 0) fail_io("cannot open '" + path + "': " + std::strerror(errno));
    if (!S_ISREG(info.st_mode)) fail_config("cannot read netCDF from '" + path + "', which is not a regular file");
    int id = -1;
    nc_check(nc_open(path.c_str(), NC_NOWRITE, &id), name_ + ": not a readable netCDF file", SPHTUBE_INPUT_ERROR);
    file_ = NcFile(id);
    const std::string layout = text_attribute(NC_GLOBAL, kFormatAttribute);
    if (layout.empty())
      fail(std::string("not a sphtube snapshot file (no global attribute '") + kFormatAttribute + "')");
    if (layout != kFormatVersion && layout != kFirstFormatVersion)
      fail("unknown sphtube netCDF layout '" + layout + "' (this sphtube reads " + kFirstFormatVersion + " and " +
           kFormatVersion + ")");
    first_layout_ = layout == kFirstFormatVersion;
    time_dim_ = dimension(kTimeDim, snapshots_);
    particle_dim_ = dimension(kParticleDim, particles_);
    // The dimensions are checked against the file before anything of their
    // size is allocated: no file holds its doubles in less than 1/1032 of
    // their bytes, deflate's best ratio (zlib's technical details, "Maximum
    // compression factor"); so a 19 kB file cannot declare 10^8 particles.
    std::size_t present = 0;
    for (const auto& spec : specs_) present += !(spec.flags & SPHTUBE_FIELD_OPTIONAL) || has_variable(spec.name);
    const double declared_bytes = static_cast<double>(present) * static_cast<double>(snapshots_) *
                                  static_cast<double>(particles_) * sizeof(double);
    if (declared_bytes / kDeflateMaxRatio > static_cast<double>(info.st_size))
      fail("declares " + std::to_string(snapshots_) + " snapshots of " + std::to_string(particles_) +
           " particles, more than a file of " + std::to_string(info.st_size) + " bytes can hold");
    time_var_ = variable(kTimeDim, NC_DOUBLE, {time_dim_});
    step_var_ = variable(kStepVar, NC_INT64, {time_dim_});
    if (first_layout_)
      info_var_ = variable(kInfoVar, NC_STRING, {time_dim_});
    else
      find_info_vars();
    time_fill_ = fill_value(time_var_);
    for (const auto& spec : specs_) {
      // An optional field the file lacks is returned without values.
      const bool absent = (spec.flags & SPHTUBE_FIELD_OPTIONAL) && !has_variable(spec.name);
      field_vars_.push_back(absent ? kNoVariable : variable(spec.name, NC_DOUBLE, {time_dim_, particle_dim_}));
      field_fills_.push_back(absent ? std::nullopt : fill_value(field_vars_.back()));
    }
    read_globals();
  }

  bool next(sphtube_snapshot& out) {
    if (index_ == snapshots_) return false;
    const std::size_t k = index_++;
    const std::size_t at[] = {k, 0};
    const std::size_t one[] = {1, particles_};
    const int id = file_.id();
    double time = 0;
    long long step = 0;
    nc_check(nc_get_vara_double(id, time_var_, at, one, &time), name_ + ": cannot read time", SPHTUBE_INPUT_ERROR);
    if (time_fill_ && time == *time_fill_) fail("time[" + std::to_string(k) + "]: never written (the fill value)");
    nc_check(nc_get_vara_longlong(id, step_var_, at, one, &step), name_ + ": cannot read step", SPHTUBE_INPUT_ERROR);

    keys_ = global_keys_;
    values_ = global_values_;
    const auto add = [&](const std::string& key, const std::string& value) {
      expect_one_line(key, value);
      keys_.push_back(key);
      values_.push_back(value);
    };
    add("time", format_double(time));
    add("step", std::to_string(step));
    add("particles", std::to_string(particles_));
    if (first_layout_)
      add_info_lines(k, add);
    else
      add_info_vars(k, add);

    columns_.assign(specs_.size(), {});
    for (std::size_t c = 0; c < specs_.size(); ++c) {
      if (field_vars_[c] == kNoVariable) continue;
      columns_[c].resize(particles_);
      const std::string name = specs_[c].name;
      nc_check(nc_get_vara_double(id, field_vars_[c], at, one, columns_[c].data()),
               name_ + ": cannot read '" + name + "' of snapshot " + std::to_string(k), SPHTUBE_INPUT_ERROR);
      for (std::size_t i = 0; i < particles_; ++i) {
        const auto where = [&] { return name + "[" + std::to_string(k) + "," + std::to_string(i) + "]: "; };
        if (field_fills_[c] && columns_[c][i] == *field_fills_[c]) fail(where() + "never written (the fill value)");
        if (const auto problem = field_value_problem(specs_[c], columns_[c][i])) fail(where() + *problem);
      }
    }

    meta_.clear();
    for (std::size_t m = 0; m < keys_.size(); ++m)
      meta_.push_back({keys_[m].c_str(), values_[m].c_str(), SPHTUBE_META_UNKNOWN, 0});
    fields_.clear();
    for (std::size_t c = 0; c < specs_.size(); ++c)
      fields_.push_back({specs_[c].name, field_vars_[c] == kNoVariable ? nullptr : columns_[c].data()});
    out = {name_.c_str(), 0, meta_.data(), meta_.size(), particles_, fields_.data(), fields_.size()};
    return true;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { fail_input(name_ + ": " + what); }

  // The text of an attribute, "" if it is absent.
  std::string text_attribute(int var, const char* name) const {
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(file_.id(), var, name, &type, &length) != NC_NOERR) return "";
    if (type != NC_CHAR) fail(std::string("attribute '") + name + "' is not text");
    std::string value(length, '\0');
    nc_check(nc_get_att_text(file_.id(), var, name, value.data()), name_ + ": cannot read the attribute '" + name + "'",
             SPHTUBE_INPUT_ERROR);
    // C writers (ncgen among them: "" is one NUL) may count the terminating NUL.
    while (!value.empty() && value.back() == '\0') value.pop_back();
    return value;
  }

  int dimension(const char* name, std::size_t& length) const {
    int dim = -1;
    if (nc_inq_dimid(file_.id(), name, &dim) != NC_NOERR) fail(std::string("no dimension '") + name + "'");
    nc_check(nc_inq_dimlen(file_.id(), dim, &length), name_ + ": cannot read the dimension '" + name + "'",
             SPHTUBE_INPUT_ERROR);
    return dim;
  }

  // Layout 1: the statistics of snapshot k as "key = value" lines.
  template <class Add>
  void add_info_lines(std::size_t k, const Add& add) const {
    const std::size_t at[] = {k};
    const std::size_t one[] = {1};
    char* info = nullptr;
    nc_check(nc_get_vara_string(file_.id(), info_var_, at, one, &info), name_ + ": cannot read run_info",
             SPHTUBE_INPUT_ERROR);
    const std::string info_text = info ? info : "";
    nc_free_string(1, &info);
    std::string_view info_lines = info_text;  // "key = value" lines, each ending in '\n'
    if (!info_lines.empty() && info_lines.back() == '\n') info_lines.remove_suffix(1);
    if (!info_lines.empty())
      for (const auto line : sphtube::split(info_lines, '\n')) {
        const auto entry = sphtube::split_key_value(line);
        if (!entry)
          fail("run_info of snapshot " + std::to_string(k) + ": '" + std::string(line) + "' is not 'key = value'");
        add(std::string(entry->first), std::string(entry->second));
      }
  }

  // Every variable over time alone but time and step is a statistic, in
  // the order the writer defined them.
  void find_info_vars() {
    int count = 0;
    nc_check(nc_inq_nvars(file_.id(), &count), name_ + ": cannot count the variables", SPHTUBE_INPUT_ERROR);
    for (int var = 0; var < count; ++var) {
      char name[NC_MAX_NAME + 1] = "";
      nc_type type = NC_NAT;
      int ndims = 0;
      int dims[NC_MAX_VAR_DIMS];
      nc_check(nc_inq_var(file_.id(), var, name, &type, &ndims, dims, nullptr), name_ + ": cannot read a variable",
               SPHTUBE_INPUT_ERROR);
      const std::string key = name;
      if (ndims != 1 || dims[0] != time_dim_ || key == kTimeDim || key == kStepVar) continue;
      if (type != NC_DOUBLE && type != NC_STRING) fail("variable '" + key + "' is neither double nor string");
      info_vars_.push_back({key, var, type == NC_DOUBLE, type == NC_DOUBLE ? fill_value(var) : std::nullopt});
    }
  }

  // The statistics snapshot k has (a fill value or an empty string: none).
  template <class Add>
  void add_info_vars(std::size_t k, const Add& add) const {
    const std::size_t at[] = {k};
    const std::size_t one[] = {1};
    for (const auto& info : info_vars_) {
      if (info.numeric) {
        double value = 0;
        nc_check(nc_get_vara_double(file_.id(), info.var, at, one, &value), name_ + ": cannot read '" + info.name + "'",
                 SPHTUBE_INPUT_ERROR);
        if ((info.fill && value == *info.fill) || !std::isfinite(value)) continue;
        add(info.name, format_double(value));
      } else {
        char* text = nullptr;
        nc_check(nc_get_vara_string(file_.id(), info.var, at, one, &text), name_ + ": cannot read '" + info.name + "'",
                 SPHTUBE_INPUT_ERROR);
        const std::string value = text ? text : "";
        nc_free_string(1, &text);
        if (value.empty()) continue;
        expect_one_line(info.name, value);
        add(info.name, value);
      }
    }
  }

  bool has_variable(const std::string& name) const {
    int var = -1;
    return nc_inq_varid(file_.id(), name.c_str(), &var) == NC_NOERR;
  }

  int variable(const std::string& name, nc_type type, const std::vector<int>& dims) const {
    int var = -1;
    if (nc_inq_varid(file_.id(), name.c_str(), &var) != NC_NOERR) fail("no variable '" + name + "'");
    nc_type actual = NC_NAT;
    int ndims = 0;
    int actual_dims[NC_MAX_VAR_DIMS];
    nc_check(nc_inq_var(file_.id(), var, nullptr, &actual, &ndims, actual_dims, nullptr),
             name_ + ": cannot read the variable '" + name + "'", SPHTUBE_INPUT_ERROR);
    if (actual != type) fail("variable '" + name + "' has the wrong type");
    const std::string expected = dims.size() == 1 ? "(time)" : "(time, particle)";
    if (static_cast<std::size_t>(ndims) != dims.size() || !std::equal(dims.begin(), dims.end(), actual_dims))
      fail("variable '" + name + "' does not have the dimensions " + expected);
    return var;
  }

  // The value that marks a double never written, none if the variable has
  // fill mode off.
  std::optional<double> fill_value(int var) const {
    int no_fill = 0;
    double fill = 0;
    nc_check(nc_inq_var_fill(file_.id(), var, &no_fill, &fill), name_ + ": cannot read a fill value",
             SPHTUBE_INPUT_ERROR);
    return no_fill ? std::nullopt : std::optional<double>(fill);
  }

  // source, history, then the other text attributes (the scene) in file order.
  void read_globals() {
    add_global("source", text_attribute(NC_GLOBAL, "source"));
    const std::string history = text_attribute(NC_GLOBAL, "history");
    std::string_view lines = history;  // one entry a line, the last '\n' optional
    if (!lines.empty() && lines.back() == '\n') lines.remove_suffix(1);
    if (!lines.empty())
      for (const auto line : sphtube::split(lines, '\n')) add_global("history", std::string(line));
    int count = 0;
    nc_check(nc_inq_natts(file_.id(), &count), name_ + ": cannot count the attributes", SPHTUBE_INPUT_ERROR);
    for (int a = 0; a < count; ++a) {
      char name[NC_MAX_NAME + 1] = "";
      nc_check(nc_inq_attname(file_.id(), NC_GLOBAL, a, name), name_ + ": cannot read an attribute name",
               SPHTUBE_INPUT_ERROR);
      nc_type type = NC_NAT;
      nc_check(nc_inq_atttype(file_.id(), NC_GLOBAL, name, &type), name_ + ": cannot read an attribute type",
               SPHTUBE_INPUT_ERROR);
      if (type == NC_CHAR && !is_layout_attribute(name))
        add_global(first_layout_ ? std::string(name) : scene_key(name), text_attribute(NC_GLOBAL, name));
    }
  }

  // A metadata value is one line of text in every format (a CSV metadata
  // line), and a NUL would cut it short at the C ABI.
  void expect_one_line(const std::string& key, const std::string& value) const {
    constexpr std::string_view kLineBreaks("\n\r\0", 3);
    if (key.find_first_of(kLineBreaks) != std::string::npos || value.find_first_of(kLineBreaks) != std::string::npos)
      fail("'" + key + "' holds a line break or NUL byte, which a snapshot's metadata cannot");
  }

  void add_global(const std::string& key, const std::string& value) {
    expect_one_line(key, value);
    global_keys_.push_back(key);
    global_values_.push_back(value);
  }

  std::string name_;
  std::vector<sphtube_field_spec> specs_;
  NcFile file_;
  std::size_t snapshots_ = 0, particles_ = 0, index_ = 0;
  int time_dim_ = -1, particle_dim_ = -1, time_var_ = -1, step_var_ = -1;
  bool first_layout_ = false;
  int info_var_ = -1;  // layout 1's run_info
  struct InfoVar {
    std::string name;
    int var;
    bool numeric;
    std::optional<double> fill;
  };
  std::vector<InfoVar> info_vars_;  // layout 2's statistics
  static constexpr int kNoVariable = -1;  // an optional field the file lacks
  std::vector<int> field_vars_;
  std::optional<double> time_fill_;
  std::vector<std::optional<double>> field_fills_;
  std::vector<std::string> global_keys_, global_values_;
  // The storage the last snapshot handed out points into.
  std::vector<std::string> keys_, values_;
  std::vector<sphtube_meta> meta_;
  std::vector<std::vector<double>> columns_;
  std::vector<sphtube_field> fields_;
};

// netCDF classic ("CDF\1", "CDF\2", "CDF\5") and netCDF-4 (an HDF5 file).
int probe(const unsigned char* head, std::size_t n) {
  static const unsigned char kHdf5[] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  static const unsigned char kClassic[] = {'C', 'D', 'F'};
  return (n >= sizeof kHdf5 && std::memcmp(head, kHdf5, sizeof kHdf5) == 0) ||
         (n >= sizeof kClassic && std::memcmp(head, kClassic, sizeof kClassic) == 0);
}

const char* const kExtensions[] = {"nc", "nc4", nullptr};

const sphtube_format_api kApi = make_api<Writer, Reader>(
    "netcdf",
    "netCDF-4 file, one run per file (CF-1.8, readable with ncdump); not to a pipe",
    kExtensions, SPHTUBE_CAN_WRITE | SPHTUBE_CAN_READ, probe);

}  // namespace

extern "C" __attribute__((visibility("default"))) const sphtube_format_api* sphtube_format_v1(void) { return &kApi; }
