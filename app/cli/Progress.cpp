#include "Progress.h"

#include <cstdio>

namespace sf::cli {

Progress::Progress(std::string what, int total, bool quiet)
    : what_(std::move(what)), total_(total), quiet_(quiet),
      start_(std::chrono::steady_clock::now()), lastPrint_(start_) {}

void Progress::advance(int done) {
    const auto now = std::chrono::steady_clock::now();
    if (quiet_ || total_ <= 0 || now - lastPrint_ < std::chrono::milliseconds(250))
        return;
    lastPrint_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = done > 0 ? elapsed * (total_ - done) / done : 0.0;
    std::fprintf(stderr, "\r%s %3d%% (%d/%d) ETA %.0f s   ", what_.c_str(), 100 * done / total_,
                 done, total_, eta);
}

void Progress::finish() {
    if (!quiet_ && lastPrint_ != start_)
        std::fprintf(stderr, "\r%s done%30s\n", what_.c_str(), "");
}

} // namespace sf::cli
