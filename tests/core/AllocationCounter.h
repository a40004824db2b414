#pragma once
// Counts heap allocations (operator new and malloc, on every thread) between
// start and stop: the per-step and per-iteration paths must make none.
// Linking AllocationCounter.cpp replaces the executable's global operator new
// and wraps glibc's malloc.

namespace sf::test {

// `includeMalloc`: malloc, calloc and realloc too (Eigen's dynamic matrices
// allocate there), not only operator new; not under AddressSanitizer, which
// replaces malloc itself.
void startCountingAllocations(bool includeMalloc = true);
// The allocations since start; counting stops.
long stopCountingAllocations();

} // namespace sf::test
