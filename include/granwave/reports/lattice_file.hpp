#pragma once
// The HDF5 file of `granwave lattice` (layout in docs/file-format.md, "Lattice file").
#include <string>

#include "granwave/lattice/dispersion.hpp"

namespace granwave {

struct LatticeResult {
  BlochParameters parameters;
  double contact_distance = 0.0;  // s [m]
  double zone_edge = 0.0;         // along the direction [rad/m]
  Dispersion dispersion;
  LongWaveSpeeds slopes;
  std::string input_toml;  // the input after overrides
};

// Writes `path` through a temporary file renamed into place at the end, so `path` is
// either absent, an older file, or complete (root attribute complete = 1).
void write_lattice_file(const std::string& path, const LatticeResult& result,
                        const std::string& version);

// Reads back what write_lattice_file wrote (for tests and tools); throws on a file that
// is not a complete lattice file.
LatticeResult read_lattice_file(const std::string& path);

}  // namespace granwave
