// Runs the real sphtube binary through a shell, in a scratch directory.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sphtube::test {

struct ShellResult {
  int status = -1;  // exit code
  std::string out, err;
};

class Scratch {
 public:
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "sphtube-cli-XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
  }
  ~Scratch() { std::filesystem::remove_all(dir_); }
  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  const std::filesystem::path& dir() const { return dir_; }

  // `command` with SPHTUBE standing for the binary (SPHTUBE_X stays), run in the directory.
  ShellResult sh(const std::string& command) const {
    std::string expanded = command;
    // Not in SPHTUBE_PLUGIN_PATH and other variables.
    const std::string word = "SPHTUBE";
    for (std::size_t at = 0; (at = expanded.find(word, at)) != std::string::npos;) {
      if (at + word.size() < expanded.size() && expanded[at + word.size()] == '_') {
        at += word.size();
        continue;
      }
      expanded.replace(at, word.size(), SPHTUBE_BINARY);
      at += std::string(SPHTUBE_BINARY).size();
    }
    const auto out = path(".stdout"), err = path(".stderr");
    const std::string full = "cd '" + dir_.string() + "' && (" + expanded + ") >'" + out.string() + "' 2>'" +
                             err.string() + "' </dev/null";
    const int raw = std::system(full.c_str());
    ShellResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read(out);
    r.err = read(err);
    return r;
  }

  static std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  bool exists(const std::string& name) const { return std::filesystem::exists(path(name)); }

 private:
  std::filesystem::path dir_;
};

// Lines in text (its newlines), and whether text holds part: what the CLI
// tests ask of a command's output.
inline std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace sphtube::test
