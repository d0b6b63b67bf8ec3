// The library's one way to split work over threads. Results never depend on the number of
// threads: each piece of work writes its own output, and callers combine the outputs in index
// order afterwards.
//
// An exception thrown by the work does not end the process (as it would leaving a
// std::thread): the threads finish, and the exception of the lowest-numbered thread that
// threw is rethrown to the caller. The threads are started per call and joined before it
// returns (a call costs tens of microseconds; every use splits milliseconds or more).
#pragma once
#include <cstddef>
#include <functional>

namespace scaffold::core {

// threads > 0: that many; otherwise every hardware thread (at least 1).
int resolveThreads(int threads);

// body(begin, end) for `parts` contiguous chunks of [0, n): chunk t is [n t / parts,
// n (t + 1) / parts), parts = min(resolveThreads(threads), n), at least 1 (an empty range
// gives one call with begin = end = 0). The calling thread runs chunk 0. Every chunk runs
// even when another throws.
void parallelChunks(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& body);

// body(i) for each i in [0, n), the threads taking the next index as they finish one (for
// pieces of unequal cost). Once one throws, the others take no new index.
void parallelEach(std::size_t n, int threads, const std::function<void(std::size_t)>& body);

}  // namespace scaffold::core
