// `granwave lattice INPUT.toml`: Bloch dispersion branches of the input's FCC lattice with
// translations and spins (physics.md 10, thesis chapter 3).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/lattice/fcc_lattice.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/reports/lattice_file.hpp"
#include "granwave/reports/lattice_model.hpp"

namespace granwave {

namespace {

struct LatticeOptions {
  CommonOptions common;
  std::string direction = "0,0,1";
  std::string points = "201";
  bool preload = false;
};

Vec3 parse_direction(const std::string& text) {
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == ',' || c == '[' || c == ']') c = ' ';
  std::istringstream in(cleaned);
  Vec3 d;
  std::string rest;
  if (!(in >> d.x >> d.y >> d.z) || (in >> rest) || !(dot(d, d) > 0.0) || !std::isfinite(dot(d, d)))
    throw UsageError{"--direction needs three numbers X,Y,Z, not all zero, got '" + text + "'"};
  return d;
}

int parse_points(const std::string& text) {
  std::size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || n < 2 || n > 1000000)
    throw UsageError{"--points needs an integer from 2 to 1000000, got '" + text + "'"};
  return n;
}

void print_lattice_json(const LatticeResult& r) {
  const Dispersion& d = r.dispersion;
  JsonObject f = JsonObject::array();
  for (std::size_t i = 0; i < d.k.size(); ++i) {
    JsonObject row = JsonObject::array();
    for (int b = 0; b < kBranches; ++b) row.push_back(d.omega_at(i, b) / (2.0 * M_PI));
    f.push_back(row);
  }
  print_json(
      JsonObject{{"k", d.k},
                 {"f", f},
                 {"labels", std::vector<std::string>(d.labels.begin(), d.labels.end())},
                 {"slopes", {{"P", r.slopes.p}, {"S", r.slopes.s[0]}, {"S2", r.slopes.s[1]}}},
                 {"direction", {d.direction.x, d.direction.y, d.direction.z}},
                 {"zone_edge", r.zone_edge}});
}

void print_summary(const LatticeResult& r) {
  const Dispersion& d = r.dispersion;
  std::printf(
      "granwave lattice: k_t/k_n = %.4g, direction (%.4g, %.4g, %.4g), zone edge %.6g rad/m\n",
      r.parameters.kt / r.parameters.kn, d.direction.x, d.direction.y, d.direction.z, r.zone_edge);
  std::printf("  long-wave slopes: P %.6g m/s, S %.6g and %.6g m/s\n", r.slopes.p, r.slopes.s[0],
              r.slopes.s[1]);
  std::printf("  branch   f(k=0) [Hz]   f(zone edge) [Hz]\n");
  for (int b = 0; b < kBranches; ++b)
    std::printf("  %-6s %13.6g %19.6g\n", d.labels[b].c_str(), d.omega_at(0, b) / (2.0 * M_PI),
                d.omega_at(d.k.size() - 1, b) / (2.0 * M_PI));
}

int lattice(const LatticeOptions& o, Communicator& communicator) {
  require_file(o.common, "lattice", "an INPUT.toml");
  const Vec3 direction = parse_direction(o.direction);
  const int points = parse_points(o.points);
  const Input input = load_input(o.common.file, o.common.overrides);
  const bool talk = communicator.rank() == 0;
  const OutputClaim claim =
      guard_outputs(communicator, {o.common.out, {staging_path(o.common.out)}, {o.common.file}});
  if (o.common.verbose_on(communicator.rank())) print_effective_input(input.toml_text);
  if (input.packing.polydispersity.enabled && talk)
    std::fprintf(
        stderr, "granwave lattice: [packing.polydispersity] ignored, the lattice has radius %g m\n",
        input.packing.radius);

  LatticeResult result;
  result.parameters = lattice_parameters(input, o.preload);
  result.contact_distance = lattice_contact_distance(input);
  const BravaisLattice lattice = lattice_of(input);
  result.zone_edge = zone_edge(lattice, direction);
  result.dispersion =
      compute_dispersion(lattice.star, result.parameters, direction, result.zone_edge, points);
  result.slopes = long_wave_speeds(lattice.star, result.parameters, direction);
  result.input_toml = input.toml_text;

  if (!talk) return kExitOk;
  if (!o.common.out.empty()) write_lattice_file(o.common.out, result, GRANWAVE_VERSION);
  if (o.common.json) print_lattice_json(result);
  if (o.common.summary_on(0)) {
    print_summary(result);
    if (!o.common.out.empty()) std::printf("granwave: wrote %s\n", o.common.out.c_str());
  }
  return kExitOk;
}

}  // namespace

SubcommandRun define_lattice(CLI::App& app) {
  app.description(
      "Bloch dispersion of the FCC lattice of INPUT.toml (packing.radius, packing.overlap,\n"
      "particles.density, contact.kn or kh, contact.kt): the six branches omega(k) with\n"
      "translations and rotations, from k = 0 to the Brillouin-zone edge, each followed\n"
      "through crossings and labelled P, S, R_s or R_p at long wavelengths.");
  auto o = std::make_shared<LatticeOptions>();
  add_file(app, o->common, "INPUT.toml", "the input file (docs/input-reference.md)");
  add_out(app, o->common, "FILE.h5",
          "write k, frequencies, labels and polarisation (docs/file-format.md)", "no file");
  add_set(app, o->common, "override any input key, as for `run`; repeatable");
  add_json(app, o->common,
           "print k (rad/m), f (Hz, 6 per k), labels, slopes.P, slopes.S (m/s)\n"
           "as one JSON object instead of the summary");
  app.add_option("--direction", o->direction,
                 "direction of the wave vector (default 0,0,1: along the bar,\n"
                 "across its layers; packing.orientation turns the crystal)")
      ->type_name("X,Y,Z");
  app.add_option("--points", o->points, "number of k values, >= 2 (default 201)")->type_name("N");
  app.add_flag("--preload", o->preload,
               "include the geometric stiffness of the contact forces at rest\n"
               "(-f0/s across each contact; off: the thesis's model)");
  add_verbosity(app, o->common, "also print the effective input first");
  return [o](const Invocation& in) { return lattice(*o, in.communicator); };
}

}  // namespace granwave
