#pragma once
// A particle as it travels between ranks (private to the communicator): its double
// columns, then id, layer, fixed flag and a count of what follows (contact entries), the
// integers as the bits of doubles, so that one message of doubles carries any mix; then
// its attached columns (as many as every store of the run has).
#include <bit>
#include <cstdint>
#include <vector>

#include "granwave/core/particles.hpp"

namespace granwave::particle_record {

constexpr std::size_t kFixedSize = ParticleStore::kDoubleColumns + 4;
inline std::size_t size_of(const ParticleStore& p) { return kFixedSize + p.attached.size(); }

void append(const ParticleStore& p, std::size_t i, std::int64_t following,
            std::vector<double>& out);
inline GlobalId id_of(const double* at) {
  return std::bit_cast<GlobalId>(at[ParticleStore::kDoubleColumns]);
}
inline std::int64_t following(const double* at) {
  return std::bit_cast<std::int64_t>(at[ParticleStore::kDoubleColumns + 3]);
}
// Adds the particle of the record at `at` to `store`, owned or as a ghost; returns the
// record's count of what follows.
std::int64_t add(const double* at, ParticleStore& store, bool owned);

}  // namespace granwave::particle_record
