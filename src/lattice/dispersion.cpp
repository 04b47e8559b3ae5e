#include "granwave/lattice/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "granwave/lattice/hermitian_eigen.hpp"

namespace granwave {

namespace {

using Vector6 = std::array<Complex, 6>;

struct Modes {
  std::array<double, kBranches> lambda{};  // omega^2
  std::array<Vector6, kBranches> vector{};
};

Vec3 unit(const Vec3& v) {
  const double length = std::sqrt(dot(v, v));
  if (!(length > 0.0)) throw std::invalid_argument("dispersion: zero wave-vector direction");
  return v * (1.0 / length);
}

Modes solve_at(const BondStar& star, const BlochParameters& p, const Matrix6& M,
               const Vec3& direction, double k) {
  const Eigenpairs6 e = solve_generalized_hermitian(bloch_stiffness(star, p, k * direction), M);
  Modes out;
  for (int j = 0; j < kBranches; ++j) {
    out.lambda[j] = e.values[j];
    for (int d = 0; d < 6; ++d) out.vector[j][d] = e.vectors(d, j);
  }
  return out;
}

// <x, y>_M for the diagonal mass matrix.
Complex inner(const Vector6& x, const Vector6& y, const Matrix6& M) {
  Complex sum = 0.0;
  for (int d = 0; d < 6; ++d) sum += std::conj(x[d]) * M(d, d).real() * y[d];
  return sum;
}

// Re-orders the modes of `next` (ascending, as LAPACK gives them) into the branch order
// of `previous`. Degenerate modes (equal lambda) span a subspace in which LAPACK's basis
// is arbitrary: there each branch gets the projection of its previous vector, so the
// eigenvectors, too, change continuously.
Modes follow(const Modes& previous, const Modes& next, const Matrix6& M) {
  double scale = 0.0;
  for (double l : next.lambda) scale = std::max(scale, std::abs(l));
  const double tolerance = 1e-11 * scale;
  std::array<int, kBranches> cluster{};
  for (int j = 1; j < kBranches; ++j)
    cluster[j] = cluster[j - 1] + (next.lambda[j] - next.lambda[j - 1] > tolerance ? 1 : 0);

  double overlap[kBranches][kBranches] = {};
  for (int i = 0; i < kBranches; ++i)
    for (int j = 0; j < kBranches; ++j)
      for (int jj = 0; jj < kBranches; ++jj)
        if (cluster[jj] == cluster[j])
          overlap[i][j] += std::norm(inner(previous.vector[i], next.vector[jj], M));

  std::array<int, kBranches> slot{}, best{};
  std::iota(slot.begin(), slot.end(), 0);
  double best_score = -1.0;
  do {
    double score = 0.0;
    for (int i = 0; i < kBranches; ++i) score += overlap[i][slot[i]];
    if (score > best_score + 1e-12) {
      best_score = score;
      best = slot;
    }
  } while (std::next_permutation(slot.begin(), slot.end()));

  Modes out;
  for (int i = 0; i < kBranches; ++i) {
    const int j = best[i];
    out.lambda[i] = next.lambda[j];
    Vector6 v{};
    for (int jj = 0; jj < kBranches; ++jj)
      if (cluster[jj] == cluster[j]) {
        const Complex c = inner(next.vector[jj], previous.vector[i], M);
        for (int d = 0; d < 6; ++d) v[d] += c * next.vector[jj][d];
      }
    // Orthogonal to the branches already placed in the same subspace.
    for (int e = 0; e < i; ++e)
      if (cluster[best[e]] == cluster[j]) {
        const Complex c = inner(out.vector[e], v, M);
        for (int d = 0; d < 6; ++d) v[d] -= c * out.vector[e][d];
      }
    double norm = std::sqrt(inner(v, v, M).real());
    if (norm < 1e-3) {  // lost the previous vector: fall back on LAPACK's
      v = next.vector[j];
      for (int e = 0; e < i; ++e)
        if (cluster[best[e]] == cluster[j]) {
          const Complex c = inner(out.vector[e], v, M);
          for (int d = 0; d < 6; ++d) v[d] -= c * out.vector[e][d];
        }
      norm = std::sqrt(inner(v, v, M).real());
    }
    for (int d = 0; d < 6; ++d) v[d] /= norm;
    out.vector[i] = v;
  }
  return out;
}

// Kinetic-energy shares of a mode split along and across the unit vector d:
// {translation along, translation across, spin along, spin across}.
std::array<double, 4> polarisation(const Vector6& v, const Matrix6& M, const Vec3& d) {
  std::array<double, 4> share{};
  for (int block = 0; block < 2; ++block) {
    const double weight = M(3 * block, 3 * block).real();
    double total = 0.0;
    Complex along = 0.0;
    for (int c = 0; c < 3; ++c) {
      total += std::norm(v[3 * block + c]);
      along += d[c] * v[3 * block + c];
    }
    share[2 * block] = weight * std::norm(along);
    share[2 * block + 1] = weight * (total - std::norm(along));
  }
  return share;
}

const char* label_of(const Vector6& v, const Matrix6& M, const Vec3& d) {
  static const char* kNames[4] = {"P", "S", "R_p", "R_s"};
  const auto share = polarisation(v, M, d);
  return kNames[std::max_element(share.begin(), share.end()) - share.begin()];
}

// Pure polarisations in the frame of d, M-normalised, in the branch order P, S, S, R_s,
// R_s, R_p. Degenerate modes (any LAPACK basis) are aligned to these before labelling.
Modes pure_polarisations(const Vec3& d, const Matrix6& M) {
  const Vec3 axis = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 t1 = unit(axis - dot(axis, d) * d);
  const Vec3 t2 = cross(d, t1);
  const std::array<Vec3, kBranches> direction = {d, t1, t2, t1, t2, d};
  Modes out;
  for (int b = 0; b < kBranches; ++b) {
    const int block = b < 3 ? 0 : 3;
    const double norm = std::sqrt(M(block, block).real());
    for (int c = 0; c < 3; ++c) out.vector[b][block + c] = direction[b][c] / norm;
  }
  return out;
}

double signed_root(double lambda) {
  return lambda >= 0.0 ? std::sqrt(lambda) : -std::sqrt(-lambda);
}

void record(Dispersion& out, std::size_t point, const Modes& modes, const Matrix6& M) {
  for (int b = 0; b < kBranches; ++b) {
    out.omega[point * kBranches + b] = signed_root(modes.lambda[b]);
    double total = 0.0;
    for (int d = 0; d < 6; ++d) total += M(d, d).real() * std::norm(modes.vector[b][d]);
    for (int d = 0; d < 6; ++d)
      out.content[(point * kBranches + b) * 6 + d] =
          M(d, d).real() * std::norm(modes.vector[b][d]) / total;
  }
}

}  // namespace

Dispersion compute_dispersion(const BondStar& star, const BlochParameters& p, const Vec3& direction,
                              double k_max, int points) {
  if (points < 2) throw std::invalid_argument("dispersion: need at least 2 k points");
  if (!(k_max > 0.0)) throw std::invalid_argument("dispersion: k_max must be > 0");
  Dispersion out;
  out.direction = unit(direction);
  const Matrix6 M = bloch_mass(p);
  out.k.resize(points);
  out.omega.resize(std::size_t(points) * kBranches);
  out.content.resize(std::size_t(points) * kBranches * 6);
  const double spacing = k_max / (points - 1);
  for (int i = 0; i < points; ++i) out.k[i] = spacing * i;

  // Labels are read where the branches are still nearly pure: far below the first k > 0.
  const double k_ref = std::min(1e-3 * k_max, 0.5 * spacing);
  const Modes reference =
      follow(pure_polarisations(out.direction, M), solve_at(star, p, M, out.direction, k_ref), M);
  for (int b = 0; b < kBranches; ++b)
    out.labels[b] = label_of(reference.vector[b], M, out.direction);
  record(out, 0, follow(reference, solve_at(star, p, M, out.direction, 0.0), M), M);

  // March outwards in steps fine enough that overlaps identify the branches.
  const double max_step = k_max / 2000.0;
  Modes current = reference;
  double k_now = k_ref;
  for (int i = 1; i < points; ++i) {
    const int substeps = std::max(1, int(std::ceil((out.k[i] - k_now) / max_step)));
    const double step = (out.k[i] - k_now) / substeps;
    for (int s = 1; s <= substeps; ++s) {
      const double k = s == substeps ? out.k[i] : k_now + s * step;
      current = follow(current, solve_at(star, p, M, out.direction, k), M);
    }
    k_now = out.k[i];
    record(out, i, current, M);
  }
  return out;
}

LongWaveSpeeds long_wave_speeds(const BondStar& star, const BlochParameters& p,
                                const Vec3& direction) {
  const Vec3 d = unit(direction);
  const Matrix6 M = bloch_mass(p);
  double shortest = INFINITY;
  for (const Vec3& b : star.bonds) shortest = std::min(shortest, std::sqrt(dot(b, b)));
  // omega/k = v0 + c k^2 + O(k^4): Richardson extrapolation from h and h/2.
  const double h = 1e-3 / shortest;
  auto speeds_at = [&](double k) {
    const Modes m = solve_at(star, p, M, d, k);
    // P: the most longitudinal mode; S: the two most transverse of the others.
    std::array<std::array<double, 4>, kBranches> share{};
    for (int j = 0; j < kBranches; ++j) share[j] = polarisation(m.vector[j], M, d);
    int pj = 0;
    for (int j = 1; j < kBranches; ++j)
      if (share[j][0] > share[pj][0]) pj = j;
    std::array<int, 2> sj = {-1, -1};
    for (int j = 0; j < kBranches; ++j) {
      if (j == pj) continue;
      if (sj[0] < 0 || share[j][1] > share[sj[0]][1]) {
        sj[1] = sj[0];
        sj[0] = j;
      } else if (sj[1] < 0 || share[j][1] > share[sj[1]][1]) {
        sj[1] = j;
      }
    }
    std::array<double, 3> v = {signed_root(m.lambda[pj]) / k, signed_root(m.lambda[sj[0]]) / k,
                               signed_root(m.lambda[sj[1]]) / k};
    if (v[1] > v[2]) std::swap(v[1], v[2]);
    return v;
  };
  const auto coarse = speeds_at(h);
  const auto fine = speeds_at(0.5 * h);
  LongWaveSpeeds out;
  out.p = (4.0 * fine[0] - coarse[0]) / 3.0;
  out.s = {(4.0 * fine[1] - coarse[1]) / 3.0, (4.0 * fine[2] - coarse[2]) / 3.0};
  return out;
}

}  // namespace granwave
