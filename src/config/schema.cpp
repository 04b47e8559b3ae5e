// The accepted keys and their types. Adding an input key means one line in fields_of() or,
// for [packing], packing_fields(), for the walls and [units] walls_schema.cpp (plus a rule
// in rules.cpp, packing_rules.cpp or walls_rules.cpp if it has a range, and for a number
// its dimension in dimensions.cpp); unknown-key checking follows automatically.
// A contact law's keys are declared by its parts instead and come from the registry.
#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "detail.hpp"
#include "granwave/contact/registry.hpp"

namespace granwave::config_detail {
namespace {

constexpr std::array<std::string_view, 15> kTables = {
    "particles", "packing",    "packing.polydispersity",
    "contact",   "background", "relax",
    "source",    "walls",      "units",
    "run",       "neighbor",   "output",
    "analysis",  "eigen",      "modes"};

// Reads one key's node into one kind of target, reporting type errors for that key.
class FieldReader {
 public:
  FieldReader(const Diagnostics& diag, std::string_view key, const toml::node& node)
      : diag_(diag), key_(key), node_(node) {}

  void operator()(double* out) const { *out = number(node_); }
  void operator()(std::optional<double>* out) const { *out = number(node_); }
  void operator()(int* out) const { *out = to_int(node_); }
  void operator()(std::optional<int>* out) const { *out = to_int(node_); }
  void operator()(std::uint64_t* out) const {
    const std::int64_t value = integer(node_);
    if (value < 0) diag_.fail(key_, "must be >= 0, got " + describe(node_));
    *out = static_cast<std::uint64_t>(value);
  }
  void operator()(bool* out) const {
    const auto* value = node_.as_boolean();
    if (value == nullptr) type_error(node_, "a boolean (true or false)");
    *out = value->get();
  }
  void operator()(std::string* out) const { *out = string(node_); }
  void operator()(Vec3* out) const {
    const toml::array& list = array(node_, "an array of 3 numbers");
    if (list.size() != 3) type_error(node_, "an array of 3 numbers");
    for (std::size_t i = 0; i < 3; ++i) (*out)[i] = number(*list.get(i));
  }
  void operator()(std::vector<int>* out) const {
    out->clear();
    for (const toml::node& entry : array(node_, "an array of integers")) {
      out->push_back(to_int(entry));
    }
  }
  void operator()(std::optional<std::vector<int>>* out) const { (*this)(&out->emplace()); }
  void operator()(IntLists* out) const {
    out->clear();
    for (const toml::node& entry : array(node_, "an array of integer arrays")) {
      std::vector<int>& list = out->emplace_back();
      for (const toml::node& value : array(entry, "an array of integer arrays")) {
        list.push_back(to_int(value));
      }
    }
  }
  void operator()(Strings* out) const {
    out->clear();
    for (const toml::node& entry : array(node_, "an array of strings")) {
      out->push_back(string(entry));
    }
  }
  void operator()(Axes* out) const {
    *out = {false, false, false};
    for (const toml::node& entry : array(node_, "an array of axis names")) {
      const std::string axis = string(entry);
      if (axis != "x" && axis != "y" && axis != "z") {
        diag_.fail(key_, "entries must be \"x\", \"y\" or \"z\", got " + describe(entry), &entry);
      }
      bool& flag = (*out)[static_cast<std::size_t>(axis[0] - 'x')];
      if (flag) diag_.fail(key_, "axis \"" + axis + "\" is listed twice", &entry);
      flag = true;
    }
  }

 private:
  [[noreturn]] void type_error(const toml::node& node, const std::string& expected) const {
    diag_.fail(key_, "expected " + expected + ", got " + describe(node), &node);
  }
  // An integer is accepted where a float is expected: `density = 2000` is natural to write.
  double number(const toml::node& node) const {
    double value = 0.0;
    if (const auto* x = node.as_floating_point()) {
      value = x->get();
    } else if (const auto* i = node.as_integer()) {
      value = static_cast<double>(i->get());
    } else {
      type_error(node, "a number");
    }
    if (!std::isfinite(value)) diag_.fail(key_, "must be a finite number", &node);
    return value;
  }
  std::int64_t integer(const toml::node& node) const {
    const auto* value = node.as_integer();
    if (value == nullptr) type_error(node, "an integer");
    return value->get();
  }
  int to_int(const toml::node& node) const {
    const std::int64_t value = integer(node);
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
      diag_.fail(key_, "integer " + std::to_string(value) + " is too large", &node);
    }
    return static_cast<int>(value);
  }
  std::string string(const toml::node& node) const {
    const auto* value = node.as_string();
    if (value == nullptr) type_error(node, "a string");
    return value->get();
  }
  const toml::array& array(const toml::node& node, const std::string& expected) const {
    const auto* value = node.as_array();
    if (value == nullptr) type_error(node, expected);
    return *value;
  }

