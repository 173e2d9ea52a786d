// libFuzzer target: a CSV snapshot stream, read as every command reads one
// (the host's format choice, the csv plugin through the C ABI, the host's
// checks of the metadata and the particles). A finding is a crash, a
// sanitizer report, an error that does not name the file, or a stream that
// reads but does not survive a round trip.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sphtube::fuzz::ScratchFile input("csv");
  input.write(data, size);
  sphtube::fuzz::read_snapshot_file(input.path());
  return 0;
}
