#pragma once
// `granwave eigen` without the command line: from a packing and the [eigen] / [contact]
// input to the contents of the eigen file. Collective over `comm`; every rank passes the
// same whole packing (built or loaded, relaxed or not: only positions, radii, masses and
// fixed flags are used).
#include <mpi.h>

#include "granwave/config/input.hpp"
#include "granwave/eigen/eigen_file.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

// The frozen network's springs for the input's contact law, asked of the contact-law
// registry. Throws InputError for a law without one stiffness for every contact (Hertz,
// Luding) and for rotations without a tangential spring.
SpringModel spring_model(const Input& input);

// Throws InputError (through input.error) for what the eigen analysis cannot do (a
// nonlinear contact law, a packing without free particles).
EigenFileRecord analyse_modes(const Input& input, const Packing& packing, MPI_Comm comm);

// How many of eigen.count_checks exact counts are run for n_dofs: their factorisations grow
// with the packing, so large ones get fewer (docs/input-reference.md, count_checks).
int affordable_count_checks(int asked, std::int64_t n_dofs);

// The largest DOS peaks (Hz) and frequency range reported by --json.
struct EigenSummary {
  std::int64_t n_dofs = 0, n_modes = 0;
  double f_min_hz = 0.0, f_max_hz = 0.0;
  std::vector<double> dos_peaks_hz;
};
EigenSummary summarise(const EigenFileRecord& record, int n_peaks = 5);

}  // namespace granwave
