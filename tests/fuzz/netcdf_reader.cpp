// libFuzzer target: a netCDF snapshot file, read through the netcdf plugin
// and the C ABI as every command reads one, then written as CSV and read
// back. A finding is a crash, a sanitizer report, an error that does not
// name the file, or a file that reads but does not survive the round trip.
//
// The input is not the file's bytes but edits of a file sphtube wrote: the
// first byte picks one of three such files, each further edit (an index,
// an op, its operands) puts or deletes an attribute, renames a variable or
// puts a value through the netCDF library. Mutated bytes would mostly test
// libhdf5's parser of the file (which rejects them, in its own time: see
// docs/CODING.md, Tests); edits reach the plugin's own checks of what a
// well-formed file holds.
#include <netcdf.h>

#include <array>
#include <cstring>

#include "fuzz_support.hpp"

namespace {

using sphtube::fuzz::ScratchFile;

// The input, taken from the front; zeros once it runs out.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return size_ == 0; }
  std::uint8_t byte() {
    if (size_ == 0) return 0;
    --size_;
    return *data_++;
  }
  template <class T>
  T value() {
    std::array<unsigned char, sizeof(T)> raw{};
    for (auto& b : raw) b = byte();
    T out;
    std::memcpy(&out, raw.data(), sizeof out);
    return out;
  }
  std::string text() {
    constexpr std::size_t kLongest = 40;
    std::string out(byte() % (kLongest + 1), '\0');
    for (auto& c : out) c = static_cast<char>(byte());
    return out;
  }
  template <std::size_t N>
  const char* pick(const std::array<const char*, N>& names) {
    return names[byte() % N];
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

constexpr std::array<const char*, 12> kAttributes = {
    "source", "history", "title", "Conventions", "sphtube_netcdf_format", "scene.name", "scene.gamma",
    "particles.n", "domain.xmin", "viscosity.switch", "sph.kernel", "comment"};
constexpr std::array<const char*, 13> kVariables = {"time", "step", "run_info", "x", "v", "m", "h",
                                                     "rho", "u", "p", "cs", "alpha", "extra"};
// Indices past the end of the time dimension grow it (and leave fill values
// in every other variable); past the particles they fail.
constexpr unsigned kTimes = 3, kParticles = 16;
constexpr std::size_t kMostEdits = 64;

int variable(int file, const char* name) {
  int var = -1;
  nc_inq_varid(file, name, &var);
  return var;
}

// Whether var holds numbers (libnetcdf crashes on a number put into a
// string variable, and the other way round).
bool numeric(int file, int var) {
  nc_type type = NC_NAT;
  return nc_inq_vartype(file, var, &type) == NC_NOERR && type != NC_STRING && type != NC_CHAR;
}

// One edit; a call the library refuses leaves the file as it was. No edit
// defines a variable, renames a dimension or renames a variable to or from
// a dimension's name: libnetcdf 4.9.0 then crashes in a later
// nc_put_var1_double (NC4_put_vars) of its own.
void edit(int file, Bytes& in) {
  enum Op { kText, kNumber, kDelete, kValue, kStep, kInfo, kRename, kOps };
  const std::size_t at[] = {in.byte() % kTimes, in.byte() % kParticles};
  switch (in.byte() % kOps) {
    case kText: {
      const char* name = in.pick(kAttributes);
      const std::string text = in.text();
      nc_put_att_text(file, NC_GLOBAL, name, text.size(), text.data());
      break;
    }
    case kNumber: {
      const char* name = in.pick(kAttributes);
      const auto number = in.value<double>();
      nc_put_att_double(file, NC_GLOBAL, name, NC_DOUBLE, 1, &number);
      break;
    }
    case kDelete:
      nc_del_att(file, NC_GLOBAL, in.pick(kAttributes));
      break;
    case kValue: {
      const int var = variable(file, in.pick(kVariables));
      const auto number = in.value<double>();
      if (numeric(file, var)) nc_put_var1_double(file, var, at, &number);
      break;
    }
    case kStep: {
      const int var = variable(file, "step");
      const auto step = in.value<long long>();
      if (numeric(file, var)) nc_put_var1_longlong(file, var, at, &step);
      break;
    }
    case kInfo: {
      const int var = variable(file, "run_info");
      const std::string text = in.text();
      const char* value = text.c_str();
      nc_type type = NC_NAT;
      if (nc_inq_vartype(file, var, &type) == NC_NOERR && type == NC_STRING) nc_put_var1_string(file, var, at, &value);
      break;
    }
    case kRename: {
      const char* from = in.pick(kVariables);
      const char* to = in.pick(kVariables);
      // Renaming a variable to or from a dimension's name (the coordinate
      // variable "time") is a known crash and corruption of libnetcdf's
      // netCDF-4 renames (Unidata/netcdf-c issues 597 and 2070), seen here
      // as a SEGV in NC4_put_vars some inputs later (2026-12-18, after
      // 8521 inputs); it tests libnetcdf, not the plugin.
      int dim = -1;
      if (nc_inq_dimid(file, from, &dim) == NC_NOERR || nc_inq_dimid(file, to, &dim) == NC_NOERR) break;
      nc_rename_var(file, variable(file, from), to);
      break;
    }
    default:
      break;
  }
}

// The files the edits start from, as sphtube writes them from the CSV
// seeds: one snapshot, a run of several with statistics, one compressed.
const std::array<std::string, 3>& base_files() {
  static const std::array<std::string, 3> files = [] {
    const ScratchFile scratch("nc");
    const auto write = [&](const std::string& seed, const sphtube::WriteOptions& options) {
      auto writer = sphtube::open_snapshot_writer(scratch.path(), options);
      for (const auto& snapshot : sphtube::read_snapshots(std::string(SPHTUBE_FUZZ_SEEDS) + "/csv_reader/" + seed))
        writer->write(snapshot);
      writer->commit();
      return sphtube::fuzz::file_text(scratch.path());
    };
    return std::array<std::string, 3>{write("sod-n12.csv", {}), write("stream-n10.csv", {}),
                                      write("sod-n12.csv", {"", {{"deflate", "4"}}, {}})};
  }();
  return files;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sphtube::fuzz::keep_plugins_loaded();
  static const ScratchFile input("nc");
  Bytes in(data, size);
  const std::string& base = base_files()[in.byte() % base_files().size()];
  input.write(reinterpret_cast<const std::uint8_t*>(base.data()), base.size());
  int file = -1;
  if (nc_open(input.path().c_str(), NC_WRITE, &file) != NC_NOERR)
    sphtube::fuzz::finding("cannot open the file sphtube wrote");
  for (std::size_t k = 0; k < kMostEdits && !in.empty(); ++k) edit(file, in);
  if (nc_close(file) != NC_NOERR) return 0;  // an edit the library could not finish
  sphtube::fuzz::read_snapshot_file(input.path());
  return 0;
}
