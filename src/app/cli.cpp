#include "granwave/app/cli.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "granwave/config/input.hpp"

namespace granwave {

namespace {

std::string main_help(std::span<const Subcommand> subcommands) {
  std::string help = "usage: granwave SUBCOMMAND [options]\n\nsubcommands:\n";
  // A summary is "ARGS   what it does": usage on one line, what it does under it.
  for (const Subcommand& s : subcommands) {
    const std::string summary = s.summary;
    const auto gap = summary.find("  ");
    const auto what = gap == std::string::npos ? gap : summary.find_first_not_of(' ', gap);
    help += "  " + std::string(s.name) + " " + summary.substr(0, gap) + "\n";
    if (what != std::string::npos) help += "      " + summary.substr(what) + "\n";
  }
  help +=
      "\n`granwave SUBCOMMAND --help` describes each. Exit status: 0 success, 2 bad input or\n"
      "usage, 1 runtime failure.\n";
  return help;
}

// How long a rank that met a bad input waits for the others to end too: they read the
// same input at about the same time, so a rank that is not there by then never comes.
constexpr double kFailureAgreementSeconds = 10.0;

// Ends every rank of the job with `status` after this rank's message (with its rank, as
// the others may have said nothing); returns only on a single process.
void end_job(Communicator& communicator, int status, const char* what, const char* message) {
  std::fprintf(stderr, "granwave: %s (rank %d): %s\n", what, communicator.rank(), message);
  std::fflush(stderr);
  communicator.abort(status);
}

int dispatch(int argc, char** argv, Communicator& communicator,
             std::span<const Subcommand> subcommands) {
  const bool talk = communicator.rank() == 0;
  if (argc < 2) throw UsageError{"missing SUBCOMMAND"};
  const std::string sub = argv[1];
  if (sub == "--help" || sub == "-h" || sub == "help") {
    if (talk) std::fputs(main_help(subcommands).c_str(), stdout);
    return kExitOk;
  }
  if (sub == "--version") {
    if (talk) std::printf("granwave %s\n", GRANWAVE_VERSION);
    return kExitOk;
  }
  for (const Subcommand& s : subcommands)
    if (sub == s.name) return s.main(argc, argv, communicator);
  throw UsageError{"unknown subcommand '" + sub + "'"};
}

}  // namespace

int parse_positive_int(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 1 || value > 1000000)
    throw UsageError{option + " needs a positive integer, not '" + text + "'"};
  return static_cast<int>(value);
}

RealizationArguments parse_realization_arguments(const CommonArguments& args, int job_ranks,
                                                 const std::string& name) {
  RealizationArguments out;
  for (const auto& [option, value] : args.valued) {
    if (option == "--realizations") out.realizations = parse_positive_int(option, value);
    if (option == "--ranks-per-realization")
      out.ranks_per_realization = parse_positive_int(option, value);
  }
  if (out.realizations == 0) throw UsageError{name + " needs --realizations R"};
  if (job_ranks % out.ranks_per_realization != 0)
    throw UsageError{"--ranks-per-realization " + std::to_string(out.ranks_per_realization) +
                     " does not divide the " + std::to_string(job_ranks) + " ranks of the job"};
  return out;
}

bool has_flag(const CommonArguments& args, const std::string& flag) {
  return std::find(args.flags.begin(), args.flags.end(), flag) != args.flags.end();
}

CommonArguments parse_common_arguments(int argc, char** argv,
                                       std::span<const char* const> extra_flags,
                                       std::span<const char* const> extra_valued) {
  CommonArguments args;
  auto listed = [](std::span<const char* const> names, const std::string& a) {
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return a == n; });
  };
  for (int k = 2; k < argc; ++k) {
    std::string a = argv[k];
    std::string inline_value;
    bool has_inline = false;
    if (a.rfind("--", 0) == 0) {
      if (const auto eq = a.find('='); eq != std::string::npos) {
        inline_value = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_inline = true;
      }
    }
    auto value = [&]() -> std::string {
      if (has_inline) return inline_value;
      if (k + 1 >= argc) throw UsageError{a + " needs a value"};
      return argv[++k];
    };
    auto no_value = [&] {
      if (has_inline) throw UsageError{a + " takes no value"};
    };
    if (a == "--help" || a == "-h") {
      no_value();
      args.help = true;
    } else if (a == "--json") {
      no_value();
      args.json = true;
    } else if (a == "--set") {
      args.overrides.push_back(value());
    } else if (a == "--out") {
      args.out = value();
    } else if (listed(extra_flags, a)) {
      no_value();
      args.flags.push_back(a);
    } else if (listed(extra_valued, a)) {
      args.valued.emplace_back(a, value());
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option '" + std::string(argv[k]) + "'"};
    } else if (args.file.empty()) {
      args.file = a;
    } else {
      throw UsageError{"more than one input file ('" + args.file + "', '" + a + "')"};
    }
  }
  return args;
}

int cli_main(int argc, char** argv, Communicator& communicator,
             std::span<const Subcommand> subcommands) {
  const bool talk = communicator.rank() == 0;
  int status = kExitOk;
  std::string what, message;  // of a usage or input error
  try {
    status = dispatch(argc, argv, communicator, subcommands);
  } catch (const UsageError& e) {
    status = kExitBadInput;
    what = "usage error";
    message = e.message;
  } catch (const InputError& e) {
    status = kExitBadInput;
    what = "input error";
    message = e.what();
  } catch (const std::exception& e) {
    // The other ranks may be waiting in a collective for this one: end them all.
    end_job(communicator, kExitRuntimeFailure, "runtime failure", e.what());
    return kExitRuntimeFailure;
  }
  // Usage and input are read alike on every rank, so a bad one normally stops every rank
  // here and rank 0 speaks for all. Some work (analyze) is rank 0's alone, so it may meet
  // one that the others never see: each such rank speaks for itself. A rank that does not
  // come (it waits in a collective for one that failed) would hang the job: abort it.
  const bool failed = !what.empty();
  const int count =
      communicator.count_failed_ranks(failed, failed ? kFailureAgreementSeconds : -1.0);
  if (count < 0) end_job(communicator, status, what.c_str(), message.c_str());
  if (failed && count < communicator.size())
    std::fprintf(stderr, "granwave: %s (rank %d): %s\n", what.c_str(), communicator.rank(),
                 message.c_str());
  else if (failed && talk)
    std::fprintf(stderr, "granwave: %s: %s\n", what.c_str(), message.c_str());
  if (failed && talk && what == "usage error")
    std::fprintf(stderr, "\n%s", main_help(subcommands).c_str());
  return status;
}

}  // namespace granwave
