// Every range and consistency rule of the input but the [packing] table's (packing_rules.cpp).
// Types are already checked (schema.cpp); here each rule names the key the user should
// change. The contact laws' rules are declared by their parts (contact/registry.hpp) and
// phrased here.
#include "rules.hpp"

#include <algorithm>
#include <span>
#include <vector>

#include "granwave/contact/registry.hpp"

namespace granwave::config_detail {
namespace {

// A contact-law key's rule, phrased as the other rules ("must be > contact.k1 (2)").
void check_law_key(const Rules& r, const LawKey& key, const LawParameters& values,
                   const std::string& suffix) {
  const KeyRule& rule = key.rule;
  const double bound = rule.other.empty() ? rule.low : values[rule.other];
  std::string requirement;
  if (rule.kind == KeyRule::Kind::inside) {
    requirement = "must lie in (" + num(rule.low) + ", " + num(rule.high) + ")";
  } else {
    requirement = rule.kind == KeyRule::Kind::greater ? "must be > " : "must be >= ";
    requirement +=
        rule.other.empty() ? num(bound) : contact_key(rule.other) + " (" + num(bound) + ")";
  }
  r.require(contact_key(key.name), rule.holds(values[key.name], bound),
            requirement + std::string(rule.why) + suffix);
}

// The keys of `keys` that are checked `checked`, in order, except that a rule comparing
// with a key listed later waits for that key's own check (mu_s >= mu_d after mu_d >= 0).
void check_law_keys(const Rules& r, std::span<const LawKey> keys, KeyChecked checked,
                    const LawParameters& values, const std::string& suffix = {}) {
  std::vector<const LawKey*> waiting;
  std::vector<std::string_view> checked_names;
  for (const LawKey& key : keys) {
    if (key.checked != checked) continue;
    const bool other_known = std::find(checked_names.begin(), checked_names.end(),
                                       key.rule.other) != checked_names.end();
    if (!key.rule.other.empty() && !other_known) {
      waiting.push_back(&key);
      continue;
    }
    check_law_key(r, key, values, suffix);
    checked_names.push_back(key.name);
    for (auto it = waiting.begin(); it != waiting.end();) {
      if ((*it)->rule.other != key.name) {
        ++it;
        continue;
      }
      check_law_key(r, **it, values, suffix);
      checked_names.push_back((*it)->name);
      it = waiting.erase(it);
    }
  }
  for (const LawKey* key : waiting) check_law_key(r, *key, values, suffix);
}

// The contact table: the law's name, then the keys checked whatever the law (registry
// order), then the keys of the chosen law.
void validate_contact(const Rules& r, const ContactInput& c) {
  r.one_of("contact.normal", c.normal, normal_law_names());
  check_law_keys(r, registered_law_keys(), KeyChecked::always, c.parameters);
  r.one_of("contact.lever_arm", c.lever_arm, {"contact_point", "radius"});
  const NormalLawEntry& normal = *find_normal_law(c.normal);
  check_law_keys(r, normal.keys, KeyChecked::when_chosen, c.parameters,
                 " for contact.normal = \"" + std::string(normal.name) + "\"");
  const TangentialLawEntry& tangential = tangential_law_for(c.parameters);
  check_law_keys(r, tangential.keys, KeyChecked::when_chosen, c.parameters,
                 " for the \"" + std::string(tangential.name) + "\" tangential law");
}

void validate_eigen(const Rules& r, const EigenInput& e, const Diagnostics& diag) {
  r.one_of("eigen.method", e.method, {"all", "interval", "dos"});
  r.one_of("eigen.dos_estimator", e.dos_estimator, {"kpm", "inertia"});
  r.require("eigen.f_min", e.f_min >= 0, "must be >= 0");
  r.require("eigen.f_max", e.f_max >= 0, "must be >= 0");
  if (e.method == "interval") {
    r.need("eigen.f_max", diag.find("eigen.f_max") != nullptr,
           "is required for eigen.method = \"interval\"", "eigen.method");
    r.require("eigen.f_max", e.f_max > e.f_min,
              "must be > eigen.f_min (" + num(e.f_min) + ") for eigen.method = \"interval\"");
  }
  r.require("eigen.dos_bins", e.dos_bins >= 1, "must be >= 1");
  r.require("eigen.kpm_moments", e.kpm_moments >= 2, "must be >= 2");
  r.require("eigen.kpm_vectors", e.kpm_vectors >= 0,
            "must be >= 0 (0: from eigen.kpm_count_error)");
  r.require("eigen.kpm_count_error", e.kpm_count_error > 0 && e.kpm_count_error <= 1,
            "must be in (0, 1]");
  r.require("eigen.count_checks", e.count_checks >= 0, "must be >= 0");
  r.require("eigen.dispersion_bins", e.dispersion_bins >= 1, "must be >= 1");
}

void validate_modes(const Rules& r, const ModesInput& m, int n_layers) {
  const std::string layers = " for packing.layers = " + std::to_string(n_layers);
  for (std::size_t i = 0; i < m.sets.size(); ++i) {
    const std::vector<int>& set = m.sets[i];
    const std::string which = "set " + std::to_string(i + 1) + " ";
    r.need("modes.sets", !set.empty(), which + "must list at least one mode number", {});
    for (int kappa : set)
      r.need("modes.sets", kappa >= 1 && kappa <= n_layers / 2,
             which + "has mode " + std::to_string(kappa) + " outside [1, " +
                 std::to_string(n_layers / 2) + "]" + layers,
             {});
    for (std::size_t a = 0; a < set.size(); ++a)
      for (std::size_t b = a + 1; b < set.size(); ++b)
        r.need("modes.sets", set[a] != set[b],
               which + "lists mode " + std::to_string(set[a]) + " twice", {});
  }
  r.require("modes.fields", !m.fields.empty(), "must list at least one layer field");
  r.require("modes.early_steps", m.early_steps >= 1, "must be >= 1");
  r.require("modes.fit_first", m.fit_first >= 0, "must be >= 0");
  r.require("modes.fit_last", m.fit_last > m.fit_first,
            "must be > modes.fit_first (" + std::to_string(m.fit_first) + ")");
  r.require("modes.fit_last", m.fit_last <= m.early_steps,
            "must be <= modes.early_steps (" + std::to_string(m.early_steps) + ")");
}

}  // namespace

void validate(const Input& in, const Diagnostics& diag) {
  const Rules r(diag);
  const PackingInput& p = in.packing;
  const ContactInput& c = in.contact;
  const SourceInput& s = in.source;
  const std::string layers = " for packing.layers = " + std::to_string(p.layers);

  r.require("particles.density", in.particles.density > 0, "must be > 0");

  validate_packing(r, p, diag);
  validate_contact(r, c);

  r.require("background.gamma_b", in.background.gamma_b >= 0, "must be >= 0");
  r.require("background.gamma_br", in.background.gamma_br >= 0, "must be >= 0");

  r.require("relax.ekin_epot_ratio", in.relax.ekin_epot_ratio > 0, "must be > 0");
  r.require("relax.force_residual", in.relax.force_residual >= 0 && in.relax.force_residual < 1,
            "must lie in [0, 1): a fraction of the mean contact force (0: not a criterion)");
  r.require("relax.max_time", in.relax.max_time > 0, "must be > 0");
  r.require("relax.gamma_b", in.relax.gamma_b >= 0, "must be >= 0");
  r.one_of("relax.method", in.relax.method, {"damped", "fire"});
  if (in.relax.gamma_br) r.require("relax.gamma_br", *in.relax.gamma_br >= 0, "must be >= 0");
  if (in.relax.enabled && in.relax.method == "fire")
    r.require("relax.method", !tangential_law_for(c.parameters).active,
              "\"fire\" minimises energy and needs frictionless contacts (contact.kt = 0)");

  r.one_of("source.type", s.type,
           {"velocity_pulse", "layer_shift", "standing_wave", "wall_cosine"});
  r.one_of("source.standing_wave_z", s.standing_wave_z, {"mean", "lattice"});
  if (s.layer) {
    r.require("source.layer", *s.layer >= 0 && *s.layer <= p.layers - 1,
              "must lie in [0, " + std::to_string(p.layers - 1) + "]" + layers);
    // A fixed layer never moves: a velocity pulse there would be a silent no-op. A layer
    // shift of a fixed layer is the thesis's strain pulse: the layer is moved once and
    // held there (docs/user-guide.md, "Strain pulse").
    const bool excites_layer = s.type == "velocity_pulse";
    const bool fixed = std::any_of(p.fixed_layers.begin(), p.fixed_layers.end(),
                                   [&](int f) { return (f < 0 ? p.layers + f : f) == *s.layer; });
    if (p.type != "file" && excites_layer)
      r.require("source.layer", !fixed,
                "layer " + std::to_string(*s.layer) +
                    " is held fixed (packing.fixed_layers), so the source would move nothing");
  }
  if (s.type == "standing_wave") {
    r.need("source.modes", !s.modes.empty(),
           "must list at least one mode number for source.type = \"standing_wave\"", "source.type");
    // Mode kappa has wavelength L/kappa; above L/2 layers it is not resolved by the layers.
    r.each_in("source.modes", s.modes, 1, p.layers / 2, layers);
  }
  validate_walls(r, in, diag);
  if (s.type == "wall_cosine") validate_wall_source(r, in, diag);

  if (in.run.dt) r.require("run.dt", *in.run.dt > 0, "must be > 0");
  r.require("run.duration", in.run.duration > 0, "must be > 0");
  if (in.neighbor.skin) r.require("neighbor.skin", *in.neighbor.skin >= 0, "must be >= 0");

  r.require("output.file", !in.output.file.empty(), "must not be empty");
  r.require("output.interval", in.output.interval > 0, "must be > 0");
  if (in.run.dt) {
    // Samples are taken at time steps, so they cannot be closer than one step.
    r.require("output.interval", in.output.interval >= *in.run.dt,
              "must be >= run.dt (" + num(*in.run.dt) + ")");
  }
  r.require("output.snapshot_every", in.output.snapshot_every >= 0, "must be >= 0");
  r.require("output.checkpoint_every", in.output.checkpoint_every >= 0, "must be >= 0");

  validate_eigen(r, in.eigen, diag);
  validate_modes(r, in.modes, p.layers);
  validate_analysis(in.analysis, diag);
}

void validate_analysis(const AnalysisInput& a, const Diagnostics& diag) {
  const Rules r(diag);
  // Layer ranges are checked against the run file's layer count by analyze itself.
  r.require("analysis.fit_layers", !a.fit_layers || a.fit_layers->size() == 2,
            "must list two layers [first, last]");
  r.require("analysis.dispersion_layers", a.dispersion_layers.size() == 2,
            "must list two layers [first, last]");
  r.require("analysis.srt_layers", !a.srt_layers || a.srt_layers->size() == 2,
            "must list two receiver layers [near, far]");
  r.require("analysis.window", a.window >= 0, "must be >= 0 (0 = up to the reflection)");
  r.require("analysis.phi", a.phi > 0, "must be > 0");
  r.require("analysis.cutoff_factor", a.cutoff_factor > 0, "must be > 0");
  r.require("analysis.noise_floor", a.noise_floor > 0 && a.noise_floor < 1, "must lie in (0, 1)");
  r.require("analysis.arrival_threshold", a.arrival_threshold > 0 && a.arrival_threshold < 1,
            "must lie in (0, 1)");
  r.require("analysis.field", !a.field.empty(), "must not be empty");
}

}  // namespace granwave::config_detail
