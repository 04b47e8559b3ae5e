#include "particle_record.hpp"

#include <bit>

namespace granwave::particle_record {

namespace {
double bits_of(std::int64_t value) { return std::bit_cast<double>(value); }
std::int64_t integer_of(double bits) { return std::bit_cast<std::int64_t>(bits); }
}  // namespace

void append(const ParticleStore& p, std::size_t i, std::int64_t following,
            std::vector<double>& out) {
  for (const auto* column : p.double_columns()) out.push_back((*column)[i]);
  out.insert(out.end(),
             {bits_of(p.id[i]), bits_of(p.layer[i]), bits_of(p.fixed[i]), bits_of(following)});
  for (const auto& column : p.attached) out.push_back(column[i]);
}

std::int64_t add(const double* at, ParticleStore& store, bool owned) {
  const double* integers = at + ParticleStore::kDoubleColumns;
  ParticleStore one;
  ParticleSpec spec;
  spec.id = integer_of(integers[0]);
  spec.layer = static_cast<std::int32_t>(integer_of(integers[1]));
  spec.fixed = integer_of(integers[2]) != 0;
  one.add_local(spec);
  const auto columns = one.double_columns();
  for (int c = 0; c < ParticleStore::kDoubleColumns; ++c) (*columns[c])[0] = at[c];
  one.attached.resize(store.attached.size());
  for (std::size_t c = 0; c < one.attached.size(); ++c)
    one.attached[c].assign(1, at[kFixedSize + c]);
  if (owned)
    store.add_local_from(one, 0);
  else
    store.add_ghost_from(one, 0);
  return integer_of(integers[3]);
}

}  // namespace granwave::particle_record
