// What every C++ format plugin needs to implement the C ABI: exceptions
// turned into a status and a message at each entry, and the header-only text
// helpers and temporary output file it shares with the core (target
// sphtube_text). Built into each plugin, since a plugin links nothing of
// sphtube.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "sphtube/format_plugin.h"
#include "sphtube/temp_file.hpp"
#include "sphtube/text.hpp"

namespace sphtube_plugin {

using sphtube::append_double;
using sphtube::format_double;
using sphtube::parse_double;
using sphtube::TempFile;

// An error with the status it maps to across the ABI.
class Failure : public std::runtime_error {
 public:
  Failure(sphtube_status status, const std::string& what) : std::runtime_error(what), status_(status) {}
  sphtube_status status() const noexcept { return status_; }

 private:
  sphtube_status status_;
};

[[noreturn]] inline void fail_input(const std::string& what) { throw Failure(SPHTUBE_INPUT_ERROR, what); }
[[noreturn]] inline void fail_io(const std::string& what) { throw Failure(SPHTUBE_IO_ERROR, what); }
[[noreturn]] inline void fail_config(const std::string& what) { throw Failure(SPHTUBE_CONFIG_ERROR, what); }

inline void copy_message(const std::string& what, char* error, std::size_t error_size) noexcept {
  if (!error || error_size == 0) return;
  const std::size_t n = std::min(what.size(), error_size - 1);
  std::memcpy(error, what.data(), n);
  error[n] = '\0';
}

// Runs body (returning a sphtube_status) so that nothing escapes the ABI.
template <class Body>
int guard(char* error, std::size_t error_size, Body&& body) noexcept {
  try {
    return body();
  } catch (const Failure& e) {
    copy_message(e.what(), error, error_size);
    return e.status();
  } catch (const std::system_error& e) {  // TempFile's
    copy_message(e.what(), error, error_size);
    return SPHTUBE_IO_ERROR;
  } catch (const std::bad_alloc&) {
    copy_message("out of memory", error, error_size);
    return SPHTUBE_INTERNAL_ERROR;
  } catch (const std::exception& e) {
    copy_message(e.what(), error, error_size);
    return SPHTUBE_INTERNAL_ERROR;
  } catch (...) {
    copy_message("unknown error in the format plugin", error, error_size);
    return SPHTUBE_INTERNAL_ERROR;
  }
}

// The check a reader applies to each value of a requested field; nullopt if
// the value is acceptable, else the message (without the place).
inline std::optional<std::string> field_value_problem(const sphtube_field_spec& spec, double value) {
  if (!std::isfinite(value)) return "'" + format_double(value) + "' is not finite";
  if ((spec.flags & SPHTUBE_FIELD_POSITIVE) && !(value > 0.0))
    return std::string(spec.name) + " must be > 0, got " + format_double(value);
  if ((spec.flags & SPHTUBE_FIELD_NON_NEGATIVE) && !(value >= 0.0))
    return std::string(spec.name) + " must be >= 0, got " + format_double(value);
  return std::nullopt;
}

// The ABI's function pointers for a format whose Writer is constructed from
// (path, options, n_options) and whose Reader from (path, field specs) and
// has bool next(sphtube_snapshot&): each entry is a noexcept trampoline.
template <class Writer, class Reader>
struct Entries {
  static int open_writer(const char* path, const sphtube_option* options, std::size_t n_options,
                         sphtube_writer** out, char* error, std::size_t error_size) noexcept {
    return guard(error, error_size, [&] {
      *out = reinterpret_cast<sphtube_writer*>(new Writer(path, options, n_options));
      return SPHTUBE_OK;
    });
  }
  static int write(sphtube_writer* writer, const sphtube_snapshot* snapshot, char* error,
                   std::size_t error_size) noexcept {
    return guard(error, error_size, [&] {
      reinterpret_cast<Writer*>(writer)->write(*snapshot);
      return SPHTUBE_OK;
    });
  }
  static int commit(sphtube_writer* writer, char* error, std::size_t error_size) noexcept {
    return guard(error, error_size, [&] {
      reinterpret_cast<Writer*>(writer)->commit();
      return SPHTUBE_OK;
    });
  }
  static void close_writer(sphtube_writer* writer) noexcept { delete reinterpret_cast<Writer*>(writer); }
  static int open_reader(const char* path, const sphtube_field_spec* fields, std::size_t n_fields,
                         sphtube_reader** out, char* error, std::size_t error_size) noexcept {
    return guard(error, error_size, [&] {
      *out = reinterpret_cast<sphtube_reader*>(new Reader(path, {fields, fields + n_fields}));
      return SPHTUBE_OK;
    });
  }
  static int read(sphtube_reader* reader, sphtube_snapshot* out, char* error, std::size_t error_size) noexcept {
    return guard(error, error_size,
                 [&] { return reinterpret_cast<Reader*>(reader)->next(*out) ? SPHTUBE_OK : SPHTUBE_END; });
  }
  static void close_reader(sphtube_reader* reader) noexcept { delete reinterpret_cast<Reader*>(reader); }
};

// The format struct of a plugin built from Entries<Writer, Reader>.
template <class Writer, class Reader>
constexpr sphtube_format_api make_api(const char* name, const char* summary, const char* const* extensions,
                                      std::uint32_t capabilities, int (*probe)(const unsigned char*, std::size_t)) {
  using E = Entries<Writer, Reader>;
  return {SPHTUBE_FORMAT_ABI_VERSION, sizeof(sphtube_format_api), name, SPHTUBE_PLUGIN_VERSION, summary,
          extensions, capabilities, probe, E::open_writer, E::write, E::commit, E::close_writer,
          E::open_reader, E::read, E::close_reader};
}

}  // namespace sphtube_plugin