  const Diagnostics& diag_;
  std::string_view key_;
  const toml::node& node_;
};

// The contact laws' keys, declared by their parts, follow contact.normal in the
// registry's order.
void insert_contact_law_fields(std::vector<Field>& fields, ContactInput& c) {
  const std::vector<std::string>& law_keys = contact_law_key_names();
  std::vector<Field> law_fields;
  for (std::size_t k = 0; k < law_keys.size(); ++k)
    law_fields.push_back({law_keys[k], &c.parameters[registered_law_keys()[k].name]});
  const auto normal = std::find_if(fields.begin(), fields.end(),
                                   [](const Field& f) { return f.key == "contact.normal"; });
  fields.insert(normal + 1, law_fields.begin(), law_fields.end());
}

// The [packing] keys and its [packing.polydispersity] table's.
std::vector<Field> packing_fields(PackingInput& p) {
  PolydispersityInput& poly = p.polydispersity;
  return {
      {"packing.type", &p.type},
      {"packing.path", &p.path},
      {"packing.orientation", &p.orientation},
      {"packing.radius", &p.radius},
      {"packing.nx", &p.nx},
      {"packing.ny", &p.ny},
      {"packing.layers", &p.layers},
      {"packing.overlap", &p.overlap},
      {"packing.periodic", &p.periodic},
      {"packing.fixed_layers", &p.fixed_layers},
      {"packing.lattice_spacing", &p.lattice_spacing},
      {"packing.velocity_std", &p.velocity_std},
      {"packing.velocity_seed", &p.velocity_seed},
      // Lets --set switch off a [packing.polydispersity] table written in the file.
      {"packing.polydispersity.enabled", &poly.enabled},
      {"packing.polydispersity.distribution", &poly.distribution},
      {"packing.polydispersity.half_width", &poly.half_width},
      {"packing.polydispersity.std_dev", &poly.std_dev},
      {"packing.polydispersity.min_radius", &poly.min_radius},
      {"packing.polydispersity.max_radius", &poly.max_radius},
      {"packing.polydispersity.seed", &poly.seed},
  };
}

}  // namespace

const std::vector<std::string>& contact_law_key_names() {
  // Kept for the program's life: a Field holds a view of its key.
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const LawKey& key : registered_law_keys()) out.push_back(contact_key(key.name));
    return out;
  }();
  return names;
}

