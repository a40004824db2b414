#pragma once
// Summaries of per-frame measurements that the trajectory commands report.

#include "Report.h"

#include <algorithm>
#include <chrono>
#include <vector>

namespace sf::cli {

inline double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// The upper median; 0 for none.
inline double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

inline double maximum(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// When the tool was in contact along a trajectory: the first and the last
// frame with contact, and the frames between them without (a contact set that
// empties while the tool is still in: what training cannot build on).
struct ContactSpan {
    int frames = 0, first = -1, last = -1, gaps = 0;
    double maxTouchedArea = 0.0;

    void add(int frame, bool inContact, double touchedArea) {
        maxTouchedArea = std::max(maxTouchedArea, touchedArea);
        if (!inContact)
            return;
        ++frames;
        if (first < 0)
            first = frame;
        else
            gaps += frame - last - 1;
        last = frame;
    }
};

// The contact fields of simulate and accurate; -1 for a frame that never came.
inline void reportContact(Report& report, const ContactSpan& span) {
    report.set("contact_frames", span.frames);
    report.set("first_contact_frame", span.first);
    report.set("last_contact_frame", span.last);
    report.set("contact_gap_frames", span.gaps);
    report.set("max_touched_area", span.maxTouchedArea);
}

} // namespace sf::cli
