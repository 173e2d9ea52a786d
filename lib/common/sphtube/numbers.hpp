// Locale-free number formatting and parsing: std::to_chars and
// std::from_chars ignore the global locale, so "0.5" reads and writes the same
// everywhere. Header-only, since the format plugins use it too and link
// nothing of sphtube.
#pragma once

#include <array>
#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace sphtube {

// Appends the shortest representation that reads back to the same double.
inline void append_double(std::string& out, double value) {
  std::array<char, 32> buffer{};  // the shortest form of a double needs at most 24
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), ec == std::errc() ? end : buffer.data());
}

// Shortest representation that reads back to the same double.
inline std::string format_double(double value) {
  std::string out;
  append_double(out, value);
  return out;
}

// The whole of text as a double (a leading '+' allowed), or nullopt.
inline std::optional<double> parse_double(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace sphtube
