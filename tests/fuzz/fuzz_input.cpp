// libFuzzer target: TOML bytes through load_input, the path `granwave run IN.toml` reads its
// input by. An InputError (bad input, exit 2) is the expected outcome of most inputs; any
// other exception escapes to libFuzzer, which reports it like a crash, since it would
// reach main as a "runtime failure" (exit 1) for what is only a bad input file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "granwave/config/input.hpp"

namespace {

// One file per fuzzing process, rewritten for every input (tmpfs when there is one).
std::string scratch_path() {
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(dir) + "/granwave-fuzz-input-" + std::to_string(getpid()) + ".toml";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = scratch_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const granwave::Input input = granwave::load_input(path);
    // What a run stores and later reads back: the re-serialised text, as --resume compares
    // it and `granwave analyze` takes its [analysis] settings from it.
    granwave::trajectory_differences(input.toml_text, input.toml_text);
    granwave::load_analysis_settings(input.toml_text, path, {});
  } catch (const granwave::InputError&) {
  }
  return 0;
}
