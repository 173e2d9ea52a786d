// The CSV snapshot stream (docs/INTERFACES.md, CSV) behind the format ABI: '#'
// metadata lines, one header line, one row per particle; snapshots separated
// by two blank lines (gnuplot's `index`). Numbers in shortest round-trip form.
// The output is byte for byte what the core wrote before the formats became
// plugins (tests/data/golden-*.csv).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "plugin_support.hpp"
#include "sphtube/block_lines.hpp"

using namespace sphtube_plugin;
using sphtube::BlockLines;
using sphtube::CsvHeader;
using sphtube::TextError;

namespace {

constexpr const char* kMagic = "sphtube-snapshot";
constexpr const char* kFormatVersion = "1";  // of the CSV layout, on its first line
constexpr std::size_t kMaxParticles = 1'000'000'000'000;  // a count beyond this is a typo, not a run
// Rows reserved ahead of reading them where the input cannot vouch for its
// count (a pipe, or a file too short to hold the rows it declares): the
// columns grow with the rows the stream really has, never with the count its
// metadata claims (a 10 kB file that says 10^8 particles must not take
// gigabytes before it is found short).
constexpr std::size_t kRowsReserved = 1 << 16;

// The text of a stream, gathered in a block and handed to its FILE a block
// at a time: a snapshot of 10^6 particles is about 140 MB of text, which
// need not be held whole, and numbers go straight from std::to_chars into
// the block, with no string per value or per row.
class BlockOutput {
 public:
  // Bytes gathered before each fwrite: large enough that the calls cost
  // nothing, small beside a snapshot.
  static constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
  // Room for one number: the shortest round-trip form of a double is at most
  // 24 characters ("-2.2250738585072014e-308").
  static constexpr std::size_t kNumberBytes = 32;

  // Not zero-filled: a small snapshot touches only the pages it fills.
  BlockOutput() : size_(kBlockBytes), block_(new char[size_]) {}
  // Where the blocks go, and the name its errors give ("<stdout>" or the path).
  void attach(std::FILE* file, std::string name) {
    file_ = file;
    name_ = std::move(name);
  }

  void put(std::string_view text) {
    if (text.size() > size_ - used_) {
      flush_block();
      if (text.size() > size_) return put_through(text);
    }
    std::memcpy(block_.get() + used_, text.data(), text.size());
    used_ += text.size();
  }
  // "# key = value\n"
  void put_meta(std::string_view key, std::string_view value) {
    put("# ");
    put(key);
    put(" = ");
    put(value);
    put("\n");
  }
  // One line per particle: prefix, then the fields' values, each after a
  // comma but the first when prefix is empty.
  void put_rows(const sphtube_snapshot& s, std::string_view prefix) {
    const std::size_t row_bytes = prefix.size() + s.n_fields * (kNumberBytes + 1) + 1;
    if (row_bytes > size_) {
      flush_block();
      size_ = row_bytes;
      block_.reset(new char[size_]);
    }
    for (std::size_t i = 0; i < s.n_particles; ++i) {
      if (row_bytes > size_ - used_) flush_block();
      char* at = block_.get() + used_;
      std::memcpy(at, prefix.data(), prefix.size());
      at += prefix.size();
      for (std::size_t c = 0; c < s.n_fields; ++c) {
        if (c || !prefix.empty()) *at++ = ',';
        const auto [end, ec] = std::to_chars(at, at + kNumberBytes, s.fields[c].values[i]);
        if (ec == std::errc()) at = end;  // as append_double: nothing if it could not
      }
      *at++ = '\n';
      used_ = static_cast<std::size_t>(at - block_.get());
    }
  }
  // Everything gathered so far, on its way to the reader (a pipe's reader
  // sees each snapshot when it is written).
  void flush() {
    flush_block();
    if (std::fflush(file_) != 0) fail();
  }

 private:
  void flush_block() {
    if (used_ > 0 && std::fwrite(block_.get(), 1, used_, file_) != used_) fail();
    used_ = 0;
  }
  void put_through(std::string_view text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail();
  }
  [[noreturn]] void fail() const { fail_io("cannot write " + name_ + ": " + std::strerror(errno)); }

