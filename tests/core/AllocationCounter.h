#pragma once
// Counts heap allocations (every operator new, on every thread) between start and
// stop: the per-step and per-iteration paths must make none. Linking
// AllocationCounter.cpp replaces the executable's global operator new.

namespace sf::test {

void startCountingAllocations();
// The allocations since start; counting stops.
long stopCountingAllocations();

} // namespace sf::test
