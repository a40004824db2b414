#pragma once
// Hands frames from one producer thread (a simulation worker) to one consumer
// (the GUI) without either waiting for the other and without allocating: three
// slots rotate, the producer writes one, the consumer reads another, the third
// holds the newest finished frame. The producer never blocks on a slow reader;
// frames the reader did not take in time are dropped, never torn.

#include <mutex>
#include <utility>

namespace sf {

template <typename Frame>
class TripleBuffer {
public:
    // The slot the producer fills next; only the producer may touch it.
    Frame& writeSlot() { return slots_[write_]; }

    // Makes the write slot the newest frame; the producer gets a free slot back.
    void publish() {
        std::lock_guard lock(mutex_);
        std::swap(write_, ready_);
        fresh_ = true;
    }

    // Moves the newest frame into the read slot if one was published since the
    // last call; returns whether it did. Only the consumer may call it.
    bool take() {
        std::lock_guard lock(mutex_);
        if (!fresh_)
            return false;
        std::swap(read_, ready_);
        fresh_ = false;
        return true;
    }

    // The frame taken last; only the consumer may touch it.
    const Frame& readSlot() const { return slots_[read_]; }

    // For sizing every slot once before the threads start.
    template <typename Fn>
    void forEachSlot(Fn&& fn) {
        for (Frame& slot : slots_)
            fn(slot);
    }

private:
    Frame slots_[3];
    int write_ = 0, ready_ = 1, read_ = 2;
    bool fresh_ = false;
    std::mutex mutex_;
};

} // namespace sf
