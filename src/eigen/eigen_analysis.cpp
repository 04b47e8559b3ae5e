#include "granwave/eigen/eigen_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "granwave/contact/registry.hpp"
#include "granwave/eigen/mode_analysis.hpp"
#include "granwave/eigen/petsc_system.hpp"
#include "granwave/eigen/spectrum.hpp"

namespace granwave {

SpringModel spring_model(const Input& input) {
  const NormalLawEntry* normal = find_normal_law(input.contact.normal);
  if (normal == nullptr || normal->linearisation != Linearisation::constant)
    throw input.error("contact.normal",
                      "granwave eigen needs linear contacts (two-sided springs k_n, k_t), got \"" +
                          input.contact.normal + "\"");
  const LawParameters& values = input.contact.parameters;
  const double kt = tangential_law_for(values).tangent_stiffness(values);
  if (input.eigen.rotations && kt <= 0.0)
    throw input.error("eigen.rotations",
                      "rotations couple to translations only through contact.kt > 0");
  // One spring for every contact: the law's stiffness does not depend on the overlap.
  const double kn = normal->at_rest(values, input.packing.overlap).stiffness;
  return {kn, kt, input.eigen.rotations, lever_arm_named(input.contact.lever_arm)};
}

namespace {

// Dispersion amplitudes and eigenvectors of every mode, accumulated on rank 0.
class ModeCollector {
 public:
  ModeCollector(const FrozenNetwork& net, int n_wavenumbers, bool keep_vectors,
                EigenFileRecord& record)
      : net_(net),
        keep_vectors_(keep_vectors),
        record_(record),
        fitter_(z_of(net), length_of(net), n_wavenumbers) {}

  void operator()(double, std::span<const double> vector) {
    if (vector.empty()) return;  // not rank 0
    const int bs = net_.model.block_size();
    const std::size_t blocks = static_cast<std::size_t>(net_.n_blocks());
    std::vector<double> component(blocks), amplitude(fitter_.n_wavenumbers());
    for (int axis : {2, 0}) {
      for (std::size_t b = 0; b < blocks; ++b) component[b] = vector[b * bs + axis];
      fitter_.fit(component, amplitude);
      auto& out = axis == 2 ? record_.dispersion_longitudinal : record_.dispersion_transverse;
      out.insert(out.end(), amplitude.begin(), amplitude.end());
    }
    record_.participation_ratio.push_back(
        participation_ratio(vector, net_.block_mass, net_.model.block_size()));
    if (keep_vectors_)
      record_.eigenvectors.insert(record_.eigenvectors.end(), vector.begin(), vector.end());
  }

 private:
  static std::vector<double> z_of(const FrozenNetwork& net) {
    std::vector<double> z;
    for (const Vec3& r : net.block_position) z.push_back(r.z);
    return z;
  }
  static double length_of(const FrozenNetwork& net) { return net.box.length(2); }

