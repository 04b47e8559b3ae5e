#pragma once
// Before a subcommand writes anything: no file it writes may be one it reads (through
// symbolic and hard links), and it claims its output for as long as it runs
// (granwave/io/output_claim.hpp), so that a second command on the same output is
// refused with exit 2 instead of destroying the first one's file.
#include <string>
#include <vector>

#include "granwave/app/cli.hpp"
#include "granwave/io/output_claim.hpp"

namespace granwave {

struct OutputPlan {
  std::string out;                   // the output claimed (may be empty: none)
  std::vector<std::string> written;  // every other file it writes: staging name, log, parts
  std::vector<std::string> inputs;   // every file it reads (empty names are skipped)
};

// The plan's outputs checked against its inputs, then the claim on `out` taken. With
// `collective`, rank 0 decides and every rank follows (call it on every rank at the same
// point); without, this process alone (work done by rank 0 only). Throws OutputRefused
// on every rank that takes part; keep the returned claim alive until the output is done.
OutputClaim guard_outputs(Communicator& communicator, const OutputPlan& plan,
                          bool collective = true);

// The packing file an input loads (packing.type = "file"), else "".
struct Input;
std::string packing_input(const Input& input);

}  // namespace granwave
