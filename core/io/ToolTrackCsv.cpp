#include "io/ToolTrackCsv.h"

#include "common/Error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace sf {
namespace {

// A track longer than this is not a tool track (and would not fit in memory
// as poses at any useful frame time).
constexpr std::size_t kMaxRows = 10'000'000;

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos)
        return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        out.push_back(trimmed(line.substr(start, comma - start)));
        if (comma == std::string::npos)
            return out;
        start = comma + 1;
    }
}

bool number(const std::string& text, double& value) {
    if (text.empty())
        return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

} // namespace

KeyframeTrack readToolTrackCsv(const std::string& path, Interpolation interpolation) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InvalidParameter(path, "cannot open the file");
    KeyframeTrack track;
    track.interpolation = interpolation;
    std::size_t columns = 0;
    bool first = true;
    std::string line;
    for (std::size_t lineNumber = 1; std::getline(in, line); ++lineNumber) {
        const std::string text = trimmed(line);
        if (text.empty() || text[0] == '#')
            continue;
        auto fail = [&](const std::string& why) -> void {
            throw InvalidParameter(path + " line " + std::to_string(lineNumber), why);
        };
        const std::vector<std::string> f = fields(text);
        std::vector<double> v(f.size());
        bool anyNumber = false;
        for (std::size_t i = 0; i < f.size(); ++i)
            anyNumber = number(f[i], v[i]) || anyNumber;
        // A header names its columns: none of its fields is a number (a first
        // row with a typo in one number is a bad row, not a header).
        if (first && !anyNumber) { // a header row
            first = false;
            if (f.size() != 4 && f.size() != 8)
                fail("the header names " + std::to_string(f.size()) +
                     " columns, not t,x,y,z or t,x,y,z,qx,qy,qz,qw");
            columns = f.size();
            continue;
        }
        first = false;
        if (f.size() != 4 && f.size() != 8)
            fail(std::to_string(f.size()) + " columns, not 4 (t,x,y,z) or 8 (t,x,y,z,qx,qy,qz,qw)");
        if (columns == 0)
            columns = f.size();
        if (f.size() != columns)
            fail(std::to_string(f.size()) + " columns where the rows before have " + std::to_string(columns));
        for (std::size_t i = 0; i < f.size(); ++i)
            if (!number(f[i], v[i]))
                fail("column " + std::to_string(i + 1) + " ('" + f[i] + "') is not a finite number");
        Keyframe k;
        k.time = v[0];
        k.pose.position = Eigen::Vector3d(v[1], v[2], v[3]);
        if (columns == 8) {
            k.pose.orientation = Eigen::Quaterniond(v[7], v[4], v[5], v[6]); // w, x, y, z
            if (!(k.pose.orientation.norm() > 1e-12))
                fail("the turn (qx,qy,qz,qw) has no length");
            k.pose.orientation.normalize();
        }
        if (!track.keyframes.empty() && !(k.time > track.keyframes.back().time))
            fail("the time " + f[0] + " s is not after the row before's");
        if (track.keyframes.size() == kMaxRows)
            fail("more than " + std::to_string(kMaxRows) + " rows");
        track.keyframes.push_back(k);
    }
    if (in.bad())
        throw InvalidParameter(path, "cannot read the file");
    if (track.keyframes.size() < 2)
        throw InvalidParameter(path, "holds " + std::to_string(track.keyframes.size()) +
                                         " pose rows; a track needs at least two");
    return track;
}

} // namespace sf
