#include "granwave/simulation/communication_record.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace granwave {

CommunicationRecord communication_record(Communicator& communicator, const ExchangeCounts& since) {
  const ExchangeCounts& now = communicator.exchange_counts();
  CommunicationRecord record;
  record.rebuilds = now.rebuilds - since.rebuilds;
  record.general_migrations = now.general_migrations - since.general_migrations;
  record.general_halos = now.general_halos - since.general_halos;
  record.layer_reductions = now.layer_reductions - since.layer_reductions;
  record.general_layer_reductions = now.general_layer_reductions - since.general_layer_reductions;
  using Member = ExchangeCounts::Traffic ExchangeCounts::*;
  const std::array<std::pair<const char*, Member>, 4> kinds{
      {{"rebuild", &ExchangeCounts::rebuild},
       {"halo_update", &ExchangeCounts::halo_update},
       {"neighbour_exchange", &ExchangeCounts::neighbour_exchange},
       {"general", &ExchangeCounts::general}}};
  std::vector<std::int64_t> mine;
  for (const auto& [name, member] : kinds) {
    mine.push_back((now.*member).messages - (since.*member).messages);
    mine.push_back((now.*member).bytes - (since.*member).bytes);
  }
  // The same number of values from every rank, so one gather serves.
  const std::vector<std::int64_t> all = communicator.gather_to_root(mine);
  if (communicator.rank() != 0) return record;
  const std::size_t n = mine.size(), ranks = all.size() / n;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    ExchangeTraffic row;
    row.exchange = kinds[k].first;
    for (std::size_t q = 0; q < ranks; ++q) {
      const std::int64_t messages = all[q * n + 2 * k], bytes = all[q * n + 2 * k + 1];
      row.messages_sum += messages;
      row.bytes_sum += bytes;
      row.messages_max = std::max(row.messages_max, messages);
      row.bytes_max = std::max(row.bytes_max, bytes);
    }
    record.traffic.push_back(row);
  }
  return record;
}

}  // namespace granwave
