// The complete effective input, defaults included, written back as TOML, so that a run
// file says everything its run used even if defaults change in a later version.
#include <charconv>
#include <map>
#include <sstream>

#include "detail.hpp"

namespace granwave::config_detail {
namespace {

// Inserts `value` at a dotted key, creating the intermediate tables.
void insert_at(toml::table& root, std::string_view key, toml::node&& value) {
  toml::table* table = &root;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string_view::npos;
       dot = key.find('.', start = dot + 1)) {
    const std::string_view part = key.substr(start, dot - start);
    auto [it, inserted] = table->insert(part, toml::table{});
    table = it->second.as_table();
  }
  table->insert_or_assign(key.substr(start), std::move(value));
}

struct ToNode {
  toml::table& root;
  std::string_view key;

  void put(toml::node&& n) const { insert_at(root, key, std::move(n)); }
  void operator()(double* v) const { put(toml::value<double>(*v)); }
  void operator()(int* v) const { put(toml::value<std::int64_t>(*v)); }
  void operator()(std::uint64_t* v) const {
    put(toml::value<std::int64_t>(static_cast<std::int64_t>(*v)));
  }
  void operator()(bool* v) const { put(toml::value<bool>(*v)); }
  void operator()(std::string* v) const { put(toml::value<std::string>(*v)); }
  void operator()(std::optional<double>* v) const {
    if (*v) put(toml::value<double>(**v));
  }
  void operator()(std::optional<int>* v) const {
    if (*v) put(toml::value<std::int64_t>(**v));
  }
  void operator()(Vec3* v) const {
    toml::array a;
    for (double x : *v) a.push_back(x);
    put(std::move(a));
  }
  void operator()(std::vector<int>* v) const {
    toml::array a;
    for (int x : *v) a.push_back(static_cast<std::int64_t>(x));
    put(std::move(a));
  }
  // Unset: a default derived where it is used, so not recorded as if chosen.
  void operator()(std::optional<std::vector<int>>* v) const {
    if (*v) (*this)(&**v);
  }
  void operator()(IntLists* v) const {
    toml::array a;
    for (const std::vector<int>& list : *v) {
      toml::array inner;
      for (int x : list) inner.push_back(static_cast<std::int64_t>(x));
      a.push_back(std::move(inner));
    }
    put(std::move(a));
  }
  void operator()(Strings* v) const {
    toml::array a;
    for (const std::string& x : *v) a.push_back(x);
    put(std::move(a));
  }
  void operator()(Axes* v) const {
    toml::array a;
    for (int d = 0; d < 3; ++d)
      if ((*v)[d]) a.push_back(std::string(1, static_cast<char>('x' + d)));
    put(std::move(a));
  }
};

// False for a key of the random_loose lattice in another packing type's record, and for
// a gaussian key with other radii.
bool recorded_for_packing(std::string_view key, const PackingInput& p) {
  if (key == "packing.lattice_spacing" || key == "packing.velocity_std" ||
      key == "packing.velocity_seed")
    return p.type == "random_loose";
  if (key == "packing.polydispersity.std_dev" || key == "packing.polydispersity.min_radius" ||
      key == "packing.polydispersity.max_radius")
    return p.polydispersity.distribution == "gaussian";
  return true;
}

// A wall's keys are recorded for a present wall only, and only those its control reads
// (walls_rules.cpp refuses the others), so that the record reads back as the same input.
// Inputs without walls then read as before walls existed.
bool recorded_for_walls(std::string_view key, const WallsInput& walls) {
  for (std::size_t w = 0; w < kWallNames.size(); ++w) {
    const std::string& table = wall_table_names()[w];
    if (!key.starts_with(table + ".")) continue;
    const WallInput& wall = walls.wall[w];
    if (!wall.enabled) return false;
    const std::string_view name = key.substr(table.size() + 1);
    if (name == "pressure" || name == "mass" || name == "damping" || name == "pressure_final")
      return wall.control == "pressure";
    if (name == "ramp_time") return wall.control == "pressure" && wall.pressure_final;
    if (name == "amplitude" || name == "period") return wall.control == "cosine_step";
    if (name == "start") return wall.control != "fixed";
    return true;
  }
  return true;
}

// The record is SI whatever [units] said (the file contract): an input in reduced units is
// stored converted, as an SI input, and says so in a comment. Two inputs that convert to
// the same SI values are then the same trajectory, and the record reads back as the same
// input.
std::string units_comment(const UnitsInput& u) {
  if (u.system != "reduced") return {};
  return "# Written in reduced units (units.length = " + format_number(u.length) +
         " m, units.mass = " + format_number(u.mass) +
         " kg, units.time = " + format_number(u.time) + " s), stored here converted to SI.\n";
}

}  // namespace

