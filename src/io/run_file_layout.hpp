#pragma once
// Naming conventions of the run file's /signals group, shared by writer and reader.
// Private to the io layer.
#include <string>
#include <string_view>
#include <vector>

namespace granwave::io_detail {

// A field name becomes an HDF5 link name and an entry of a comma-separated list, and must
// not collide with the fixed members of /signals (time, layer_z, global).
bool is_valid_field_name(std::string_view name);

// /signals attributes `layer_fields` and `global_fields` hold the names comma-separated.
std::string join_field_names(const std::vector<std::string>& names);
std::vector<std::string> split_field_names(std::string_view joined);

// The `units` attribute of a signal field, from its name; nullptr when not known.
const char* field_units(std::string_view name, bool global);

}  // namespace granwave::io_detail