std::vector<Field> fields_of(Input& in) {
  ContactInput& c = in.contact;
  SourceInput& s = in.source;
  std::vector<Field> fields = {
      {"particles.density", &in.particles.density},
      {"contact.normal", &c.normal},
      {"contact.lever_arm", &c.lever_arm},
      {"background.gamma_b", &in.background.gamma_b},
      {"background.gamma_br", &in.background.gamma_br},
      {"relax.enabled", &in.relax.enabled},
      {"relax.ekin_epot_ratio", &in.relax.ekin_epot_ratio},
      {"relax.force_residual", &in.relax.force_residual},
      {"relax.max_time", &in.relax.max_time},
      {"relax.gamma_b", &in.relax.gamma_b},
      {"relax.method", &in.relax.method},
      {"relax.gamma_br", &in.relax.gamma_br},
      {"source.type", &s.type},
      {"source.layer", &s.layer},
      {"source.velocity", &s.velocity},
      {"source.angular_velocity", &s.angular_velocity},
      {"source.displacement", &s.displacement},
      {"source.modes", &s.modes},
      {"source.amplitude", &s.amplitude},
      {"source.standing_wave_z", &s.standing_wave_z},
      {"source.period", &s.period},
      {"source.wall", &s.wall},
      {"source.wall_amplitude", &s.wall_amplitude},
      {"run.dt", &in.run.dt},
      {"run.duration", &in.run.duration},
      {"run.allow_large_dt", &in.run.allow_large_dt},
      {"neighbor.skin", &in.neighbor.skin},
      {"output.file", &in.output.file},
      {"output.interval", &in.output.interval},
      {"output.snapshot_every", &in.output.snapshot_every},
      {"output.checkpoint_every", &in.output.checkpoint_every},
      {"output.progress", &in.output.progress},
      {"eigen.method", &in.eigen.method},
      {"eigen.rotations", &in.eigen.rotations},
      {"eigen.f_min", &in.eigen.f_min},
      {"eigen.f_max", &in.eigen.f_max},
      {"eigen.dos_bins", &in.eigen.dos_bins},
      {"eigen.dos_estimator", &in.eigen.dos_estimator},
      {"eigen.kpm_moments", &in.eigen.kpm_moments},
      {"eigen.kpm_vectors", &in.eigen.kpm_vectors},
      {"eigen.kpm_count_error", &in.eigen.kpm_count_error},
      {"eigen.kpm_seed", &in.eigen.kpm_seed},
      {"eigen.count_checks", &in.eigen.count_checks},
      {"eigen.eigenvectors", &in.eigen.eigenvectors},
      {"eigen.dispersion_bins", &in.eigen.dispersion_bins},
      {"modes.sets", &in.modes.sets},
      {"modes.fields", &in.modes.fields},
      {"modes.early_steps", &in.modes.early_steps},
      {"modes.fit_first", &in.modes.fit_first},
      {"modes.fit_last", &in.modes.fit_last},
      {"analysis.field", &in.analysis.field},
      {"analysis.fit_layers", &in.analysis.fit_layers},
      {"analysis.window", &in.analysis.window},
      {"analysis.dispersion_layers", &in.analysis.dispersion_layers},
      {"analysis.phi", &in.analysis.phi},
      {"analysis.cutoff_factor", &in.analysis.cutoff_factor},
      {"analysis.srt_layers", &in.analysis.srt_layers},
      {"analysis.noise_floor", &in.analysis.noise_floor},
      {"analysis.arrival_threshold", &in.analysis.arrival_threshold},
  };
  const std::vector<Field> packing = packing_fields(in.packing);
  fields.insert(fields.begin() + 1, packing.begin(), packing.end());
  insert_contact_law_fields(fields, c);
  const auto run =
      std::find_if(fields.begin(), fields.end(), [](const Field& f) { return f.key == "run.dt"; });
  std::vector<Field> walls_and_units = wall_fields(in.walls);
  const std::vector<Field> units = unit_fields(in.units);
  walls_and_units.insert(walls_and_units.end(), units.begin(), units.end());
  fields.insert(run, walls_and_units.begin(), walls_and_units.end());
  return fields;
}

void read_fields(const toml::table& root, Input& in, const Diagnostics& diag) {
  // The table's presence switches polydispersity on; an explicit `enabled` read below wins.
  in.packing.polydispersity.enabled = diag.find("packing.polydispersity") != nullptr;
  // Likewise a wall table, even an empty one, puts its wall in.
  mark_present_walls(in.walls, diag);
  for (const Field& field : fields_of(in)) {
    if (const toml::node* node = toml::at_path(root, field.key).node()) {
      std::visit(FieldReader(diag, field.key, *node), field.target);
    }
  }
}

std::vector<std::string> known_keys() {
  Input scratch;
  std::vector<std::string> keys;
  for (const Field& field : fields_of(scratch)) keys.emplace_back(field.key);
  return keys;
}

std::vector<std::string> known_tables() {
  std::vector<std::string> tables(kTables.begin(), kTables.end());
  for (const std::string& wall : wall_table_names()) tables.push_back(wall);
  return tables;
}

bool is_known_table(std::string_view key) {
  const std::vector<std::string>& walls = wall_table_names();
  return std::find(kTables.begin(), kTables.end(), key) != kTables.end() ||
         std::find(walls.begin(), walls.end(), key) != walls.end();
}

}  // namespace granwave::config_detail
