#pragma once
// Files that appear whole or not at all (packing, ensemble, modes, master-equation,
// lattice and analysis files): written under path + ".partial" and renamed into
// place once closed, so that a crash never leaves a file at `path` that looks complete.
#include <functional>
#include <string>

#include "granwave/io/hdf5_handles.hpp"

namespace granwave {

// Creates path + ".partial", lets `fill` write into its root group, closes it and renames
// it to `path`. On any failure the partial file is removed and the error rethrown.
void write_staged_file(const std::string& path, const std::function<void(hid_t root)>& fill);

}  // namespace granwave
