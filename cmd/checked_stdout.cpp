#include "checked_stdout.hpp"

#include <ext/stdio_sync_filebuf.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace sphtube::cli {
namespace {

int first_error = 0;  // errno of the first failed write, 0 if none

// The cookie stream's write (fopencookie(3)): all of data, or the count
// written before an error, whose cause it keeps.
ssize_t write_stdout(void*, const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(STDOUT_FILENO, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (first_error == 0) first_error = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  return static_cast<ssize_t>(done);
}

}  // namespace

void check_stdout_writes() {
  cookie_io_functions_t io{};
  io.write = write_stdout;
  std::FILE* stream = fopencookie(nullptr, "w", io);
  if (!stream) return;  // out of memory at start: plain stdout still works
  // A terminal sees each line as it is written, as with stdio's stdout.
  if (isatty(STDOUT_FILENO)) std::setvbuf(stream, nullptr, _IOLBF, 0);
  std::fflush(stdout);
  // glibc's stdout is an assignable variable (The GNU C Library manual,
  // "Standard Streams"); std::cout is rebound to it below.
  stdout = stream;
  // Never destroyed: std::cout is flushed at exit after every static object
  // of main's making is gone.
  static auto* const buffer = new __gnu_cxx::stdio_sync_filebuf<char>(stream);
  std::cout.rdbuf(buffer);
}

std::string stdout_problem() {
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && !std::ferror(stdout) && first_error == 0) return "";
  const int cause = first_error != 0 ? first_error : errno;
  return std::string("cannot write <stdout>: ") + std::strerror(cause != 0 ? cause : EIO);
}

}  // namespace sphtube::cli
