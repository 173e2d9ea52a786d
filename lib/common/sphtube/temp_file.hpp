// An output file that never looks whole before it is (docs/INTERFACES.md,
// Output files), and never replaces what is not a file:
// - a missing path or a regular file gets a temporary file beside it,
//   renamed into place by commit(); destroyed without commit(), the
//   temporary removes itself;
// - a symbolic link is followed: the file it names is replaced, the link
//   stays (as `>` in a shell writes through it);
// - a character device, FIFO or any other file that is not regular
//   (/dev/null, a named pipe, a terminal) is opened and written directly:
//   renaming over it would replace a device node or a FIFO with a plain
//   file, and its reader would wait forever;
// - /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N are the
//   process's own descriptor N, duplicated, as bash treats them, so
//   `-o /dev/stdout >> log` appends to log instead of replacing it.
// TempFile::scratch is a temporary file and nothing else (plot-data's copy
// of stdin). Header-only, for the format plugins and the commands alike;
// failures throw std::system_error (a plugin reports it as an I/O error).
#pragma once

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace sphtube {

class TempFile {
 public:
  explicit TempFile(const std::string& target) : target_(target) {
    if (const auto fd = own_descriptor(target)) {
      fd_ = ::fcntl(*fd, F_DUPFD_CLOEXEC, 0);
      if (fd_ < 0) fail("cannot write '" + target + "'");
      path_ = target;
      renames_ = false;
      return;
    }
    struct stat info {};
    if (::stat(target.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
      fd_ = ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd_ < 0) fail("cannot open '" + target + "'");
      path_ = target;
      renames_ = false;
      return;
    }
    target_ = followed(target);
    std::string pattern = target_ + ".tmp.XXXXXX";
    fd_ = mkstemp(pattern.data());
    if (fd_ < 0) fail("cannot create a temporary file beside '" + target_ + "'");
    path_ = pattern;
    // mkstemp makes the file private (0600); the output gets the permissions
    // of the file it replaces, else those any new file gets, 0666 less the
    // umask (read by setting it).
    mode_t mode = 0;
    if (::stat(target_.c_str(), &info) == 0) {
      mode = info.st_mode & kPermissionBits;
    } else {
      const mode_t mask = umask(0);
      umask(mask);
      mode = kNewFileMode & ~mask;
    }
    if (fchmod(fd_, mode) != 0) fail("cannot set the permissions of '" + path_ + "'");
  }
  // A scratch file "<prefix>.tmp.XXXXXX", removed when destroyed.
  static TempFile scratch(const std::string& prefix) { return TempFile(prefix, ScratchTag{}); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    close_fd();
    if (renames_ && !committed_) ::unlink(path_.c_str());
  }
  // The file being written: the temporary, or the target itself when it is
  // written directly.
  const std::string& path() const noexcept { return path_; }
  // Whether commit() renames a temporary into place; false for a device,
  // FIFO or the process's own descriptor, which are written directly (and
  // cannot be fsync'ed).
  bool renames() const noexcept { return renames_; }
  // Hands the descriptor over (to a stdio FILE); the caller closes it.
  int take_fd() noexcept { return std::exchange(fd_, -1); }
  // Closes a stdio stream over the descriptor (take_fd()): flushed, and
  // synced when commit() renames (so that the data is on disk before the
  // name is; a device or FIFO cannot be synced, EINVAL). false, errno that
  // of the first step that failed, if any did; the stream is closed either way.
  bool close_stream(std::FILE* file) const noexcept {
    const bool ok = std::fflush(file) == 0 && (!renames_ || ::fsync(::fileno(file)) == 0);
    const int error = errno;
    const bool closed = std::fclose(file) == 0;
    if (!ok) errno = error;
    return ok && closed;
  }
  // For a library that opens the file by name itself.
  void close_fd() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // Writes all of text through the descriptor and closes it.
  void write_all(const std::string& text) {
    if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
      fail("cannot write '" + path_ + "'");
    if (::close(std::exchange(fd_, -1)) != 0) fail("cannot write '" + path_ + "'");
  }
  void commit() {
    if (renames_ && std::rename(path_.c_str(), target_.c_str()) != 0)
      fail("cannot rename '" + path_ + "' to '" + target_ + "'");
    committed_ = true;
  }

 private:
  struct ScratchTag {};
  TempFile(const std::string& prefix, ScratchTag) : target_(prefix) {
    std::string pattern = prefix + ".tmp.XXXXXX";
    fd_ = mkstemp(pattern.data());
    if (fd_ < 0) fail("cannot create a temporary file '" + pattern + "'");
    path_ = pattern;
  }

  static constexpr mode_t kNewFileMode = 0666;
  static constexpr mode_t kPermissionBits = 07777;
  // Links followed before giving up, as the kernel's own limit (MAXSYMLINKS
  // in Linux's fs/namei.c).
  static constexpr int kMaxLinks = 40;

  // The descriptor a name stands for in bash's redirections (bash(1),
  // REDIRECTION): /dev/stdout, /dev/stderr, /dev/fd/N; and /proc/self/fd/N.
  static std::optional<int> own_descriptor(std::string_view path) {
    if (path == "/dev/stdout") return STDOUT_FILENO;
    if (path == "/dev/stderr") return STDERR_FILENO;
    for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
      if (path.substr(0, prefix.size()) != prefix) continue;
      const std::string_view number = path.substr(prefix.size());
      int fd = -1;
      const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), fd);
      if (ec == std::errc() && end == number.data() + number.size() && fd >= 0) return fd;
    }
    return std::nullopt;
  }

  // The path at the end of target's chain of symbolic links (target itself
  // if it is none); the final name may be missing (a dangling link).
  static std::string followed(const std::string& target) {
    std::string path = target;
    for (int hop = 0; hop < kMaxLinks; ++hop) {
      struct stat info {};
      if (::lstat(path.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return path;
      char link[PATH_MAX];
      const ssize_t length = ::readlink(path.c_str(), link, sizeof link);
      if (length < 0 || length == static_cast<ssize_t>(sizeof link)) fail("cannot read the link '" + path + "'");
      const std::string next(link, static_cast<std::size_t>(length));
      const auto slash = path.rfind('/');
      path = next[0] == '/' || slash == std::string::npos ? next : path.substr(0, slash + 1) + next;
    }
    errno = ELOOP;
    fail("cannot follow '" + target + "'");
  }

  // "what: <strerror(errno)>"
  [[noreturn]] static void fail(const std::string& what) {
    throw std::system_error(errno, std::generic_category(), what);
  }
  std::string target_, path_;
  int fd_ = -1;
  bool renames_ = true;
  bool committed_ = false;
};

}  // namespace sphtube
