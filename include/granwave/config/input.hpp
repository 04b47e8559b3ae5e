#pragma once
// The validated contents of a granwave input file (TOML), after --set overrides.
// Every key of ../shared/spec/interfaces.md is here; extensions are documented in
// docs/input-reference.md.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "granwave/contact/law_keys.hpp"

namespace granwave {

// Bad input: names the file, line and key so the user can fix it. Drivers exit 2.
// `what` is the problem alone ("must be >= 1, got integer 0"); what() is the complete line
// "FILE:LINE: key 'packing.nx': must be >= 1, got integer 0", leaving out ":LINE" when line
// is 0 and the key part when key is empty.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when the value came from --set or is missing
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

struct ParticlesInput {
  double density = 2000.0;
};

struct PolydispersityInput {
  bool enabled = false;                  // true when [packing.polydispersity] is present
  std::string distribution = "uniform";  // | "gaussian" (packing.type = "random_loose")
  double half_width = 0.0;               // uniform
  // gaussian: the normal's standard deviation, and the cut outside which a radius is drawn
  // again; required with it (no default cut would suit every mean).
  double std_dev = 0.0;
  double min_radius = 0.0, max_radius = 0.0;
  std::uint64_t seed = 1;
};

struct PackingInput {
  std::string type = "fcc";  // "fcc" | "file" | "random_loose"
  std::string path;          // packing file for type = "file"
  double radius = 1.0e-3;
  // The axis of the reference FCC crystal (square layers in x-y stacked along z) that runs
  // along the bar: "z" (square layers across the bar) | "x" (a <110> axis; the crystal
  // planes normal to it are the layers). Recorded in the effective input only as "x".
  std::string orientation = "z";
  int nx = 4, ny = 4, layers = 200;
  double overlap = 1.0e-6;
  std::array<bool, 3> periodic{true, true, false};
  std::vector<int> fixed_layers{0, -1};  // negative counts from the end
  PolydispersityInput polydispersity;
  // random_loose only: the cubic lattice's spacing (unset: 2.2 x the largest possible
  // radius) and the Gaussian initial velocities.
  std::optional<double> lattice_spacing;
  double velocity_std = 0.0;  // [m/s], each component
  std::uint64_t velocity_seed = 1;
};

struct ContactInput {
  std::string normal = "linear";  // a normal part of the registry (contact/registry.hpp)
  // Every registered part's keys (contact.kn, contact.kt, ...), at their defaults unless
  // the input sets them: parameters["kn"].
  LawParameters parameters;
  // Lever arm of the spin velocity and the torque: "contact_point" (a - delta/2) | "radius"
  std::string lever_arm = "contact_point";
};

struct BackgroundInput {
  double gamma_b = 0.0;
  double gamma_br = 0.0;
};

struct RelaxInput {
  bool enabled = false;
  double ekin_epot_ratio = 1.0e-7;
  // Also required when > 0: max |F_i| and max |T_i|/a_i over mobile particles below this
  // fraction of the mean normal contact force (granwave/integrate/force_residual.hpp).
  double force_residual = 0.0;
  double max_time = 0.05;
  double gamma_b = 0.5;
  // Rotational damping while relaxing; unset: background.gamma_br. Frictional packings
  // need it: spins coupled only through tangential springs are not reached by gamma_b.
  std::optional<double> gamma_br;
  // "damped": dynamics with temporary damping gamma_b (the thesis's way); "fire": the FIRE
  // minimiser (Bitzek et al. 2006), for frictionless contacts.
  std::string method = "damped";
};

struct SourceInput {
  std::string type = "velocity_pulse";  // | "layer_shift" | "standing_wave" | "wall_cosine"
  std::optional<int> layer;             // default 1 (velocity_pulse), 0 (layer_shift)
  std::array<double, 3> velocity{0.0, 0.0, 0.01};
  std::array<double, 3> angular_velocity{0.0, 0.0, 0.0};
  std::array<double, 3> displacement{0.0, 0.0, 0.0};
  std::vector<int> modes;   // standing_wave mode numbers
  double amplitude = 0.01;  // standing_wave velocity amplitude [m/s]
  // standing_wave: the z of each layer in the sine: "mean" (its particles' mean z, physics
  // §6) or "lattice" (the nominal (l + 1/2) x spacing: an exact mode over the layers).
  std::string standing_wave_z = "mean";
  double period = 0.0;  // wall_cosine period T [s]
  // wall_cosine: the wall that moves by A (1 - cos 2 pi t / T) / 2 inward for one period
  // (a [walls.<name>] with control "fixed"); the opposite wall is the receiver.
  std::string wall = "z_lower";
  double wall_amplitude = 0.0;  // A [m]
};

// One planar wall, [walls.<name>] (docs/input-reference.md [walls]); the six names are
// kWallNames. A wall bounds the packing along its axis from below ("lower", normal +axis)
// or above ("upper", normal -axis); particles touch it with the particle law, its own
// adhesion and friction (thesis 4.2: adhesive test walls, frictionless others).
struct WallInput {
  bool enabled = false;           // the table is present
  std::string control = "fixed";  // "fixed" | "pressure" | "cosine_step"
  // Along the axis [m]; unset: the packing's extent on that side (touching, no overlap).
  std::optional<double> position;
  // pressure: target [Pa] from `start`, then a co-sinusoidal ramp to pressure_final over
  // ramp_time (unset final: constant); the wall has a mass and a velocity damping.
  double pressure = 0.0;
  std::optional<double> pressure_final;
  double ramp_time = 0.0;  // [s]
  double mass = 0.0;       // [kg]
  double damping = 0.0;    // [kg/s] on the wall's velocity
  // cosine_step: moves inward by `amplitude` [m] as a half cosine over `period` [s] from
  // `start`, then holds (the thesis's strain steps; several steps: several runs).
  double amplitude = 0.0;
  double period = 0.0;
  double start = 0.0;  // [s] after t = 0 (the source time)
  // Wall-particle contact: the particle law with these replacements (unset kc: contact.kc;
  // kt = 0: frictionless, the thesis's walls).
  std::optional<double> kc;
  double kt = 0.0;
  double mu = 0.0;
};
inline constexpr std::array<std::string_view, 6> kWallNames = {"x_lower", "x_upper", "y_lower",
                                                               "y_upper", "z_lower", "z_upper"};
struct WallsInput {
  std::array<WallInput, 6> wall;  // in kWallNames order: axis = index / 2, upper = index % 2
  bool any() const {
    for (const WallInput& w : wall)
      if (w.enabled) return true;
    return false;
  }
};
// [units]: the unit system the input's dimensional keys are written in. Files are SI.
struct UnitsInput {
  std::string system = "si";  // "si" | "reduced"
  // reduced: the SI size of each unit (defaults: thesis Table 4.1, mm, mg, 100 us)
  double length = 1.0e-3, mass = 1.0e-6, time = 1.0e-4;
};
struct RunInput {
  std::optional<double> dt;  // omitted: t_c/50 (rounded down to divide output.interval)
  double duration = 1.5e-3;
  bool allow_large_dt = false;  // permit dt > t_c/10
};

struct NeighborInput {
  std::optional<double> skin;  // Verlet skin [m]; default 0.1 * packing.radius
};

struct OutputInput {
  std::string file = "results/granwave.h5";
  double interval = 1.0e-6;
  int snapshot_every = 0;    // particle snapshots every N samples; 0 = none
  int checkpoint_every = 0;  // restart checkpoint every N samples (and at the end); 0 = none
  bool progress = true;      // progress line on rank 0
};

// `granwave eigen` (docs/input-reference.md [eigen]): the frozen contact network's modes.
struct EigenInput {
  std::string method = "all";         // "all" | "interval" | "dos"
  bool rotations = false;             // 6 DOFs per particle (needs contact.kt > 0 to couple them)
  double f_min = 0.0;                 // interval [Hz]
  double f_max = 0.0;                 // interval upper end; for "dos" the histogram's (0 = bound)
  int dos_bins = 100;                 // frequency bins of the DOS histogram
  std::string dos_estimator = "kpm";  // "kpm" | "inertia" (method = "dos")
  int kpm_moments = 400;
  int kpm_vectors = 0;            // random vectors; 0 = the fewest that reach kpm_count_error
  double kpm_count_error = 1e-2;  // stochastic standard error of counts, fraction of n_dofs
  std::uint64_t kpm_seed = 1;
  int count_checks = 0;       // exact eigenvalue counts (inertia) at this many frequencies
  bool eigenvectors = false;  // write /eigen/eigenvectors
  int dispersion_bins = 100;  // frequency bins of the dispersion image
};

// [modes]: the standing-wave protocol of `granwave modes` (docs/standing-waves.md).
struct ModesInput {
  // Mode sets, each run from every packing; empty: the one set source.modes.
  std::vector<std::vector<int>> sets;
  std::vector<std::string> fields{"v_z"};  // layer signals transformed; the first gives the rates
  int early_steps = 100;                   // steps sampled at every step from t = 0
  int fit_first = 1;                       // early-time fit window, in steps (samples)
  int fit_last = 50;
};

// [analysis]: settings of `granwave analyze` (docs/analysis.md). Layer indices may be
// negative, counting from the end (-1 = last layer).
struct AnalysisInput {
  std::string field = "auto";  // per-layer field; "auto": v_<axis of the source velocity>
  // First and last layer of the speed fits. Unset (as srt_layers): derived from the run's
  // layer count by analyze (derived_fit_layers in granwave/reports/analysis_report.hpp).
  std::optional<std::vector<int>> fit_layers;
  double window = 0.0;                         // s; 0 = up to the reflection (auto)
  std::vector<int> dispersion_layers{0, -1};   // first and last layer of the 2D transform
  double phi = 4.0;                            // exponent of the ridge weight F^phi
  double cutoff_factor = 6.0;                  // mean-wave-number cut-off / mean |F|
  std::optional<std::vector<int>> srt_layers;  // the two receivers of the spectral ratio
  double noise_floor = 1.0e-2;                 // usable SRT band: both |A| above this * max
  double arrival_threshold = 0.1;              // first lobe: after |s| > this * max|s|
};

struct Input {
  // An InputError about `key` found after loading (a check that needs the engine, e.g.
  // the time-step guard), pointing at the key's line (0 if it came from --set or is
  // absent).
  InputError error(const std::string& key, const std::string& problem) const;

