#pragma once
// GRANWAVE_DEBUG_JITTER: random short sleeps before the parallel machinery's collective and
// point-to-point calls and in the step loop. Every rank must take the same branch towards a
// collective from values all ranks agree on; a branch that instead follows a rank's own
// timing (a clock, how far a rank has come) usually agrees on a quiet machine and diverges
// on a loaded one, as a hang. The sleeps make such timing differ between ranks in a test.
// They change when things happen, never what is computed: results are the same bits.
namespace granwave {

// Off (unset, empty or 0): returns at once. `1` (or a word such as `on`): sleeps of up to
// kDefaultJitterMicroseconds; a number N > 1: up to N microseconds. A quarter of the calls
// sleep, each a uniformly random time, from a generator seeded by the launcher's rank.
void debug_jitter();

constexpr long kDefaultJitterMicroseconds = 2000;

}  // namespace granwave
