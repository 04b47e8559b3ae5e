#pragma once
// /perf/communication of a run: what the communicator did in the step loop.
#include "granwave/domain/communicator.hpp"
#include "granwave/io/run_file.hpp"

namespace granwave {

// The counts since `since` (the communicator's counts when the loop began) and the
// traffic, summed and maximised over the ranks. Collective; the traffic is on rank 0 only.
CommunicationRecord communication_record(Communicator& communicator, const ExchangeCounts& since);

}  // namespace granwave
