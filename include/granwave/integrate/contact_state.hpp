#pragma once
// The one owner of contact history. While a pair plan lasts, the current history and
// contact state of every pair live in the force pass's item columns (PairResults), not in
// the contact list; the list's entries, mirrors included, are brought up to date by one
// function, hand_back(), which runs whenever the list is looked at. The list is therefore
// reachable only through list() (read-only, current) or edit() (for rebuilds and
// migration: hands back and drops the plan, which would otherwise write old items over a
// changed list), so that no reader can see stale history and no caller has to remember
// to synchronise.
#include <cstdint>
#include <utility>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "granwave/integrate/pair_plan.hpp"

namespace granwave {

class ContactState {
 public:
  explicit ContactState(ContactList list = ContactList{}) : list_(std::move(list)) {}

  int history_size() const { return list_.history_size(); }
  bool planned() const { return planned_; }

  // The list with every entry's current history and contact state.
  const ContactList& list() const {
    hand_back();
    return list_;
  }
  // The list, to be rebuilt or migrated: current, and without a plan until replan().
  ContactList& edit();
  // Replaces the list (restarts, packing files, a law with another history size).
  void adopt(ContactList list);
  // The list with its current history, taken out; the state is left empty.
  ContactList release();

  // Plans the pairs of the current list and moves their history into the item columns.
  void replan(const ParticleStore& particles);
  const PairPlan& plan() const { return plan_; }
  // The item columns, for a force pass or the t = 0 rule: the list is behind from now on.
  PairResults& results() {
    behind_ = planned_;
    return results_;
  }
  const PairResults& results() const { return results_; }

 private:
  // Writes the items' history and contact state into their list entries and the entries'
  // mirrors: the only way history goes from the plan back to the list.
  void hand_back() const;

  mutable ContactList list_;  // mutable: hand_back() refreshes it behind a const view
  PairPlan plan_;
  PairResults results_;
  bool planned_ = false;         // plan_ and results_ belong to list_
  mutable bool behind_ = false;  // results_ hold newer history than list_
};

}  // namespace granwave
