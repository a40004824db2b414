#pragma once
// Progress of long work on stderr (never stdout): "simulate  42% (51/120) ETA 3 s".

#include <chrono>
#include <string>

namespace sf::cli {

class Progress {
public:
    Progress(std::string what, int total, bool quiet);
    void advance(int done);
    void finish();

private:
    std::string what_;
    int total_;
    bool quiet_;
    std::chrono::steady_clock::time_point start_, lastPrint_;
};

} // namespace sf::cli
