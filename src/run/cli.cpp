#include "granwave/run/cli.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/run/progress.hpp"
#include "granwave/run/simulation.hpp"

namespace granwave {

namespace {

constexpr int kOk = 0, kRuntimeFailure = 1, kBadInput = 2;

const char* kMainHelp =
    "usage: granwave SUBCOMMAND [options]\n"
    "\n"
    "subcommands:\n"
    "  run INPUT.toml   build, excite, integrate and record a wave run\n"
    "\n"
    "`granwave SUBCOMMAND --help` describes each. Exit status: 0 success, 2 bad input or\n"
    "usage, 1 runtime failure.\n";

const char* kRunHelp =
    "usage: granwave run INPUT.toml [--out FILE.h5] [--set key=value]... [--resume]\n"
    "\n"
    "Builds the packing of INPUT.toml, relaxes it if [relax] asks, excites the wave and\n"
    "integrates for run.duration, recording per-layer signals to the HDF5 run file.\n"
    "\n"
    "  --out FILE.h5      output file (overrides output.file)\n"
    "  --set key=value    override any input key by its dotted path, value read as TOML\n"
    "                     (a bare word is a string); repeatable\n"
    "  --resume           continue the run file from its last checkpoint (written every\n"
    "                     output.checkpoint_every samples) up to run.duration; the input\n"
    "                     may differ only in run.duration and [output]\n"
    "  --help             this text\n";

struct UsageError {
  std::string message;
};

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct RunArguments {
  std::string input;
  std::vector<std::string> overrides;
  bool help = false;
  bool resume = false;
};

RunArguments parse_run_arguments(int argc, char** argv) {
  RunArguments args;
  std::string out;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* option) -> std::string {
      if (k + 1 >= argc) throw UsageError{std::string(option) + " needs a value"};
      return argv[++k];
    };
    if (a == "--help" || a == "-h") {
      args.help = true;
    } else if (a == "--resume") {
      args.resume = true;
    } else if (a == "--set") {
      args.overrides.push_back(value("--set"));
    } else if (a.rfind("--set=", 0) == 0) {
      args.overrides.push_back(a.substr(6));
    } else if (a == "--out") {
      out = value("--out");
    } else if (a.rfind("--out=", 0) == 0) {
      out = a.substr(6);
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option '" + a + "'"};
    } else if (args.input.empty()) {
      args.input = a;
    } else {
      throw UsageError{"more than one input file ('" + args.input + "', '" + a + "')"};
    }
  }
  if (!out.empty()) args.overrides.push_back("output.file=" + toml_string(out));
  if (!args.help && args.input.empty()) throw UsageError{"run needs an INPUT.toml"};
  return args;
}

int run_subcommand(int argc, char** argv, Communicator& communicator) {
  const RunArguments args = parse_run_arguments(argc, argv);
  if (args.help) {
    if (communicator.rank() == 0) std::fputs(kRunHelp, stdout);
    return kOk;
  }
  const Input input = load_input(args.input, args.overrides);
  Simulation simulation(input, communicator);
  const bool talk = communicator.rank() == 0;
  ProgressLine line(stderr);
  const long particles = static_cast<long>(simulation.particle_count());
  Simulation::ProgressFn progress;
  if (talk && input.output.progress)
    progress = [&](long step, long steps, double wall) {
      line.update(step, steps, wall, particles);
    };
  simulation.run(input.output.file, progress, args.resume);
  line.finish();
  if (talk) {
    const auto& ts = simulation.time_step();
    std::printf("granwave: wrote %s (%ld samples, %ld particles, %ld steps of %.4g s)\n",
                input.output.file.c_str(), ts.steps / ts.steps_per_sample + 1, particles, ts.steps,
                ts.dt);
    std::printf("granwave: %.4g particle-steps per second\n", simulation.last_speed());
  }
  return kOk;
}

}  // namespace

int cli_main(int argc, char** argv, Communicator& communicator) {
  const bool talk = communicator.rank() == 0;
  try {
    if (argc < 2) throw UsageError{"missing SUBCOMMAND"};
    const std::string sub = argv[1];
    if (sub == "--help" || sub == "-h" || sub == "help") {
      if (talk) std::fputs(kMainHelp, stdout);
      return kOk;
    }
    if (sub == "--version") {
      if (talk) std::printf("granwave %s\n", GRANWAVE_VERSION);
      return kOk;
    }
    if (sub == "run") return run_subcommand(argc, argv, communicator);
    throw UsageError{"unknown subcommand '" + sub + "'"};
  } catch (const UsageError& e) {
    // Usage and input are read alike on every rank, so every rank ends here.
    if (talk) std::fprintf(stderr, "granwave: usage error: %s\n\n%s", e.message.c_str(), kMainHelp);
    return kBadInput;
  } catch (const InputError& e) {
    if (talk) std::fprintf(stderr, "granwave: input error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granwave: runtime failure (rank %d): %s\n", communicator.rank(),
                 e.what());
    communicator.abort(kRuntimeFailure);
    return kRuntimeFailure;
  }
}

}  // namespace granwave