std::string effective_toml(const Input& in) {
  Input copy = in;
  toml::table root;
  for (const Field& field : fields_of(copy)) {
    // Keys of a disabled optional table are noise in the record of a run.
    if (field.key.starts_with("packing.polydispersity.") &&
        field.key != "packing.polydispersity.enabled" && !in.packing.polydispersity.enabled)
      continue;
    // The default orientation is left out, so inputs from before the key read the same.
    if (field.key == "packing.orientation" && in.packing.orientation == "z") continue;
    // Likewise the keys that only one packing type or radius distribution reads.
    if (!recorded_for_packing(field.key, in.packing)) continue;
    if (!recorded_for_walls(field.key, in.walls)) continue;
    if (field.key.starts_with("units.")) continue;  // stored in SI: see units_comment
    const bool wall_source = field.key == "source.wall" || field.key == "source.wall_amplitude";
    if (wall_source && in.source.type != "wall_cosine") continue;
    std::visit(ToNode{root, field.key}, field.target);
  }
  std::ostringstream text;
  text << units_comment(in.units) << root;
  return text.str();
}

}  // namespace granwave::config_detail

namespace granwave {

std::string trajectory_toml(const std::string& toml_text) {
  toml::table root = toml::parse(toml_text);
  // The sampling interval stays: it also sets the default time step.
  const auto interval = root["output"]["interval"].value<double>();
  root.erase("output");
  root.erase("analysis");
  if (interval) root.insert("output", toml::table{{"interval", *interval}});
  if (toml::table* run = root["run"].as_table()) run->erase("duration");
  root.erase("eigen");  // read by `granwave eigen` only
  root.erase("modes");  // read by `granwave modes` only
  std::ostringstream text;
  text << root;
  return text.str();
}

}  // namespace granwave

namespace granwave {
namespace {

// Every leaf of `table` by its dotted key, written as TOML.
void flatten(const toml::table& table, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* inner = node.as_table()) {
      flatten(*inner, path, out);
      continue;
    }
    if (const auto* number = node.as_floating_point()) {
      // The shortest text that reads back as the same double (the stored input is written
      // with all 17 digits).
      char digits[32];
      const auto end = std::to_chars(digits, digits + sizeof digits, number->get()).ptr;
      out[path] = std::string(digits, end);
      continue;
    }
    std::ostringstream text;
    node.visit([&](const auto& value) { text << value; });
    out[path] = text.str();
  }
}

std::map<std::string, std::string> trajectory_leaves(const std::string& toml_text) {
  std::map<std::string, std::string> leaves;
  flatten(toml::parse(trajectory_toml(toml_text)), "", leaves);
  return leaves;
}

}  // namespace

std::vector<std::string> trajectory_differences(const std::string& stored_toml,
                                                const std::string& toml_text) {
  const auto before = trajectory_leaves(stored_toml), now = trajectory_leaves(toml_text);
  std::vector<std::string> differences;
  auto value_in = [](const std::map<std::string, std::string>& leaves, const std::string& key) {
    const auto it = leaves.find(key);
    return it == leaves.end() ? std::string("(not set)") : it->second;
  };
  std::map<std::string, bool> keys;
  for (const auto& [key, value] : before) keys[key] = true;
  for (const auto& [key, value] : now) keys[key] = true;
  for (const auto& [key, unused] : keys) {
    const std::string was = value_in(before, key), is = value_in(now, key);
    if (was != is) differences.push_back(key + " = " + was + " in the file, " + is + " now");
  }
  return differences;
}

}  // namespace granwave
