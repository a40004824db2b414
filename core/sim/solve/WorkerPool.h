#pragma once
// A tiny pool of worker threads for the accurate model's per-element loops.
// forRanges splits [0, count) into one contiguous range per thread (the caller
// runs the first) and returns when all are done. Results stay deterministic
// because callers write per-element or conflict-free outputs, never sums
// whose order depends on the threads. Nothing is allocated per call.

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace sf {

class WorkerPool {
public:
    // threads <= 0: one per hardware thread.
    explicit WorkerPool(int threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threadCount() const { return int(workers_.size()) + 1; }

    // body(begin, end) for disjoint ranges covering [0, count).
    template <class Body> void forRanges(int count, Body&& body) {
        run(count, [](void* context, int begin, int end) { (*static_cast<Body*>(context))(begin, end); },
            &body);
    }

private:
    using Task = void (*)(void*, int, int);
    void run(int count, Task task, void* context);
    void work(int index);
    void range(int index, int& begin, int& end) const;

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    Task task_ = nullptr;
    void* context_ = nullptr;
    int count_ = 0;
    long generation_ = 0;
    int pending_ = 0;
    bool stopping_ = false;
};

} // namespace sf
