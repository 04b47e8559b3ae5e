// `granwave master-equation`: the linear master equation of energy transfer between
// mode numbers (thesis 5.2.4, physics.md 11) with the linear-growth rates
// b^i_j = c_hat kappa_i kappa_j, from energy inserted in one or more modes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "granwave/analysis/master_equation.hpp"
#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/io/master_equation_file.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/reports/json_output.hpp"

namespace granwave {

namespace {

// The options of their own, as the command line gives them (parsed below, so that the
// messages name the option), and their --set names.
struct MasterEquationArguments {
  CommonOptions common;
  struct Valued {
    const char* flag;
    const char* key;  // --set key=value
    std::string value;
    CLI::Option* option = nullptr;
  };
  std::vector<Valued> valued = {{"--modes", "modes", {}},     {"--bands", "bands", {}},
                                {"--c-hat", "c_hat", {}},     {"--t-max", "t_max", {}},
                                {"--samples", "samples", {}}, {"--method", "method", {}}};
};

// q is samples x bands doubles: keep it within a few GB.
constexpr double kLargestTable = 2e8;

std::int64_t parse_integer(const std::string& option, const std::string& text, std::int64_t lo,
                           std::int64_t hi) {
  std::size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || n < lo || n > hi)
    throw UsageError{option + " needs an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got '" + text + "'"};
  return n;
}

double parse_number(const std::string& option, const std::string& text, bool zero_allowed) {
  std::size_t used = 0;
  double v = std::numeric_limits<double>::quiet_NaN();
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v < 0 || (!zero_allowed && v == 0))
    throw UsageError{option + " needs a finite number " + (zero_allowed ? ">= 0" : "> 0") +
                     ", got '" + text + "'"};
  return v;
}

std::vector<std::int64_t> parse_modes(const std::string& text) {
  std::vector<std::int64_t> modes;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    modes.push_back(parse_integer("--modes", item, 1, std::numeric_limits<int>::max()));
    for (std::size_t k = 0; k + 1 < modes.size(); ++k)
      if (modes[k] == modes.back())
        throw UsageError{"--modes lists mode " + item + " twice in '" + text + "'"};
    begin = comma + 1;
  }
  return modes;
}

struct Options {
  std::vector<std::int64_t> modes;
  std::int64_t bands = 100, samples = 500;
  double c_hat = 3.4e4, t_max = 5e-4;
  analysis::MasterEquationMethod method = analysis::MasterEquationMethod::automatic;
};

// A --set value as the option would take it: a TOML array [8, 10] as 8,10, a TOML string
// "uniformization" without its quotes.
std::string option_text(std::string value) {
  std::string out;
  for (char c : value)
    if (c != '[' && c != ']' && c != ' ' && c != '"' && c != '\'') out += c;
  return out;
}

// (option, value) in the order they apply: --set first, the options themselves win.
std::vector<std::pair<std::string, std::string>> given_values(const MasterEquationArguments& a) {
  std::vector<std::pair<std::string, std::string>> given;
  for (const std::string& set : a.common.overrides) {
    const std::size_t eq = set.find('=');
    const std::string key = set.substr(0, eq);
    const auto match =
        std::find_if(a.valued.begin(), a.valued.end(), [&](const auto& v) { return key == v.key; });
    if (eq == std::string::npos || match == a.valued.end())
      throw UsageError{"--set " + set + ": master-equation has no key '" + key +
                       "'; its keys are modes, bands, c_hat, t_max, samples, method"};
    given.emplace_back(match->flag, option_text(set.substr(eq + 1)));
  }
  for (const auto& v : a.valued)
    if (v.option->count() > 0) given.emplace_back(v.flag, v.value);
  return given;
}

