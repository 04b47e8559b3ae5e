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

// path + ".partial": where a file is written until it is complete. A run file is written
// there incrementally (readable, complete = 0, all the while) and moved to `path` only
// once it is marked complete, so a killed or failed rerun leaves the old `path` as it was.
std::string staging_path(const std::string& path);

// Moves the finished run file staging_path(path) to `path`, its XDMF sidecar with it
// (rewritten to name `path`).
void publish_run_file(const std::string& path);

// For continuing (`run --resume`) a run file that is in place: copies `path` to
// staging_path(path), where the continued run writes, so that a kill during the
// continuation leaves `path` untouched.
void copy_to_staging(const std::string& path);

}  // namespace granwave
