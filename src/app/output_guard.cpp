#include "granwave/app/output_guard.hpp"

#include <cstdio>

#include "granwave/config/input.hpp"

namespace granwave {

namespace {

// Why the plan may not go ahead because it would write over one of its inputs, or "".
std::string input_clash(const OutputPlan& plan) {
  if (plan.out.empty()) return {};  // no output, nothing written
  std::vector<std::string> written = plan.written;
  written.insert(written.begin(), plan.out);
  written.push_back(claim_lock_path(plan.out));
  for (const std::string& w : written) {
    if (w.empty()) continue;
    for (const std::string& in : plan.inputs) {
      if (in.empty() || !same_file(w, in)) continue;
      const std::string what =
          w == plan.out ? "--out " + w : w + " (written for --out " + plan.out + ")";
      return what + " is the input " + in + " (the same file); choose another --out or --log";
    }
  }
  return {};
}

}  // namespace

OutputClaim guard_outputs(Communicator& communicator, const OutputPlan& plan, bool collective) {
  std::string refusal;
  OutputClaim claim;
  if (!collective || communicator.rank() == 0) {
    refusal = input_clash(plan);
    if (refusal.empty() && !plan.out.empty()) {
      claim = OutputClaim(plan.out);
      if (claim.state() == OutputClaim::State::refused) {
        refusal = claim.reason() + "; wait for it to end, or choose another --out";
      } else if (claim.state() == OutputClaim::State::unsupported) {
        std::fprintf(stderr,
                     "granwave: warning: %s; going on without a claim on %s (the file system "
                     "has no flock): start no second command on it\n",
                     claim.reason().c_str(), plan.out.c_str());
      }
    }
  }
  const bool refused =
      collective ? decided_by_root(communicator, !refusal.empty()) : !refusal.empty();
  if (refused)
    throw OutputRefused{refusal.empty() ? "rank 0 refused the output " + plan.out : refusal};
  return claim;
}

std::string packing_input(const Input& input) {
  return input.packing.type == "file" ? input.packing.path : std::string();
}

}  // namespace granwave
