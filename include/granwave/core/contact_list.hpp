#pragma once
// Full contact (Verlet) list in CSR form: every owned particle lists all its partners,
// sorted by partner global id. Each pair therefore appears on both sides, and each side
// keeps a copy of the pair's history, seen from the pair's lower-id particle. While a
// pair plan lasts, the current history is in the force pass's columns, and the list is
// reached only through integrate/contact_state.hpp, which hands it back to both copies.
// The forces on a particle are a sum in a fixed order that does not depend on the
// decomposition.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "granwave/core/particles.hpp"

namespace granwave {

class ContactList {
 public:
  explicit ContactList(int history_size = 0) : history_size_(history_size) {}

  int history_size() const { return history_size_; }
  std::size_t n_owners() const { return owner_id.size(); }
  std::size_t n_entries() const { return partner.size(); }
  std::size_t begin(std::size_t owner) const { return offset[owner]; }
  std::size_t end(std::size_t owner) const { return offset[owner + 1]; }
  double* history_of(std::size_t entry) { return history.data() + entry * history_size_; }
  // The periodic-image offset of entry k, seen from its owner: d = (r_owner - r_partner) + shift.
  const Vec3& shift(std::size_t k) const { return shift_values_[shift_index[k]]; }
  // The distinct offsets the entries use (a periodic box has at most 27).
  const std::vector<Vec3>& shift_values() const { return shift_values_; }

  // Starts an empty list for the given owners (their ids, in store order).
  void reset(const std::vector<GlobalId>& owners);
  // Room for this many entries, so that filling the list allocates each column once, at
  // its size (the list is among the largest per-particle data).
  void reserve(std::size_t entries);
  // Appends a partner of the owner currently being filled; owners are filled in order,
  // partners in increasing partner id. `shift` is the periodic-image offset seen from the
  // owner: d = (r_owner - r_partner) + shift.
  void add_partner(std::uint32_t partner_index, GlobalId partner_gid, const Vec3& shift);
  // Appends a partner known only by id (partner index 0 until the next neighbour build)
  // with its contact state and history: entries that travel (migration, restarts).
  void add_saved_partner(GlobalId partner_gid, const Vec3& shift, std::uint8_t touching_state,
                         const double* saved_history);
  // The same, copying entry k of `from`.
  void add_saved_partner_from(const ContactList& from, std::size_t k);
  // Closes the current owner's range; call once per owner, in order.
  void close_owner();

  // Takes over the history and contact state of the pairs that `previous` already had
  // (matched by the pair of global ids); new pairs start with zero history.
  void carry_history_from(const ContactList& previous);

  // Number of entries flagged touching (each contact counted once per owned side).
  std::size_t count_touching() const;

  std::vector<GlobalId> owner_id;        // [owners]
  std::vector<std::uint32_t> offset{0};  // [owners + 1]
  std::vector<std::uint32_t> partner;    // [entries] index into the ParticleStore
  std::vector<GlobalId> partner_id;      // [entries]
  // Per entry, its offset as an index into shift_values(): every offset is a whole number
  // of box lengths, so a list holds a handful of distinct ones, and two bytes per entry
  // replace the 24 of three doubles (docs/performance.md, "Memory per rank").
  std::vector<std::uint16_t> shift_index;
  std::vector<std::uint8_t> touching;  // contact state after the last force pass
  std::vector<double> history;         // [entries * history_size]

 private:
  std::uint16_t index_of_shift(const Vec3& shift);

  int history_size_;
  std::vector<GlobalId> pending_owners_;
  std::vector<Vec3> shift_values_;
};

}  // namespace granwave
