// stdout whose write errors are not lost (docs/INTERFACES.md, Command line):
// stdio forgets why a buffered write failed, and a command that never
// checks would exit 0 with its output gone (stdout on a full disk, or
// /dev/full). Every writer of stdout, std::cout, printf and the plugins'
// fwrite alike, goes through it.
#pragma once

#include <string>

namespace sphtube::cli {

// Points stdout (and std::cout, which writes through it) at a stream that
// remembers the cause of the first failed write. Called once, first in main.
void check_stdout_writes();

// Flushes stdout: "" if everything reached the file, else
// "cannot write <stdout>: <cause>".
std::string stdout_problem();

}  // namespace sphtube::cli
