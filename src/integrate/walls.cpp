#include "granwave/integrate/walls.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "granwave/contact/wall_pair.hpp"

namespace granwave {

WallSet::WallSet(std::vector<WallSpec> specs) : specs_(std::move(specs)) {
  states_.resize(specs_.size());
  for (std::size_t w = 0; w < specs_.size(); ++w) {
    states_[w].position = specs_[w].position;
    history_offsets_.push_back(history_offsets_.back() +
                               static_cast<std::size_t>(history_size(specs_[w].law)));
  }
}

double WallSet::stress(std::size_t w) const {
  const WallState& s = states_[w];
  // + 0.0: an untouched lower wall reads 0, not -0.
  return s.area > 0.0 ? -specs_[w].sign() * s.force[specs_[w].axis] / s.area + 0.0 : 0.0;
}

double WallSet::scheduled_offset(const WallSpec& s, double time) const {
  const double u = clock_running_ ? time - s.start : 0.0;
  if (u <= 0.0) return 0.0;
  if (s.control == WallControl::cosine_step)
    return u >= s.period ? s.amplitude
                         : 0.5 * s.amplitude * (1.0 - std::cos(std::numbers::pi * u / s.period));
  if (s.control == WallControl::cosine_pulse)
    return u >= s.period
               ? 0.0
               : 0.5 * s.amplitude * (1.0 - std::cos(2.0 * std::numbers::pi * u / s.period));
  return 0.0;
}

double WallSet::target_pressure(const WallSpec& s, double time) const {
  const double u = clock_running_ ? time - s.start : 0.0;
  if (s.ramp_time <= 0.0 || u <= 0.0) return s.pressure;
  if (u >= s.ramp_time) return s.pressure_final;
  return s.pressure_final + 0.5 * (s.pressure - s.pressure_final) *
                                (1.0 + std::cos(std::numbers::pi * u / s.ramp_time));
}

double WallSet::area_of(std::size_t w, const Box& box) const {
  // The extent between the two walls of each other axis where both exist, else the box's.
  double area = 1.0;
  for (int e = 0; e < 3; ++e) {
    if (e == specs_[w].axis) continue;
    const WallState* lower = nullptr;
    const WallState* upper = nullptr;
    for (std::size_t v = 0; v < specs_.size(); ++v)
      if (specs_[v].axis == e) (specs_[v].upper ? upper : lower) = &states_[v];
    area *= lower && upper ? upper->position - lower->position : box.length(e);
  }
  return area;
}

void WallSet::kick(double half_dt) {
  for (std::size_t w = 0; w < specs_.size(); ++w)
    if (specs_[w].control == WallControl::pressure)
      states_[w].velocity += half_dt * states_[w].acceleration;
}

void WallSet::move(double time, double dt) {
  for (std::size_t w = 0; w < specs_.size(); ++w) {
    const WallSpec& s = specs_[w];
    WallState& state = states_[w];
    if (s.control == WallControl::pressure) {
      state.position += dt * state.velocity;
    } else if (s.control != WallControl::fixed) {
      const double now = s.position + s.sign() * scheduled_offset(s, time);
      const double before = s.position + s.sign() * scheduled_offset(s, time - dt);
      state.position = now;
      // The step's mean velocity, as a particle's half-step velocity is.
      state.velocity = dt > 0.0 ? (now - before) / dt : 0.0;
    }
  }
}

namespace {

template <class Law>
void touch_wall(const Law& law, const WallSpec& spec, const WallState& state,
                std::size_t history_offset, ParticleStore& p, double dt, bool advance_tangential,
                std::array<ExactSum, 4>& force_sum, std::int64_t& contacts) {
  constexpr int kHistory = Law::history_size;
  const int axis = spec.axis;
  const double sign = spec.sign();
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const double height = sign * (p.r[axis][i] - state.position);
    if (height >= p.radius[i]) {
      // Apart: an open contact forgets its history (as between particles). Most particles
      // are far from every wall: read, and write only what is not yet forgotten.
      for (int k = 0; k < kHistory; ++k) {
        double& value = p.attached[history_offset + k][i];
        // By bits: a -0.0 must become +0.0 too, as it did when every value was rewritten.
        if (std::bit_cast<std::uint64_t>(value) != 0) value = 0.0;
      }
      continue;
    }
    WallPairInput in;
    in.axis = axis;
    in.sign = sign;
    in.height = height;
    in.wall_velocity = state.velocity;
    in.radius = p.radius[i];
    for (int d = 0; d < 3; ++d) {
      in.v[d] = p.v[d][i];
      in.w[d] = p.w[d][i];
    }
    double history[kHistory > 0 ? kHistory : 1];
    for (int k = 0; k < kHistory; ++k) history[k] = p.attached[history_offset + k][i];
    const PairOutput out = evaluate_wall_pair(law, in, History(history), dt);
    for (int k = 0; k < kHistory; ++k) {
      // At t = 0 nothing has moved yet: the springs keep their length (physics.md 2).
      const bool keep = !advance_tangential && k >= Law::tangential_offset && out.touching;
      if (!keep) p.attached[history_offset + k][i] = history[k];
    }
    if (!out.touching) continue;
    double torque[3];
    contact_torque(out, out.lever_self, torque);
    for (int d = 0; d < 3; ++d) {
      p.f[d][i] += out.force[d];
      p.t[d][i] += torque[d];
      force_sum[d].add(-out.force[d]);
    }
    force_sum[3].add(out.energy);
    ++contacts;
  }
}

}  // namespace