Options parse_options(const MasterEquationArguments& a) {
  Options o;
  bool have_modes = false;
  for (const auto& [option, value] : given_values(a)) {
    if (option == "--modes") {
      o.modes = parse_modes(value);
      have_modes = true;
    } else if (option == "--bands") {
      o.bands = parse_integer(option, value, 1, 2000);
    } else if (option == "--samples") {
      o.samples = parse_integer(option, value, 2, 1000000);
    } else if (option == "--c-hat") {
      o.c_hat = parse_number(option, value, true);
    } else if (option == "--t-max") {
      o.t_max = parse_number(option, value, false);
    } else if (option == "--method") {
      using M = analysis::MasterEquationMethod;
      if (value == "automatic")
        o.method = M::automatic;
      else if (value == "symmetric_eigen")
        o.method = M::symmetric_eigen;
      else if (value == "uniformization")
        o.method = M::uniformization;
      else
        throw UsageError{"--method is automatic, symmetric_eigen or uniformization, got '" + value +
                         "'"};
    }
  }
  if (!have_modes) throw UsageError{"master-equation needs --modes (e.g. --modes 8,10)"};
  for (std::int64_t m : o.modes)
    if (m > o.bands)
      throw UsageError{"--modes: mode " + std::to_string(m) + " is above --bands " +
                       std::to_string(o.bands)};
  if (static_cast<double>(o.samples) * static_cast<double>(o.bands) > kLargestTable)
    throw UsageError{"--samples x --bands = " + std::to_string(o.samples * o.bands) +
                     " values of q is more than " + std::to_string(std::int64_t(kLargestTable))};
  return o;
}

struct Summary {
  std::vector<double> inserted_share;  // sum of q over the inserted modes, per sample
  double half_time = std::numeric_limits<double>::quiet_NaN();  // share first <= 1/2
  double energy_error = 0;                                      // max |sum q - 1|
  double final_deviation = 0;                                   // max |q - 1/B| at t_max
};

Summary summarise(const MasterEquationRecord& r) {
  Summary s;
  const std::size_t bands = static_cast<std::size_t>(r.bands);
  for (std::size_t n = 0; n < r.time.size(); ++n) {
    double share = 0, total = 0;
    for (std::int64_t m : r.modes) share += r.q[n * bands + static_cast<std::size_t>(m - 1)];
    for (std::size_t i = 0; i < bands; ++i) total += r.q[n * bands + i];
    s.inserted_share.push_back(share);
    s.energy_error = std::max(s.energy_error, std::abs(total - 1.0));
    if (std::isnan(s.half_time) && share <= 0.5) s.half_time = r.time[n];
  }
  const std::size_t last = r.time.size() - 1;
  for (std::size_t i = 0; i < bands; ++i)
    s.final_deviation =
        std::max(s.final_deviation, std::abs(r.q[last * bands + i] - 1.0 / double(bands)));
  return s;
}

std::string mode_list(const std::vector<std::int64_t>& modes, const char* separator) {
  std::string out;
  for (std::int64_t m : modes) out += (out.empty() ? "" : separator) + std::to_string(m);
  return out;
}

void print_master_equation_json(const MasterEquationRecord& r, const Summary& s,
                                const std::string& out) {
  print_json(JsonObject{{"bands", r.bands},
                        {"c_hat", r.c_hat},
                        {"modes", r.modes},
                        {"samples", r.time.size()},
                        {"t_max", r.time.back()},
                        {"method", r.method},
                        {"out", out.empty() ? JsonObject(nullptr) : JsonObject(out)},
                        {"energy_error", s.energy_error},
                        {"final_max_deviation_from_uniform", s.final_deviation},
                        {"half_time", s.half_time},
                        {"time", r.time},
                        {"inserted_share", s.inserted_share}});
}

void print_summary(const MasterEquationRecord& r, const Summary& s) {
  std::printf("granwave master-equation: B = %s, c_hat = %g s^-2, modes %s (%s)\n",
              count_text(static_cast<long long>(r.bands), "band").c_str(), r.c_hat,
              mode_list(r.modes, ",").c_str(), r.method.c_str());
  std::printf("  t = 0 .. %g s in %s (tau = t^2)\n", r.time.back(),
              count_text(static_cast<long long>(r.time.size()), "sample").c_str());
  if (std::isnan(s.half_time))
    std::printf("  the inserted modes keep more than half the energy up to t = %g s\n",
                r.time.back());
  else
    std::printf("  the inserted modes hold half the energy or less from t = %g s\n", s.half_time);
  std::printf("  at t = %g s: max |q - 1/B| = %.3g; max |sum q - 1| over all t = %.3g\n",
              r.time.back(), s.final_deviation, s.energy_error);
}

