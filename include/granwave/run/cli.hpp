#pragma once
// The granwave command line (interfaces.md "Command line"). Exit status: 0 success,
// 2 bad input or usage, 1 runtime failure.
#include "granwave/domain/communicator.hpp"

namespace granwave {

// Runs on every rank of `communicator`; only rank 0 prints.
int cli_main(int argc, char** argv, Communicator& communicator);

}  // namespace granwave
