#pragma once
// The eigen output file (docs/file-format.md "Eigen file"): root attributes like a run
// file's (`complete` = 1 only once everything is written) and the /eigen group.
#include <cstdint>
#include <string>
#include <vector>

namespace granwave {

// Where the wall time went on rank 0: the frozen network (neighbour search), the assembly
// of K and M with the Gershgorin bound, the modes or the DOS estimate, the count checks.
struct PhaseSeconds {
  double network = 0.0, assembly = 0.0, spectrum = 0.0, count_checks = 0.0;
};

struct EigenFileRecord {
  std::string granwave_version, input_toml, method, dos_estimator;
  int mpi_ranks = 1;
  int block_size = 3;
  std::int64_t n_dofs = 0, n_particles = 0, n_free_particles = 0, n_contacts = 0;
  double eigenvalue_bound = 0.0;  // Gershgorin bound of omega^2
  double wall_seconds = 0.0;
  PhaseSeconds phase_seconds;
  std::vector<double> eigenvalue, frequency;  // [n_modes], increasing
  std::vector<std::int64_t> dof_particle_id;  // [n_dofs / block_size]
  // The frozen packing, so that a run file can be checked to come from the same one.
  std::vector<double> particle_position, particle_radius;  // [n_free, 3], [n_free]
  std::vector<double> participation_ratio;                 // [n_modes]
  std::vector<double> dos_edges, dos_counts;               // [bins + 1], [bins]
  std::vector<double> check_frequency, check_exact_count, check_estimated_count;
  std::vector<double> kpm_moments;  // method "dos" with the kpm estimator
  int count_checks_asked = 0;       // eigen.count_checks; check_* hold the ones affordable
  int kpm_vectors = 0;              // random vectors used
  double kpm_count_error = 0.0;     // their bound on the counts' standard error / n_dofs
  int n_wavenumbers = 0;            // dispersion N_l = 1 .. n_wavenumbers
  double dispersion_length = 0.0;   // L of eq. 5.17 [m]
  std::vector<double> dispersion_longitudinal, dispersion_transverse;  // [n_modes, N_l]
  std::vector<double> dispersion_edges;                                // [bins + 1]
  std::vector<double> image_longitudinal, image_transverse;            // [bins, N_l]
  std::vector<double> eigenvectors;  // [n_modes, n_dofs] when asked for
};

// Writes the whole file (truncating `path`); serial, one process.
void write_eigen_file(const std::string& path, const EigenFileRecord& record);

}  // namespace granwave
