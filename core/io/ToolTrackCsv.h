#pragma once
// A recorded tool track or a keyframe list in CSV: one row a pose,
// t,x,y,z[,qx,qy,qz,qw] (seconds, metres, a unit quaternion), an optional
// header row, blank lines and lines starting with '#' ignored. Every row has
// the same number of columns and a later time than the row before.

#include "train/Keyframes.h"

#include <string>

namespace sf {

// Throws InvalidParameter "FILE line N: reason" for the first malformed row
// (or "FILE: reason" for an unreadable or empty file); nothing is kept then.
KeyframeTrack readToolTrackCsv(const std::string& path, Interpolation interpolation);

} // namespace sf
