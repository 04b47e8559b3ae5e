#include "granwave/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace granwave {

namespace {

struct Candidate {
  GlobalId id;
  std::uint32_t index;
  Vec3 shift;
};

// A pair candidate test from i's side; fills `shift` (the image offset to add to
// r_i - r_j, the exact negative of the one j sees) when within reach.
bool within_reach(const ParticleStore& p, const Box& box, std::size_t i, std::size_t j, double skin,
                  Vec3& shift) {
  Vec3 d{p.r[0][i] - p.r[0][j], p.r[1][i] - p.r[1][j], p.r[2][i] - p.r[2][j]};
  shift = box.minimum_image_shift(d);
  d += shift;
  const double reach = p.radius[i] + p.radius[j] + skin;
  return dot(d, d) < reach * reach;
}

void emit(const std::vector<GlobalId>& owner_ids, std::vector<std::vector<Candidate>>& found,
          const ContactList& previous, ContactList& contacts) {
  ContactList fresh(previous.history_size());
  fresh.reset(owner_ids);
  std::size_t entries = 0;
  for (const auto& list : found) entries += list.size();
  fresh.reserve(entries);
  for (auto& list : found) {
    std::sort(list.begin(), list.end(),
              [](const Candidate& a, const Candidate& b) { return a.id < b.id; });
    for (const Candidate& c : list) fresh.add_partner(c.index, c.id, c.shift);
    fresh.close_owner();
  }
  fresh.carry_history_from(previous);
  contacts = std::move(fresh);
}

// Cells along one dimension: a wrapping grid tiles the periodic box, an open one the
// extent of the binned coordinates. Fewer than three wrapping cells would make
// neighbouring cells coincide, so such a dimension uses a single cell.
struct Axis {
  int cells = 1;
  double lo = 0.0;
  double inverse_width = 0.0;
  bool wraps = false;

  int cell_of(double x) const {
    const int c = static_cast<int>(std::floor((x - lo) * inverse_width));
    return std::clamp(c, 0, cells - 1);
  }
};

Axis make_axis(const std::vector<double>& coordinate, const Box& box, int d, bool wrapping,
               double range) {
  Axis a;
  double lo = box.lo[d], hi = box.hi[d];
  if (!wrapping && !coordinate.empty()) {
    lo = *std::min_element(coordinate.begin(), coordinate.end());
    hi = *std::max_element(coordinate.begin(), coordinate.end());
  }
  const int n = static_cast<int>(std::floor((hi - lo) / range));
  a.cells = std::max(1, n);
  if (wrapping && a.cells < 3) a.cells = 1;
  a.wraps = wrapping && a.cells >= 3;
  a.lo = lo;
  a.inverse_width = hi > lo ? a.cells / (hi - lo) : 0.0;
  return a;
}

}  // namespace

void NeighborList::build(const ParticleStore& p, const Box& box, ContactList& contacts,
                         const HaloBinning* binning) {
  const std::size_t n = p.size(), n_local = p.n_local();
  const double max_radius = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  const double range = 2.0 * max_radius + skin_;
  for (int d = 0; d < 3; ++d)
    if (box.periodic[d] && box.length(d) < 2.0 * range)
      throw std::invalid_argument("periodic box length along " + std::string(1, "xyz"[d]) +
                                  " is below twice the interaction range");

  // Binning coordinates: folded into the box where the grid wraps; a slab's ghosts are
  // placed at the periodic image next to the slab.
  std::array<std::vector<double>, 3> bin;
  std::array<Axis, 3> axis;
  for (int d = 0; d < 3; ++d) {
    const bool wrapping = box.periodic[d] && (d != 2 || !binning || binning->wrap_z);
    bin[d].resize(n);
    for (std::size_t i = 0; i < n; ++i) bin[d][i] = box.wrap(d, p.r[d][i]);
    if (d == 2 && binning && !binning->wrap_z)
      for (std::size_t g = 0; g < binning->ghost_z_shift.size(); ++g)
        bin[d][n_local + g] += binning->ghost_z_shift[g];
    axis[d] = make_axis(bin[d], box, d, wrapping, range);
  }
  const std::size_t n_cells =
      static_cast<std::size_t>(axis[0].cells) * axis[1].cells * axis[2].cells;
  auto cell_index = [&](int cx, int cy, int cz) {
    return (static_cast<std::size_t>(cz) * axis[1].cells + cy) * axis[0].cells + cx;
  };
  std::vector<std::array<int, 3>> cell_of(n);
  std::vector<std::uint32_t> start(n_cells + 1, 0), members(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) cell_of[i][d] = axis[d].cell_of(bin[d][i]);
    ++start[cell_index(cell_of[i][0], cell_of[i][1], cell_of[i][2]) + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    members[fill[cell_index(cell_of[i][0], cell_of[i][1], cell_of[i][2])]++] =
        static_cast<std::uint32_t>(i);

  std::vector<std::vector<Candidate>> found(n_local);
  std::vector<GlobalId> owner_ids(p.id.begin(), p.id.begin() + n_local);
  for (std::size_t i = 0; i < n_local; ++i) {
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      const bool single = axis[d].cells == 1;
      lo[d] = single ? 0 : cell_of[i][d] - 1;
      hi[d] = single ? 0 : cell_of[i][d] + 1;
    }
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
        for (int cx = lo[0]; cx <= hi[0]; ++cx) {
          int c[3] = {cx, cy, cz};
          bool inside = true;
          for (int d = 0; d < 3; ++d) {
            if (axis[d].wraps) c[d] = (c[d] + axis[d].cells) % axis[d].cells;
            inside = inside && c[d] >= 0 && c[d] < axis[d].cells;
          }
          if (!inside) continue;
          const std::size_t cell = cell_index(c[0], c[1], c[2]);
          for (std::uint32_t k = start[cell]; k < start[cell + 1]; ++k) {
            const std::uint32_t j = members[k];
            if (j == i) continue;
            Vec3 shift;
            if (within_reach(p, box, i, j, skin_, shift)) found[i].push_back({p.id[j], j, shift});
          }
        }
  }
  emit(owner_ids, found, contacts, contacts);

  for (int d = 0; d < 3; ++d) r_at_build_[d].assign(p.r[d].begin(), p.r[d].begin() + n_local);
  ++builds_;
}

double NeighborList::max_displacement2(const ParticleStore& p) const {
  const std::size_t n = p.n_local();
  if (r_at_build_[0].size() != n) return INFINITY;  // never built, or particles migrated
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = p.r[0][i] - r_at_build_[0][i];
    const double dy = p.r[1][i] - r_at_build_[1][i];
    const double dz = p.r[2][i] - r_at_build_[2][i];
    worst = std::max(worst, dx * dx + dy * dy + dz * dz);
  }
  return worst;
}

void build_brute_force(const ParticleStore& p, const Box& box, double skin, ContactList& contacts) {
  std::vector<std::vector<Candidate>> found(p.n_local());
  std::vector<GlobalId> owner_ids(p.id.begin(), p.id.begin() + p.n_local());
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      Vec3 shift;
      if (j != i && within_reach(p, box, i, j, skin, shift))
        found[i].push_back({p.id[j], static_cast<std::uint32_t>(j), shift});
    }
  emit(owner_ids, found, contacts, contacts);
}

}  // namespace granwave
