#include "AllocationCounter.h"

#include <atomic>
#include <cstdlib>
#include <new>

// Eigen's dynamic matrices allocate with std::malloc, not operator new, so
// counting operator new alone would miss them: malloc itself is counted, by
// wrapping glibc's allocator. AddressSanitizer replaces malloc too, so there
// only operator new is counted (the Release build's run is the one to trust).
#if defined(__SANITIZE_ADDRESS__)
#define SF_COUNT_MALLOC 0
#else
#define SF_COUNT_MALLOC 1
#endif

namespace {
std::atomic<bool> counting{false}, countingMalloc{false};
std::atomic<long> allocations{0};
void count() {
    if (counting.load(std::memory_order_relaxed))
        allocations.fetch_add(1, std::memory_order_relaxed);
}
[[maybe_unused]] void countMalloc() {
    if (countingMalloc.load(std::memory_order_relaxed))
        allocations.fetch_add(1, std::memory_order_relaxed);
}
} // namespace

#if SF_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
    countMalloc();
    return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
    countMalloc();
    return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
    countMalloc();
    return __libc_realloc(p, size);
}
void free(void* p) {
    __libc_free(p);
}
}
#endif

void* operator new(std::size_t size) {
    if (!countingMalloc.load(std::memory_order_relaxed))
        count(); // otherwise std::malloc below counts it
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}

void operator delete(void* p) noexcept {
    std::free(p);
}

void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace sf::test {

void startCountingAllocations(bool includeMalloc) {
    allocations = 0;
    countingMalloc = includeMalloc && SF_COUNT_MALLOC;
    counting = true;
}

long stopCountingAllocations() {
    counting = false;
    countingMalloc = false;
    return allocations.load();
}

} // namespace sf::test
