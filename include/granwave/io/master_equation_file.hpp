#pragma once
// The file of `granwave master-equation --out FILE.h5` (layout in docs/file-format.md,
// "Master-equation files"): the energy fractions q(kappa, t) of the linear master equation.
// Written under FILE.h5.partial and renamed into place once complete, so FILE.h5 is either
// absent, an older file, or whole (root attribute complete = 1).
#include <cstdint>
#include <string>
#include <vector>

namespace granwave {

struct MasterEquationRecord {
  std::string granwave_version;
  std::string rates = "linear_growth";  // how b^i_j was made: c_hat kappa_i kappa_j
  std::string method;                   // solver: "symmetric_eigen" or "uniformization"
  std::int64_t bands = 0;               // B
  double c_hat = 0;                     // s^-2
  std::vector<std::int64_t> modes;      // inserted mode numbers, equal shares of q at t = 0
  std::vector<double> time;             // [S] s
  std::vector<double> tau;              // [S] s^2, tau = t^2
  std::vector<double> q;                // [S, B] energy fraction of band kappa = column + 1
};

void write_master_equation_file(const std::string& path, const MasterEquationRecord& record);
// Throws std::runtime_error naming the file if it is not a complete master-equation file.
MasterEquationRecord read_master_equation_file(const std::string& path);

}  // namespace granwave