  std::string source_file;                           // path of the input file as given
  std::map<std::string, int> key_lines;              // line of every key present in the file
  std::map<std::string, std::string> key_overrides;  // where a key was set: "--set k=v", ...
  std::string toml_text;  // the full input after overrides, re-serialised as TOML
  ParticlesInput particles;
  PackingInput packing;
  ContactInput contact;
  BackgroundInput background;
  RelaxInput relax;
  SourceInput source;
  WallsInput walls;
  UnitsInput units;
  RunInput run;
  NeighborInput neighbor;
  OutputInput output;
  EigenInput eigen;
  ModesInput modes;
  AnalysisInput analysis;
};

// Reads, overrides ("dotted.key=value", value read as a TOML value, a bare word as a
// string) and validates an input file. Throws InputError on any problem: missing or
// unreadable file, syntax error, unknown key, wrong type, out-of-range value.
Input load_input(const std::string& path, const std::vector<std::string>& overrides = {});

// An override that stands for a command-line option other than --set (--out FILE is
// output.file="FILE") or that a job adds itself (an ensemble's seeds): messages about the
// key then say "(from ORIGIN)" instead of quoting a --set the user never typed.
std::string override_with_origin(const std::string& assignment, const std::string& origin);

// TOML string literal of `s`, to pass a path as an override value.
std::string toml_string(const std::string& s);

// Levenshtein distance, for the "did you mean" of unknown keys and options.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The [analysis] settings stored in a run file's input (its TOML text, `stored_toml`)
// with `analysis.key=value` overrides applied and checked, for `granwave analyze`. Only
// keys of [analysis] may be overridden; errors name `origin` (the run file). Other tables
// of the stored input are not looked at.
AnalysisInput load_analysis_settings(const std::string& stored_toml, const std::string& origin,
                                     const std::vector<std::string>& overrides);

// The part of an input's TOML text (as stored in a run file) that fixes the trajectory:
// everything but run.duration, [analysis], [eigen], [modes] and [output] other than
// output.interval (which also sets the default time step). Two runs whose texts agree here produce
// the same bits, so one may continue the other.
std::string trajectory_toml(const std::string& toml_text);
// Where two inputs' trajectory_toml differ, key by key in key order, each as "contact.kn =
// 1e+05 in the file, 2e+05 now" ("(not set)" for a key one of them lacks).
std::vector<std::string> trajectory_differences(const std::string& stored_toml,
                                                const std::string& toml_text);

}  // namespace granwave
