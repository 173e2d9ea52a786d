// A snapshot: the particle state at one time, with the complete scene that
// produced it and its provenance, and the reader/writer interface through
// which every subcommand reads and writes snapshot streams.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sphtube/scene.hpp"
#include "sphtube/state.hpp"

namespace sphtube {

inline constexpr int kSnapshotFormatVersion = 1;

// The particle columns every snapshot carries, in output order.
const std::vector<std::string>& snapshot_columns();
// The columns a snapshot carries after them where its run has them: alpha
// (a viscosity switch), then its last pass (state.hpp): dv_dt, du_dt,
// dh_dt (adaptive h) and div_v (a d(div v)/dt switch).
const std::vector<std::string>& restart_columns();

struct Snapshot {
  Scene scene;
  double time = 0.0;
  long step = 0;
  std::string source;                 // "sphtube X.Y.Z"
  std::vector<std::string> history;   // "<ISO-8601 UTC>: <command line>", oldest first
  // Run statistics written by `run` (steps, wall_seconds,
  // ns_per_particle_step, energy_drift, ...), in order, as text.
  std::vector<std::pair<std::string, std::string>> info;
  ParticleState particles;
  // What a restart needs of the last force pass; empty after init. Its
  // scalars are the metadata entries dt_allowed and boundary_force.
  LastPass last_pass;

  std::optional<std::string> info_value(const std::string& key) const;
  void set_info(const std::string& key, const std::string& value);
};

class SnapshotWriter {
 public:
  virtual ~SnapshotWriter() = default;
  void write(const Snapshot& snapshot) { write(snapshot, snapshot.particles, snapshot.last_pass); }
  // The metadata of `header` (its own particles and last pass unread) with
  // particles and a last pass held elsewhere: a running simulation's state
  // is written where it lies, with no copy of it.
  virtual void write(const Snapshot& header, const ParticleState& particles, const LastPass& last_pass) = 0;
  // Finish the output: flush, and for files rename the temporary into place.
  // A writer destroyed without commit() removes its temporary file.
  virtual void commit() = 0;
};

class SnapshotReader {
 public:
  virtual ~SnapshotReader() = default;
  // The next snapshot of the stream, or nullopt at its clean end. Throws
  // InputError (naming file, line and column) on anything malformed.
  virtual std::optional<Snapshot> next() = 0;
};

// How a snapshot stream is written. An empty format means: from the file's
// extension among the plugins found, else CSV; stdout is always CSV unless a
// format that can write to a pipe is named.
struct WriteOptions {
  std::string format;
  std::vector<std::pair<std::string, std::string>> options;  // passed to the plugin ("deflate" = "4")
  // The columns to write, in this order, where a snapshot has them; empty:
  // all. Without all of snapshot_columns() sphtube cannot read it back.
  std::vector<std::string> fields;
};

// Which snapshots of a stream to read: by index (0 is the first) or the one
// whose time is nearest `time`; neither given means all (or, where one is
// needed, the last).
struct SnapshotSelection {
  std::optional<long> index;
  std::optional<double> time;
  bool any() const { return index || time; }
};

// "-" is stdin/stdout. A file is written to a temporary beside it and renamed
// into place by commit(). Every format goes through its plugin.
std::unique_ptr<SnapshotWriter> open_snapshot_writer(const std::string& path, const WriteOptions& options = {});
// An empty format means: from the extension, else the file's first bytes,
// else CSV (always CSV for stdin).
std::unique_ptr<SnapshotReader> open_snapshot_reader(const std::string& path, const std::string& format = "");

// Calls visit with every snapshot of a stream as it is read, or with the one
// selected; throws InputError on a stream without snapshots.
void for_each_snapshot(const std::string& path, const SnapshotSelection& selection,
                       const std::function<void(Snapshot&)>& visit);
// Every snapshot of a stream, or the one selected (at least one, else InputError).
std::vector<Snapshot> read_snapshots(const std::string& path, const SnapshotSelection& selection = {});
// The selected snapshot of a stream, the last by default.
Snapshot read_snapshot(const std::string& path, const SnapshotSelection& selection = {});
// Read every snapshot of a stream (at least one, else InputError).
std::vector<Snapshot> read_all_snapshots(const std::string& path);
// The last snapshot of a stream.
Snapshot read_last_snapshot(const std::string& path);

}  // namespace sphtube
