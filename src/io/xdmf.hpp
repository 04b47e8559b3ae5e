#pragma once
// The XDMF sidecar that lets ParaView (or VisIt) open the particle snapshots of a run file
// directly: one Temporal collection of Polyvertex grids, one per snapshot, whose arrays
// point into the HDF5 file. Private to the io layer.
#include <cstdint>
#include <span>
#include <string>

#include "granwave/io/run_file.hpp"

namespace granwave::io_detail {

using XdmfSnapshotEntry = SnapshotEntry;

// The group name of snapshot `index`: six digits, zero padded.
std::string snapshot_group_name(int index);

// The XML text; `h5_reference` is the HDF5 file as the XDMF reader should find it
// (its name relative to the XDMF file's directory).
std::string xdmf_document(const std::string& h5_reference,
                          std::span<const XdmfSnapshotEntry> snapshots);

// Writes xdmf_document for `h5_path` to h5_path + ".xdmf", atomically: a reader sees either
// the old or the new sidecar, never a half-written one.
void write_xdmf_sidecar(const std::string& h5_path, std::span<const XdmfSnapshotEntry> snapshots);

// The sidecar of `from_h5`, now to be found as `to_h5` (a staged run file moved into place):
// rewritten to name `to_h5` and moved beside it. Without one, removes any sidecar of `to_h5`.
void move_xdmf_sidecar(const std::string& from_h5, const std::string& to_h5);

}  // namespace granwave::io_detail
