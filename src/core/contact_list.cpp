#include "granwave/core/contact_list.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace granwave {

void ContactList::reset(const std::vector<GlobalId>& owners) {
  owner_id.clear();
  owner_id.reserve(owners.size());
  offset.assign(1, 0);
  offset.reserve(owners.size() + 1);
  partner.clear();
  partner_id.clear();
  shift_index.clear();
  shift_values_.clear();
  touching.clear();
  history.clear();
  pending_owners_ = owners;
}

void ContactList::reserve(std::size_t entries) {
  partner.reserve(entries);
  partner_id.reserve(entries);
  shift_index.reserve(entries);
  touching.reserve(entries);
  history.reserve(entries * history_size_);
}

std::uint16_t ContactList::index_of_shift(const Vec3& s) {
  // Bitwise: +0.0 and -0.0 are kept apart, so that every entry gives back the exact bits
  // it was given.
  const auto same = [&s](const Vec3& v) { return std::memcmp(&v, &s, sizeof(Vec3)) == 0; };
  const auto it = std::find_if(shift_values_.begin(), shift_values_.end(), same);
  if (it != shift_values_.end()) return static_cast<std::uint16_t>(it - shift_values_.begin());
  if (shift_values_.size() > std::numeric_limits<std::uint16_t>::max())
    throw std::runtime_error(
        "contact list: more than 65536 distinct periodic offsets (they must be whole numbers "
        "of box lengths)");
  shift_values_.push_back(s);
  return static_cast<std::uint16_t>(shift_values_.size() - 1);
}

void ContactList::add_partner(std::uint32_t partner_index, GlobalId partner_gid, const Vec3& s) {
  partner.push_back(partner_index);
  partner_id.push_back(partner_gid);
  shift_index.push_back(index_of_shift(s));
  touching.push_back(0);
  history.resize(history.size() + history_size_, 0.0);
}

void ContactList::add_saved_partner(GlobalId partner_gid, const Vec3& s, std::uint8_t state,
                                    const double* saved_history) {
  add_partner(0, partner_gid, s);
  touching.back() = state;
  std::copy_n(saved_history, history_size_, history.end() - history_size_);
}

void ContactList::add_saved_partner_from(const ContactList& from, std::size_t k) {
  add_saved_partner(from.partner_id[k], from.shift(k), from.touching[k],
                    from.history.data() + k * from.history_size_);
}

void ContactList::close_owner() {
  const std::size_t k = owner_id.size();
  if (k >= pending_owners_.size()) throw std::logic_error("ContactList: too many owners");
  owner_id.push_back(pending_owners_[k]);
  offset.push_back(static_cast<std::uint32_t>(partner.size()));
}

void ContactList::carry_history_from(const ContactList& previous) {
  if (previous.history_size_ != history_size_)
    throw std::logic_error("ContactList: history size changed between rebuilds");
  // Owners may have been reordered or migrated since; find them by id. This runs only
  // at list rebuilds, never per step.
  std::unordered_map<GlobalId, std::size_t> previous_owner;
  previous_owner.reserve(previous.n_owners());
  for (std::size_t o = 0; o < previous.n_owners(); ++o) previous_owner[previous.owner_id[o]] = o;

  const std::size_t h = static_cast<std::size_t>(history_size_);
  for (std::size_t o = 0; o < n_owners(); ++o) {
    auto it = previous_owner.find(owner_id[o]);
    if (it == previous_owner.end()) continue;
    // Both ranges are sorted by partner id: merge.
    std::size_t a = offset[o], a_end = offset[o + 1];
    std::size_t b = previous.offset[it->second], b_end = previous.offset[it->second + 1];
    while (a < a_end && b < b_end) {
      if (partner_id[a] < previous.partner_id[b]) {
        ++a;
      } else if (previous.partner_id[b] < partner_id[a]) {
        ++b;
      } else {
        touching[a] = previous.touching[b];
        std::copy_n(previous.history.begin() + b * h, h, history.begin() + a * h);
        ++a;
        ++b;
      }
    }
  }
}

std::size_t ContactList::count_touching() const {
  return static_cast<std::size_t>(std::count(touching.begin(), touching.end(), 1));
}

}  // namespace granwave
