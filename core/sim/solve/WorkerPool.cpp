#include "sim/solve/WorkerPool.h"

#include <algorithm>

namespace sf {

WorkerPool::WorkerPool(int threads) {
    if (threads <= 0)
        threads = std::max(1, int(std::thread::hardware_concurrency()));
    workers_.reserve(std::size_t(threads - 1));
    for (int i = 1; i < threads; ++i)
        workers_.emplace_back([this, i] { work(i); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    start_.notify_all();
    for (std::thread& t : workers_)
        t.join();
}

void WorkerPool::range(int index, int& begin, int& end) const {
    const long threads = threadCount();
    begin = int(count_ * long(index) / threads);
    end = int(count_ * long(index + 1) / threads);
}

void WorkerPool::run(int count, Task task, void* context) {
    if (workers_.empty() || count < 2 * threadCount()) {
        task(context, 0, count);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        task_ = task;
        context_ = context;
        count_ = count;
        pending_ = int(workers_.size());
        ++generation_;
    }
    start_.notify_all();
    int begin = 0, end = 0;
    range(0, begin, end);
    task(context, begin, end);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
}

void WorkerPool::work(int index) {
    long seen = 0;
    for (;;) {
        std::unique_lock lock(mutex_);
        start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_)
            return;
        seen = generation_;
        int begin = 0, end = 0;
        range(index, begin, end);
        const Task task = task_;
        void* context = context_;
        lock.unlock();
        task(context, begin, end);
        lock.lock();
        if (--pending_ == 0)
            done_.notify_one();
    }
}

} // namespace sf
