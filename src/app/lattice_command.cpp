// `granwave lattice INPUT.toml`: Bloch dispersion branches of the input's FCC lattice with
// translations and spins (physics.md 10, thesis chapter 3).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "granwave/app/cli.hpp"
#include "granwave/config/input.hpp"
#include "granwave/lattice/fcc_lattice.hpp"
#include "granwave/reports/lattice_file.hpp"
#include "granwave/reports/lattice_model.hpp"

namespace granwave {

namespace {

const char* kLatticeHelp =
    "usage: granwave lattice INPUT.toml [--out FILE.h5] [--json] [--set key=value]...\n"
    "                        [--direction X,Y,Z] [--points N] [--preload]\n"
    "\n"
    "Bloch dispersion of the FCC lattice of INPUT.toml (packing.radius, packing.overlap,\n"
    "particles.density, contact.kn or kh, contact.kt): the six branches omega(k) with\n"
    "translations and rotations, from k = 0 to the Brillouin-zone edge, each followed\n"
    "through crossings and labelled P, S, R_s or R_p at long wavelengths.\n"
    "\n"
    "  --out FILE.h5      write k, frequencies, labels and polarisation (docs/file-format.md)\n"
    "  --json             print k (rad/m), f (Hz, 6 per k), labels, slopes.P, slopes.S (m/s)\n"
    "  --set key=value    override any input key, as for `run`; repeatable\n"
    "  --direction X,Y,Z  direction of the wave vector (default 0,0,1: across the layers)\n"
    "  --points N         number of k values, >= 2 (default 201)\n"
    "  --preload          include the geometric stiffness of the contact forces at rest\n"
    "                     (-f0/s across each contact; off: the thesis's model)\n"
    "  --help             this text\n";

constexpr const char* kLatticeFlags[] = {"--preload"};
constexpr const char* kLatticeValued[] = {"--direction", "--points"};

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

void print_json(const LatticeResult& r) {
  const Dispersion& d = r.dispersion;
  std::string out = "{\"k\": [";
  char number[32];
  auto num = [&](double v) {
    std::snprintf(number, sizeof number, "%.17g", v);
    return std::string(number);
  };
  for (std::size_t i = 0; i < d.k.size(); ++i) out += (i ? ", " : "") + num(d.k[i]);
  out += "], \"f\": [";
  for (std::size_t i = 0; i < d.k.size(); ++i) {
    out += i ? ", [" : "[";
    for (int b = 0; b < kBranches; ++b)
      out += (b ? ", " : "") + num(d.omega_at(i, b) / (2.0 * M_PI));
    out += "]";
  }
  out += "], \"labels\": [";
  for (int b = 0; b < kBranches; ++b) out += (b ? ", \"" : "\"") + d.labels[b] + "\"";
  out += "], \"slopes\": {\"P\": " + num(r.slopes.p) + ", \"S\": " + num(r.slopes.s[0]) +
         ", \"S2\": " + num(r.slopes.s[1]) + "}, \"direction\": [" + num(d.direction.x) + ", " +
         num(d.direction.y) + ", " + num(d.direction.z) + "], \"zone_edge\": " + num(r.zone_edge) +
         "}\n";
  std::fputs(out.c_str(), stdout);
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

}  // namespace

int lattice_subcommand(int argc, char** argv, Communicator& communicator) {
  const CommonArguments args = parse_common_arguments(argc, argv, kLatticeFlags, kLatticeValued);
  const bool talk = communicator.rank() == 0;
  if (args.help) {
    if (talk) std::fputs(kLatticeHelp, stdout);
    return kExitOk;
  }
  if (args.file.empty()) throw UsageError{"lattice needs an INPUT.toml"};
  Vec3 direction{0.0, 0.0, 1.0};
  int points = 201;
  for (const auto& [option, value] : args.valued) {
    if (option == "--direction") direction = parse_direction(value);
    if (option == "--points") points = parse_points(value);
  }
  const Input input = load_input(args.file, args.overrides);
  if (input.packing.polydispersity.enabled && talk)
    std::fprintf(
        stderr, "granwave lattice: [packing.polydispersity] ignored, the lattice has radius %g m\n",
        input.packing.radius);

  LatticeResult result;
  result.parameters = lattice_parameters(input, has_flag(args, "--preload"));
  result.contact_distance = lattice_contact_distance(input);
  const BravaisLattice lattice = fcc_square_layers(result.contact_distance);
  result.zone_edge = zone_edge(lattice, direction);
  result.dispersion =
      compute_dispersion(lattice.star, result.parameters, direction, result.zone_edge, points);
  result.slopes = long_wave_speeds(lattice.star, result.parameters, direction);
  result.input_toml = input.toml_text;

  if (!talk) return kExitOk;
  if (!args.out.empty()) write_lattice_file(args.out, result, GRANWAVE_VERSION);
  if (args.json) {
    print_json(result);
  } else {
    print_summary(result);
    if (!args.out.empty()) std::printf("granwave: wrote %s\n", args.out.c_str());
  }
  return kExitOk;
}

}  // namespace granwave