int master_equation(const MasterEquationArguments& args, Communicator& communicator) {
  const Options o = parse_options(args);
  if (communicator.rank() != 0) return kExitOk;  // small and serial: rank 0 does it all
  const OutputClaim claim =
      guard_outputs(communicator, {args.common.out, {staging_path(args.common.out)}, {}}, false);

  const std::size_t bands = static_cast<std::size_t>(o.bands);
  const analysis::MasterEquationRates rates = analysis::linear_growth_rates(bands, o.c_hat);
  std::vector<double> q0(bands, 0.0);
  for (std::int64_t m : o.modes) q0[static_cast<std::size_t>(m - 1)] = 1.0;

  MasterEquationRecord r;
  r.granwave_version = GRANWAVE_VERSION;
  r.bands = o.bands;
  r.c_hat = o.c_hat;
  r.modes = o.modes;
  // linear_growth_rates is exactly symmetric, so automatic means the eigen method.
  r.method = o.method == analysis::MasterEquationMethod::uniformization ? "uniformization"
                                                                        : "symmetric_eigen";
  for (std::int64_t n = 0; n < o.samples; ++n) {
    // The last time is t_max exactly, not (S-1) increments that may round past it.
    const double t = n + 1 == o.samples ? o.t_max : o.t_max * double(n) / double(o.samples - 1);
    r.time.push_back(t);
    r.tau.push_back(t * t);
  }
  r.q = analysis::solve_master_equation(rates, q0, r.tau, o.method);
  const Summary s = summarise(r);
  const std::string& out = args.common.out;
  if (!out.empty()) write_master_equation_file(out, r);
  if (args.common.json) print_master_equation_json(r, s, out);
  if (args.common.summary_on(0)) {
    print_summary(r, s);
    if (!out.empty()) std::printf("granwave: wrote %s\n", out.c_str());
  }
  return kExitOk;
}

}  // namespace

SubcommandRun define_master_equation(CLI::App& app) {
  app.description(
      "Solves dq_i/dtau = -b^i q_i + sum_{j!=i} b^i_j q_j (thesis eq. 5.2) for the energy\n"
      "fractions q of the bands kappa = 1..B, with b^i_j = c_hat kappa_i kappa_j (eq. 5.5),\n"
      "b^i = sum_{j!=i} b^j_i (total energy conserved) and tau = t^2. At t = 0 the energy is\n"
      "shared equally by the listed modes.");
  auto a = std::make_shared<MasterEquationArguments>();
  const char* const help[] = {"inserted mode numbers, distinct, in 1..B (required)",
                              "number of bands, 1 to 2000 (default 100)",
                              "linear-growth coefficient in s^-2, >= 0 (default 3.4e4, thesis)",
                              "last time in s, > 0 (default 5e-4)",
                              "times 0, T/(S-1), ..., T; 2 to 1000000 (default 500)",
                              "automatic (default), symmetric_eigen or uniformization"};
  const char* const type[] = {"K1,K2,...", "B", "C", "T", "S", "M"};
  for (std::size_t k = 0; k < a->valued.size(); ++k)
    a->valued[k].option =
        app.add_option(a->valued[k].flag, a->valued[k].value, help[k])->type_name(type[k]);
  add_out(app, a->common, "FILE.h5", "write /master_equation/{time, tau, q} (docs/file-format.md)",
          "no file");
  add_set(app, a->common,
          "set one of the options above by its name, e.g. --set c_hat=3e4 or\n"
          "--set modes=[8,10] (the option itself wins); repeatable");
  add_json(app, a->common, "print the run's summary as one JSON object instead of the summary");
  add_verbosity(app, a->common, "(nothing more: the summary is all there is)");
  return [a](const Invocation& in) { return master_equation(*a, in.communicator); };
}

}  // namespace granwave