  const FrozenNetwork& net_;
  bool keep_vectors_;
  EigenFileRecord& record_;
  DispersionFitter fitter_;
};

// Sum of R^2 over the modes of each frequency bin: over a degenerate eigenspace this does
// not depend on which orthonormal basis the solver returned.
std::vector<double> binned_power(const std::vector<double>& frequency,
                                 const std::vector<double>& amplitude, int n_wavenumbers, double hi,
                                 int bins) {
  std::vector<double> image(static_cast<std::size_t>(bins) * n_wavenumbers, 0.0);
  for (std::size_t e = 0; e < frequency.size(); ++e) {
    const int b = std::min(bins - 1, static_cast<int>(frequency[e] / hi * bins));
    for (int w = 0; w < n_wavenumbers; ++w) {
      const double r = amplitude[e * n_wavenumbers + w];
      image[b * n_wavenumbers + w] += r * r;
    }
  }
  return image;
}

}  // namespace

int affordable_count_checks(int asked, std::int64_t n_dofs) {
  // Each exact count is a sparse Cholesky factorisation of K - sigma M, about 1.6 s of CPU
  // per 200,000 DOFs here and far more memory than the estimate: all of them together
  // factorise at most this many DOFs (5 checks at 201,600 DOFs, 1 at 1M, none above 1.2M).
  constexpr double kFactorisedDofs = 1.2e6;
  const double affordable = std::floor(kFactorisedDofs / static_cast<double>(n_dofs));
  return static_cast<int>(std::min<double>(asked, affordable));
}

namespace {

// What the count checks need to know of the spectrum computed before them.
struct SpectrumRange {
  double f_hi = 0.0;          // Hz, top of the analysed range
  double count_offset = 0.0;  // eigenvalues below the computed interval
  ChebyshevMoments kpm;       // the KPM estimator's moments, if used
};

// method = "all" or "interval": the eigenpairs themselves, their DOS and dispersion images.
void compute_modes(const DistributedSystem& system, const FrozenNetwork& net,
                   const Packing& packing, const EigenInput& e, int rank, SpectrumRange& range,
                   EigenFileRecord& r) {
  const double bound = system.eigenvalue_bound() * 1.001;
  // Just below zero, so that the zero modes of free or fully periodic packings are inside
  // and the shift is never singular.
  const double below_zero = -1e-3 * bound;
  double lo = below_zero, hi = bound;
  if (e.method == "interval") {
    lo = e.f_min > 0.0 ? eigenvalue_of_frequency(e.f_min) : below_zero;
    hi = eigenvalue_of_frequency(e.f_max);
    range.f_hi = e.f_max;
    if (e.f_min > 0.0)
      range.count_offset = static_cast<double>(count_eigenvalues_below(system, lo));
  }
  ModeCollector collect(net, packing.n_layers / 2, e.eigenvectors, r);
  r.eigenvalue = eigenpairs_in_interval(
      system, lo, hi, true, [&](double v, std::span<const double> x) { collect(v, x); });
  for (double v : r.eigenvalue) r.frequency.push_back(frequency_of_eigenvalue(v));
  r.dos_estimator = "modes";
  const double f_lo = e.method == "interval" ? e.f_min : 0.0;
  r.dos_edges = bin_edges(f_lo, range.f_hi, e.dos_bins);
  r.dos_counts = histogram(r.frequency, f_lo, range.f_hi, e.dos_bins);
  r.n_wavenumbers = packing.n_layers / 2;
  r.dispersion_length = net.box.length(2);
  // Slightly above the highest mode, so that no bin edge falls on a lattice frequency
  // (a degenerate cluster split by rounding would make the image rank-dependent).
  const double image_hi = r.frequency.empty() ? 1.0 : r.frequency.back() * (1.0 + 1e-6);
  r.dispersion_edges = bin_edges(0.0, image_hi, e.dispersion_bins);
  if (rank == 0) {
    r.image_longitudinal = binned_power(r.frequency, r.dispersion_longitudinal, r.n_wavenumbers,
                                        image_hi, e.dispersion_bins);
    r.image_transverse = binned_power(r.frequency, r.dispersion_transverse, r.n_wavenumbers,
                                      image_hi, e.dispersion_bins);
  }
}

// method = "dos": the density of states from eigenvalue counts (exact, by inertia) or KPM.
void estimate_density_of_states(const DistributedSystem& system, const EigenInput& e,
                                SpectrumRange& range, EigenFileRecord& r) {
  if (e.f_max > 0.0) range.f_hi = e.f_max;
  r.dos_estimator = e.dos_estimator;
  r.dos_edges = bin_edges(0.0, range.f_hi, e.dos_bins);
  std::vector<double> below(r.dos_edges.size(), 0.0);
  if (e.dos_estimator == "kpm") {
    r.kpm_vectors =
        e.kpm_vectors > 0 ? e.kpm_vectors : kpm_vectors_for(r.n_dofs, e.kpm_count_error);
    r.kpm_count_error = kpm_count_error_of(r.n_dofs, r.kpm_vectors);
    range.kpm = kpm_moments(system, e.kpm_moments, r.kpm_vectors, e.kpm_seed);
    r.kpm_moments = range.kpm.mu;
    for (std::size_t k = 0; k < below.size(); ++k)
      below[k] = kpm_count_below(range.kpm, eigenvalue_of_frequency(r.dos_edges[k]));
  } else {
    // Exact counts at every bin edge; the lowest edge (0) counts nothing below it.
    for (std::size_t k = 1; k < below.size(); ++k)
      below[k] = static_cast<double>(
          count_eigenvalues_below(system, eigenvalue_of_frequency(r.dos_edges[k])));
    if (e.f_max <= 0.0) below.back() = static_cast<double>(r.n_dofs);
  }
  for (std::size_t k = 0; k + 1 < below.size(); ++k)
    r.dos_counts.push_back(below[k + 1] - below[k]);
}

// eigen.count_checks: the exact count below a few frequencies against the estimator's.
void check_counts(const DistributedSystem& system, const EigenInput& e, const SpectrumRange& range,
                  EigenFileRecord& r) {
  r.count_checks_asked = e.count_checks;
  const int checks = affordable_count_checks(e.count_checks, r.n_dofs);
  for (int c = 0; c < checks; ++c) {
    const double f = range.f_hi * (c + 1) / (checks + 1);
    const double lambda = eigenvalue_of_frequency(f);
    r.check_frequency.push_back(f);
    r.check_exact_count.push_back(static_cast<double>(count_eigenvalues_below(system, lambda)));
    double estimate = range.count_offset;
    if (!r.kpm_moments.empty()) {
      estimate = kpm_count_below(range.kpm, lambda);
    } else if (e.method == "dos") {
      estimate = r.check_exact_count.back();  // inertia: the estimator is the exact count
    } else {
      estimate += static_cast<double>(std::count_if(r.eigenvalue.begin(), r.eigenvalue.end(),
                                                    [&](double v) { return v < lambda; }));
    }
    r.check_estimated_count.push_back(estimate);
  }
}

}  // namespace

EigenFileRecord analyse_modes(const Input& input, const Packing& packing, MPI_Comm comm) {
  const auto start = std::chrono::steady_clock::now();
  const EigenInput& e = input.eigen;
  const SpringModel model = spring_model(input);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);

