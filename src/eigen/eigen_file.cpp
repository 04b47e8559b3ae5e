#include "granwave/eigen/eigen_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"

namespace granwave {

namespace {

using Dims = std::vector<hsize_t>;

void put(hid_t group, const std::string& name, const std::vector<double>& values, const Dims& dims,
         const char* units = nullptr) {
  h5::Dataset set = h5::write_dataset<double>(group, name, values, dims);
  if (units) h5::write_string_attribute(set.get(), "units", units);
}

hsize_t size(const std::vector<double>& v) { return static_cast<hsize_t>(v.size()); }

void write_contents(hid_t root, const EigenFileRecord& r) {
  h5::write_string_attribute(root, "granwave_version", r.granwave_version);
  h5::write_string_attribute(root, "input", r.input_toml);
  h5::write_int_attribute(root, "mpi_ranks", r.mpi_ranks);
  write_file_kind(root, file_kind::eigen);
  h5::write_int_attribute(root, "complete", 0);

  h5::Group eigen = h5::open_or_create_group(root, "eigen");
  const hid_t g = eigen.get();
  h5::write_string_attribute(g, "method", r.method);
  h5::write_int_attribute(g, "block_size", r.block_size);
  h5::write_int64_attribute(g, "n_dofs", r.n_dofs);
  h5::write_int64_attribute(g, "n_modes", static_cast<std::int64_t>(r.eigenvalue.size()));
  h5::write_int64_attribute(g, "n_particles", r.n_particles);
  h5::write_int64_attribute(g, "n_free_particles", r.n_free_particles);
  h5::write_int64_attribute(g, "n_contacts", r.n_contacts);
  h5::write_double_attribute(g, "eigenvalue_bound", r.eigenvalue_bound);
  h5::write_double_attribute(g, "wall_seconds", r.wall_seconds);
  h5::write_double_attribute(g, "network_seconds", r.phase_seconds.network);
  h5::write_double_attribute(g, "assembly_seconds", r.phase_seconds.assembly);
  h5::write_double_attribute(g, "spectrum_seconds", r.phase_seconds.spectrum);
  h5::write_double_attribute(g, "count_check_seconds", r.phase_seconds.count_checks);
  const hsize_t modes = size(r.eigenvalue);
  put(g, "eigenvalue", r.eigenvalue, {modes}, "rad^2/s^2");
  put(g, "frequency", r.frequency, {modes}, "Hz");
  h5::write_dataset<std::int64_t>(g, "dof_particle_id", r.dof_particle_id,
                                  {static_cast<hsize_t>(r.dof_particle_id.size())});
  put(g, "particle_position", r.particle_position, {size(r.particle_radius), 3}, "m");
  put(g, "particle_radius", r.particle_radius, {size(r.particle_radius)}, "m");
  put(g, "participation_ratio", r.participation_ratio, {size(r.participation_ratio)});

  h5::Group dos = h5::open_or_create_group(g, "dos");
  h5::write_string_attribute(dos.get(), "estimator", r.dos_estimator);
  put(dos.get(), "edges", r.dos_edges, {size(r.dos_edges)}, "Hz");
  put(dos.get(), "counts", r.dos_counts, {size(r.dos_counts)});
  h5::write_int_attribute(dos.get(), "count_checks_asked", r.count_checks_asked);
  put(dos.get(), "check_frequency", r.check_frequency, {size(r.check_frequency)}, "Hz");
  put(dos.get(), "check_exact_count", r.check_exact_count, {size(r.check_exact_count)});
  put(dos.get(), "check_estimated_count", r.check_estimated_count, {size(r.check_estimated_count)});
  if (!r.kpm_moments.empty()) {
    put(dos.get(), "kpm_moments", r.kpm_moments, {size(r.kpm_moments)});
    h5::write_int_attribute(dos.get(), "kpm_vectors", r.kpm_vectors);
    h5::write_double_attribute(dos.get(), "kpm_count_error", r.kpm_count_error);
  }

  if (r.n_wavenumbers > 0 && modes > 0) {
    h5::Group disp = h5::open_or_create_group(g, "dispersion");
    const hid_t d = disp.get();
    const hsize_t nl = static_cast<hsize_t>(r.n_wavenumbers);
    h5::write_double_attribute(d, "length", r.dispersion_length);
    std::vector<double> numbers(nl);
    for (hsize_t w = 0; w < nl; ++w) numbers[w] = static_cast<double>(w + 1);
    put(d, "wavenumber_index", numbers, {nl});
    put(d, "longitudinal", r.dispersion_longitudinal, {modes, nl});
    put(d, "transverse", r.dispersion_transverse, {modes, nl});
    put(d, "frequency_edges", r.dispersion_edges, {size(r.dispersion_edges)}, "Hz");
    const hsize_t bins = size(r.dispersion_edges) - 1;
    put(d, "image_longitudinal", r.image_longitudinal, {bins, nl});
    put(d, "image_transverse", r.image_transverse, {bins, nl});
  }
  if (!r.eigenvectors.empty())
    put(g, "eigenvectors", r.eigenvectors, {modes, static_cast<hsize_t>(r.n_dofs)});

  eigen.reset();
  h5::write_int_attribute(root, "complete", 1);
}

}  // namespace

void write_eigen_file(const std::string& path, const EigenFileRecord& r) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  // Staged: a rerun that fails leaves the previous eigen file as it was.
  write_staged_file(path, [&](hid_t root) { write_contents(root, r); });
}

}  // namespace granwave