void WallSet::add_forces(ParticleStore& p, const Box& box, double dt, double time,
                         bool advance_tangential, Communicator& communicator) {
  if (specs_.empty()) return;
  if (p.attached.size() != history_columns())
    throw std::logic_error("WallSet: the particle store lacks the walls' history columns");
  const std::size_t walls = specs_.size();
  // Per wall: the three force components and the contacts' elastic energy, exactly, then
  // the count of contacts.
  constexpr std::size_t kSums = kWallSums, kPerWall = kSums * ExactSum::kWords + 1;
  // Reset in place: the buffers keep their size from step to step (no allocation).
  std::vector<std::array<ExactSum, kSums>>& sums = force_sums_;
  std::vector<std::int64_t>& words = reduction_words_;
  sums.assign(walls, std::array<ExactSum, kSums>{});
  words.assign(walls * kPerWall, 0);
  for (std::size_t w = 0; w < walls; ++w) {
    std::int64_t contacts = 0;
    std::visit(
        [&](const auto& law) {
          touch_wall(law, specs_[w], states_[w], history_offsets_[w], p, dt, advance_tangential,
                     sums[w], contacts);
        },
        specs_[w].law);
    std::int64_t* out = words.data() + w * kPerWall;
    for (std::size_t k = 0; k < kSums; ++k) {
      sums[w][k].normalize();
      std::copy(sums[w][k].words().begin(), sums[w][k].words().end(), out + k * ExactSum::kWords);
    }
    out[kSums * ExactSum::kWords] = contacts;
  }
  communicator.sum_all(words);
  for (std::size_t w = 0; w < walls; ++w) {
    const std::int64_t* in = words.data() + w * kPerWall;
    WallState& state = states_[w];
    const auto total = [&](std::size_t k) {
      ExactSum sum;
      std::copy(in + k * ExactSum::kWords, in + (k + 1) * ExactSum::kWords, sum.words().begin());
      return sum.round();
    };
    for (int d = 0; d < 3; ++d) state.force[d] = total(static_cast<std::size_t>(d));
    state.contact_energy = total(3);
    state.contacts = in[kSums * ExactSum::kWords];
  }
  for (std::size_t w = 0; w < walls; ++w) {
    const WallSpec& s = specs_[w];
    WallState& state = states_[w];
    // The particles feel the opposite of the wall's force, moving with the wall's
    // velocity over the step.
    work_ -= state.force[s.axis] * state.velocity * dt;
    state.area = area_of(w, box);
    if (s.control != WallControl::pressure) continue;
    state.target_pressure = target_pressure(s, time);
    // Along the inward normal: the target pushes in, the particles push out.
    const double inward = state.target_pressure * state.area + s.sign() * state.force[s.axis] -
                          s.damping * s.sign() * state.velocity;
    state.acceleration = s.sign() * inward / s.mass;
  }
}

std::vector<double> WallSet::saved_state() const {
  std::vector<double> out;
  for (const WallState& s : states_)
    out.insert(out.end(), {s.position, s.velocity, s.acceleration});
  out.push_back(work_);
  return out;
}

void WallSet::restore_state(std::span<const double> saved) {
  if (saved.size() != saved_size())
    throw std::invalid_argument("WallSet: saved wall state of " + std::to_string(saved.size()) +
                                " values for " + std::to_string(states_.size()) + " walls");
  for (std::size_t w = 0; w < states_.size(); ++w)
    restore_wall(w, saved[kSavedPerWall * w], saved[kSavedPerWall * w + 1],
                 saved[kSavedPerWall * w + 2]);
  work_ = saved.back();
}

void WallSet::restore_wall(std::size_t w, double position, double velocity, double acceleration) {
  states_[w].position = position;
  states_[w].velocity = velocity;
  states_[w].acceleration = acceleration;
}

std::string WallSet::names() const {
  std::string out;
  for (const WallSpec& s : specs_) out += (out.empty() ? "" : ",") + s.name;
  return out;
}

}  // namespace granwave
