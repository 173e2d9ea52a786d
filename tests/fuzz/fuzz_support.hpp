// What the fuzz targets share: the input as a scratch file (the readers take
// a path), the oracles that make an input a finding, and the round trip a
// snapshot that was read must survive.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <exception>
#include <vector>

#include "sphtube/error.hpp"
#include "sphtube/plugins.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube::fuzz {

// Aborts with the finding: libFuzzer keeps the input as a crash, the replay
// fails its test.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// An error message must say what went wrong and where: not empty, and naming
// the place (the file, or the option).
inline void expect_message(const std::exception& e, const std::string& place) {
  const std::string what = e.what();
  if (what.empty()) finding("an error with an empty message");
  if (what.find(place) == std::string::npos) finding("an error that does not name '" + place + "': " + what);
}

// A file in the temporary directory, rewritten with each input, removed at
// exit. The name ends in ".EXT", which tells the host the format.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& extension) {
    std::string pattern = (std::filesystem::temp_directory_path() / "sphtube-fuzz-XXXXXX").string();
    const int fd = mkstemp(pattern.data());
    if (fd < 0) finding("cannot create a scratch file in " + std::filesystem::temp_directory_path().string());
    ::close(fd);
    std::filesystem::rename(pattern, pattern + "." + extension);
    path_ = pattern + "." + extension;
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  void write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* file = std::fopen(path_.c_str(), "wb");
    if (!file || std::fwrite(data, 1, size, file) != size || std::fclose(file) != 0)
      finding("cannot write the scratch file " + path_);
  }

 private:
  std::string path_;
};

inline std::string file_text(const std::string& path) {
  std::string text;
  if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
    char buffer[1 << 14];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
    std::fclose(file);
  }
  return text;
}

inline void write_csv(const std::vector<Snapshot>& snapshots, const std::string& path) {
  try {
    auto writer = open_snapshot_writer(path);
    for (const auto& snapshot : snapshots) writer->write(snapshot);
    writer->commit();
  } catch (const Error& e) {
    finding(std::string("a snapshot that was read cannot be written: ") + e.what());
  }
}

// Snapshots that were read are written as CSV, read back and written again:
// they must read, and the second CSV must be the first to the byte (CSV
// numbers are shortest round-trip decimals, so every number survived to the
// bit), whatever columns a snapshot has.
inline void expect_round_trip(const std::vector<Snapshot>& snapshots, const ScratchFile& first,
                              const ScratchFile& second) {
  write_csv(snapshots, first.path());
  std::vector<Snapshot> back;
  try {
    back = read_snapshots(first.path());
  } catch (const Error& e) {
    finding(std::string("a snapshot that was read, written as CSV, cannot be read back: ") + e.what());
  }
  write_csv(back, second.path());
  if (file_text(first.path()) != file_text(second.path())) finding("the snapshots differ after a round trip");
}

// Every plugin loaded once and kept, before any other use of them: the host
// would dlopen and dlclose them for each input, which is slow, and libFuzzer
// reads the coverage counters of a plugin after it is gone.
inline void keep_plugins_loaded() { static const auto plugins = discover_plugins(); }

// Reads a snapshot file as every command does: an error names the file;
// what reads must survive the round trip.
inline void read_snapshot_file(const std::string& path) {
  keep_plugins_loaded();
  static const ScratchFile first("csv"), second("csv");
  std::vector<Snapshot> snapshots;
  try {
    snapshots = read_snapshots(path);
  } catch (const Error& e) {
    expect_message(e, path);
    return;
  }
  expect_round_trip(snapshots, first, second);
}

}  // namespace sphtube::fuzz