  auto seconds_since = [](std::chrono::steady_clock::time_point& mark) {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - mark).count();
    mark = now;
    return seconds;
  };
  auto mark = start;
  PhaseSeconds phases;
  const FrozenNetwork net = freeze_network(packing, model);
  phases.network = seconds_since(mark);
  // A loose gas (random_loose before any compression) has nothing to vibrate.
  if (net.n_contacts == 0)
    throw input.error("packing.type", "the packing (packing.type = \"" + input.packing.type +
                                          "\") has no contacts: every mode has zero frequency");
  if (net.n_blocks() < ranks)
    throw input.error("packing.fixed_layers",
                      "fewer free particles (" + std::to_string(net.n_blocks()) + ") than ranks");
  // AIJ with block size 3 (6): its 3-row inodes make the products faster here than the
  // blocked storage, whose products PETSc 3.18 runs through BLAS dgemv per block
  // (docs/performance.md, "Density of states").
  const DistributedSystem system(net, slab_block_range(net, packing, rank, ranks), comm);
  phases.assembly = seconds_since(mark);

  EigenFileRecord r;
  r.method = e.method;
  r.input_toml = input.toml_text;
  r.mpi_ranks = ranks;
  r.block_size = model.block_size();
  r.n_dofs = net.n_dofs();
  r.n_particles = static_cast<std::int64_t>(packing.particles.n_local());
  r.n_free_particles = net.n_blocks();
  r.n_contacts = net.n_contacts;
  r.eigenvalue_bound = system.eigenvalue_bound();
  for (std::size_t i : net.block_particle) {
    r.dof_particle_id.push_back(net.particles.id[i]);
    r.particle_radius.push_back(net.particles.radius[i]);
  }
  for (const Vec3& p : net.block_position)
    r.particle_position.insert(r.particle_position.end(), {p.x, p.y, p.z});

  SpectrumRange range;
  range.f_hi = frequency_of_eigenvalue(system.eigenvalue_bound() * 1.001);
  if (e.method == "all" || e.method == "interval")
    compute_modes(system, net, packing, e, rank, range, r);
  else
    estimate_density_of_states(system, e, range, r);
  phases.spectrum = seconds_since(mark);
  check_counts(system, e, range, r);
  phases.count_checks = seconds_since(mark);
  r.phase_seconds = phases;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MPI_Bcast(&r.wall_seconds, 1, MPI_DOUBLE, 0, comm);
  return r;
}

EigenSummary summarise(const EigenFileRecord& r, int n_peaks) {
  EigenSummary s;
  s.n_dofs = r.n_dofs;
  s.n_modes = r.method == "dos" ? r.n_dofs : static_cast<std::int64_t>(r.eigenvalue.size());
  if (!r.frequency.empty()) {
    s.f_min_hz = r.frequency.front();
    s.f_max_hz = r.frequency.back();
  } else if (!r.dos_edges.empty()) {
    // The DOS range that holds eigenvalues.
    std::size_t first = 0, last = r.dos_counts.size();
    while (first < r.dos_counts.size() && r.dos_counts[first] < 0.5) ++first;
    while (last > first && r.dos_counts[last - 1] < 0.5) --last;
    s.f_min_hz = r.dos_edges[first];
    s.f_max_hz = r.dos_edges[last];
  }
  if (!r.dos_counts.empty())
    s.dos_peaks_hz = largest_peaks(r.dos_counts, r.dos_edges.front(), r.dos_edges.back(), n_peaks);
  return s;
}

}  // namespace granwave