  std::size_t size_;
  std::unique_ptr<char[]> block_;
  std::size_t used_ = 0;
  std::FILE* file_ = nullptr;
  std::string name_;
};

void put_snapshot(BlockOutput& out, const sphtube_snapshot& s) {
  out.put("# ");
  out.put(kMagic);
  out.put(" ");
  out.put(kFormatVersion);
  out.put("\n");
  for (std::size_t k = 0; k < s.n_meta; ++k) out.put_meta(s.meta[k].key, s.meta[k].value);
  for (std::size_t c = 0; c < s.n_fields; ++c) {
    if (c) out.put(",");
    out.put(s.fields[c].name);
  }
  out.put("\n");
  out.put_rows(s, "");
}

// The tidy table (option tidy = 1): one header for every snapshot, time and
// step as its first columns, and the run-wide metadata (source, history,
// scene) once above it; what varies from snapshot to snapshot otherwise
// (the run statistics) is left out. One pandas.read_csv(f, comment='#')
// loads it; sphtube reads snapshot streams, not tables.
constexpr const char* kTableMagic = "sphtube-table";

void put_table_head(BlockOutput& out, const sphtube_snapshot& s) {
  out.put("# ");
  out.put(kTableMagic);
  out.put(" ");
  out.put(kFormatVersion);
  out.put("\n");
  for (std::size_t k = 0; k < s.n_meta; ++k) {
    const int kind = s.meta[k].kind;
    if (kind == SPHTUBE_META_SOURCE || kind == SPHTUBE_META_HISTORY || kind == SPHTUBE_META_SCENE)
      out.put_meta(s.meta[k].key, s.meta[k].value);
  }
  out.put("time,step");
  for (std::size_t c = 0; c < s.n_fields; ++c) {
    out.put(",");
    out.put(s.fields[c].name);
  }
  out.put("\n");
}

void put_table_rows(BlockOutput& out, const sphtube_snapshot& s) {
  std::string time = "0", step = "0";
  for (std::size_t k = 0; k < s.n_meta; ++k) {
    if (s.meta[k].kind == SPHTUBE_META_TIME) time = s.meta[k].value;
    if (s.meta[k].kind == SPHTUBE_META_STEP) step = s.meta[k].value;
  }
  out.put_rows(s, time + "," + step);
}

std::string field_names(const sphtube_snapshot& s) {
  std::string out;
  for (std::size_t c = 0; c < s.n_fields; ++c) out += std::string(s.fields[c].name) + ",";
  return out;
}

class Writer {
 public:
  Writer(const std::string& path, const sphtube_option* options, std::size_t n_options) : path_(path) {
    for (std::size_t k = 0; k < n_options; ++k) {
      const std::string key = options[k].key, value = options[k].value;
      if (key != "tidy") fail_config("the csv format takes no option '" + key + "' (it knows: tidy)");
      if (value != "0" && value != "1") fail_config("tidy: '" + value + "' is not 0 or 1");
      tidy_ = value == "1";
    }
    if (path_ == "-") {
      out_.attach(stdout, "<stdout>");
      return;
    }
    temp_.emplace(path_);
    file_ = fdopen(temp_->take_fd(), "w");
    if (!file_) fail_io("cannot open '" + temp_->path() + "': " + std::strerror(errno));
    out_.attach(file_, "'" + path_ + "'");
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() {
    if (file_) std::fclose(file_);
  }
  void write(const sphtube_snapshot& snapshot) {
    if (!tidy_) {
      if (count_) out_.put("\n\n");
      put_snapshot(out_, snapshot);
    } else {
      if (count_ == 0) {
        columns_ = field_names(snapshot);
        put_table_head(out_, snapshot);
      } else if (field_names(snapshot) != columns_) {
        fail_config("a tidy table has one set of columns: snapshot " + std::to_string(count_) + " has " +
                    field_names(snapshot) + " not " + columns_);
      }
      put_table_rows(out_, snapshot);
    }
    out_.flush();
    ++count_;
  }
  void commit() {
    if (!file_) {
      if (std::fflush(stdout) != 0) fail_io(std::string("cannot write <stdout>: ") + std::strerror(errno));
      return;
    }
    if (!temp_->close_stream(std::exchange(file_, nullptr)))
      fail_io("cannot write '" + path_ + "': " + std::strerror(errno));
    temp_->commit();
  }

 private:
  std::string path_;
  std::optional<TempFile> temp_;
  std::FILE* file_ = nullptr;
  std::size_t count_ = 0;
  bool tidy_ = false;
  std::string columns_;  // of a tidy table's first snapshot
  BlockOutput out_;
};

class Reader {
 public:
  Reader(const std::string& path, std::vector<sphtube_field_spec> specs)
      : name_(path == "-" ? "<stdin>" : path), specs_(std::move(specs)) {
    for (const auto& spec : specs_) {
      spec_names_.emplace_back(spec.name);
      optional_.push_back((spec.flags & SPHTUBE_FIELD_OPTIONAL) != 0);
    }
    if (path == "-") {
      lines_.emplace(STDIN_FILENO);
      return;
    }
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) fail_io("cannot open '" + path + "': " + std::strerror(errno));
    lines_.emplace(fd_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() {
    if (fd_ >= 0) ::close(fd_);
  }

  // Fills out (pointing into this reader's storage); false at the clean end.
  bool next(sphtube_snapshot& out) {
    try {
      return read_snapshot(out);
    } catch (const TextError& e) {
      if (e.column() == 0) fail(e.what());
      fail_at(e.column(), e.what());
    }
  }

 private:
  bool read_snapshot(sphtube_snapshot& out) {
    std::string_view line;
    // Blank lines separate snapshots.
    do {
      if (!read_line(line)) {
        columns_ = {};  // nothing points into them any more
        return false;
      }
    } while (line.empty());
    expect_magic(line);

    keys_.clear();
    values_.clear();
    meta_lines_.clear();
    std::optional<std::size_t> count;
    while (true) {
      if (!read_line(line)) fail("truncated stream: metadata without a header line");
      if (line.empty() || line[0] != '#') break;
      const auto meta = sphtube::split_key_value(line.substr(1));
      if (line.size() < 2 || line[1] != ' ' || !meta || meta->first.empty())
        fail("malformed metadata line (expected '# key = value'): '" + std::string(line) + "'");
      // A NUL would cut the value short at the C ABI, and a carriage return
      // is dropped at the end of a line: neither would read back the same.
      if (const auto at = line.find_first_of(std::string_view("\r\0", 2)); at != std::string_view::npos)
        fail_at(at + 1,
                std::string("a metadata line cannot hold a ") + (line[at] == '\r' ? "carriage return" : "NUL byte"));
      keys_.emplace_back(meta->first.substr(1));
      values_.emplace_back(meta->second);
      meta_lines_.push_back(lines_->number());
      if (keys_.back() == "particles") count = parse_count(values_.back(), "particles");
    }
    if (!count) fail("metadata has no 'particles' count");
    const std::size_t header_line = lines_->number();

    // Header: the requested columns, in any order; no unknown or repeated ones.
    const CsvHeader header(line, spec_names_, optional_);
    std::vector<double> row(header.size());
    // The storage of the snapshot before: the host has copied it.
    columns_.assign(specs_.size(), {});
    std::size_t capacity = 0;
    for (std::size_t i = 0; i < *count; ++i) {
      if (!read_line(line) || line.empty())
        fail("truncated stream: " + std::to_string(i) + " of " + std::to_string(*count) + " particle rows");
      if (i == capacity) {
        capacity = rows_to_reserve(*count, capacity, header.size());
        for (std::size_t r = 0; r < specs_.size(); ++r)
          if (header.has(r)) columns_[r].reserve(capacity);
      }
      sphtube::parse_csv_row(line, row);
      for (std::size_t r = 0; r < specs_.size(); ++r) {
        if (!header.has(r)) continue;
        const auto column = header.column(r);
        const double value = row[column];
        if (!acceptable(specs_[r], value)) fail_at(column + 1, *field_value_problem(specs_[r], value));
        columns_[r].push_back(value);
      }
    }
    // After the rows: the end of the stream or a blank separator.
    if (!lines_->at_end_or_blank())
      fail("more rows than the " + std::to_string(*count) + " particles the metadata declares (line " +
           std::to_string(lines_->number() + 1) + ")");

    meta_.clear();
    for (std::size_t k = 0; k < keys_.size(); ++k)
      meta_.push_back({keys_[k].c_str(), values_[k].c_str(), SPHTUBE_META_UNKNOWN, meta_lines_[k]});
    fields_.clear();
    for (std::size_t r = 0; r < specs_.size(); ++r)
      fields_.push_back({specs_[r].name, header.has(r) ? columns_[r].data() : nullptr});
    out = {name_.c_str(), header_line, meta_.data(), meta_.size(), *count, fields_.data(), fields_.size()};
    return true;
  }

  // The rows to make room for, with `capacity` of the `count` declared
  // filled: all of them at once where the rest of a regular file could hold
  // them (a row is at least a character and a separator per field), so the
  // columns are never copied as they grow; else (a pipe, or a file too short
  // for its count) as the rows arrive, doubling, and never more than count.
  std::size_t rows_to_reserve(std::size_t count, std::size_t capacity, std::size_t fields) const {
    const std::size_t min_row_bytes = 2 * std::max<std::size_t>(fields, 1);
    if (const auto left = lines_->bytes_left(); capacity == 0 && left && count <= *left / min_row_bytes)
      return count;
    return std::min(count, std::max(kRowsReserved, 2 * capacity));
  }

  // field_value_problem(spec, value) is nullopt, without making a string.
  static bool acceptable(const sphtube_field_spec& spec, double value) {
    return std::isfinite(value) && (!(spec.flags & SPHTUBE_FIELD_POSITIVE) || value > 0.0) &&
           (!(spec.flags & SPHTUBE_FIELD_NON_NEGATIVE) || value >= 0.0);
  }

  bool read_line(std::string_view& line) {
    if (!lines_->next(line)) {
      if (lines_->failed()) fail_io("cannot read '" + name_ + "'");
      return false;
    }
    if (lines_->unterminated()) fail("truncated stream: the last line has no end of line");
    return true;
  }

  void expect_magic(std::string_view line) {
    const std::string prefix = "# " + std::string(kMagic) + " ";
    if (line.substr(0, prefix.size()) != prefix)
      fail("not a sphtube snapshot (expected '# " + std::string(kMagic) + " " + kFormatVersion + "', got '" +
           std::string(line.substr(0, 40)) + "')");
    const std::string_view version = line.substr(prefix.size());
    if (version != kFormatVersion)
      fail("unknown snapshot format version '" + std::string(version) + "' (this sphtube reads version " +
           kFormatVersion + ")");
  }

  std::size_t parse_count(const std::string& value, const std::string& key) {
    const auto number = parse_double(value);
    if (!number || *number < 0 || *number != std::floor(*number) || *number > static_cast<double>(kMaxParticles))
      fail(key + ": '" + value + "' is not a whole number >= 0");
    return static_cast<std::size_t>(*number);
  }

  [[noreturn]] void fail(const std::string& what) const {
    fail_input(name_ + ":" + std::to_string(lines_->number()) + ": " + what);
  }
  [[noreturn]] void fail_at(std::size_t column, const std::string& what) const {
    fail_input(name_ + ":" + std::to_string(lines_->number()) + ":" + std::to_string(column) + ": " + what);
  }

  std::string name_;
  std::vector<sphtube_field_spec> specs_;
  std::vector<std::string> spec_names_;
  std::vector<bool> optional_;
  int fd_ = -1;  // of a named file; stdin is not closed
  std::optional<BlockLines> lines_;
  // The storage the last snapshot handed out points into.
  std::vector<std::string> keys_, values_;
  std::vector<std::size_t> meta_lines_;
  std::vector<sphtube_meta> meta_;
  std::vector<std::vector<double>> columns_;
  std::vector<sphtube_field> fields_;
};

int probe(const unsigned char* head, std::size_t n) {
  const std::string prefix = "# " + std::string(kMagic) + " ";
  return n >= prefix.size() && std::memcmp(head, prefix.data(), prefix.size()) == 0;
}

const char* const kExtensions[] = {"csv", nullptr};

const sphtube_format_api kApi = make_api<Writer, Reader>(
    "csv",
    "sphtube CSV snapshot stream ('#' metadata, header, rows; gnuplot and pandas read it)",
    kExtensions, SPHTUBE_CAN_WRITE | SPHTUBE_CAN_READ | SPHTUBE_CAN_WRITE_PIPE | SPHTUBE_CAN_READ_PIPE, probe);

}  // namespace

extern "C" __attribute__((visibility("default"))) const sphtube_format_api* sphtube_format_v1(void) { return &kApi; }
