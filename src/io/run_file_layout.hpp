#pragma once
// Naming conventions of the run file's /signals group, shared by writer and reader.
// Private to the io layer.
#include <string>
#include <string_view>
#include <vector>

#include "granwave/io/hdf5_handles.hpp"

namespace granwave::io_detail {

// A field name becomes an HDF5 link name and an entry of a comma-separated list, and must
// not collide with the fixed members of /signals (time, layer_z, global).
bool is_valid_field_name(std::string_view name);

// /signals attributes `layer_fields` and `global_fields` hold the names comma-separated.
std::string join_field_names(const std::vector<std::string>& names);
std::vector<std::string> split_field_names(std::string_view joined);

// The `units` attribute of a signal field, from its name; nullptr when not known.
const char* field_units(std::string_view name, bool global);

// Units of a dataset: its `units` attribute (nothing when `units` is null). Units of a
// numeric attribute <name>: a string attribute <name>_units beside it on the same object
// (docs/file-format.md, "Units").
void write_units(hid_t object, const char* units);
void write_attribute_units(hid_t object, const char* attribute, const char* units);

// /signals as xarray and netCDF readers expect it: `time` and `layer` (the layer indices,
// written here) become HDF5 dimension scales, attached to axis 0 and 1 of every per-layer
// field, axis 0 of every global series and axis 0 of layer_z; the per-layer fields name
// layer_z in a `coordinates` attribute. Only attributes change: the data stay as written.
void attach_signal_scales(hid_t signals, hid_t time, hid_t layer_z,
                          const std::vector<hid_t>& layer_fields,
                          const std::vector<hid_t>& global_fields);

}  // namespace granwave::io_detail
