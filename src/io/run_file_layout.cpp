// Naming conventions of /signals (see run_file_layout.hpp).
#include "run_file_layout.hpp"

namespace granwave::io_detail {

bool is_valid_field_name(std::string_view name) {
  if (name.empty() || name == "." || name == "time" || name == "layer_z" || name == "layer" ||
      name == "global") {
    return false;
  }
  return name.find_first_of(",/") == std::string_view::npos;
}

std::string join_field_names(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) {
    if (!joined.empty()) joined += ',';
    joined += name;
  }
  return joined;
}

std::vector<std::string> split_field_names(std::string_view joined) {
  std::vector<std::string> names;
  while (!joined.empty()) {
    const std::size_t comma = joined.find(',');
    const std::string_view name = joined.substr(0, comma);
    if (!name.empty()) names.emplace_back(name);
    if (comma == std::string_view::npos) break;
    joined.remove_prefix(comma + 1);
  }
  return names;
}

const char* field_units(std::string_view name, bool global) {
  // Global counts and ratios are dimensionless.
  if (global && (name == "coordination_number" || name == "n_contacts" || name == "clapping")) {
    return "1";
  }
  if (global && name.starts_with("wall_")) {
    // wall_<name>_<quantity> (simulation/wall_setup.hpp)
    if (name.ends_with("_position")) return "m";
    if (name.ends_with("_velocity")) return "m/s";
    if (name.find("_force_") != std::string_view::npos) return "N";
    if (name.ends_with("_stress") || name.ends_with("_pressure")) return "Pa";
    if (name.ends_with("_contacts")) return "1";
  }
  if (name.starts_with("u_")) return "m";
  if (name.starts_with("v_")) return "m/s";
  if (name.starts_with("w_")) return "rad/s";
  if (name.starts_with("ekin") || name.starts_with("epot")) return "J";
  if (name.starts_with("sigma_")) return "Pa";
  return nullptr;
}

}  // namespace granwave::io_detail
