#pragma once
// The rotational part R of a deformation gradient F (F = R S), robust when the
// element is inverted (det F <= 0) or degenerate (flat, F = 0): R is always a
// proper rotation (det R = +1) and never NaN.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sf {

// Sign-fixed SVD (Irving, Teran, Fedkiw 2004, "Invertible finite elements", Sec. 5):
// F = U S V^T; if det(U V^T) < 0 the column of U that belongs to the smallest
// singular value is negated, so R = U V^T is the rotation closest to F. For a
// non-finite F the identity is returned.
Eigen::Matrix3d polarRotationSvd(const Eigen::Matrix3d& F);

// Mueller, Bender, Chentanez, Macklin 2016, "A Robust Method to Extract the
// Rotational Part of Deformations": maximises tr(R^T F) by rotating q about
// omega = sum_i r_i x f_i / |sum_i r_i . f_i| (r_i, f_i the columns of R and F),
// warm-started from q (the previous frame's rotation). Near the solution the
// Newton step replaces that damped one (see the .cpp). Stops when the update
// angle is below `angleTolerance`; q stays a unit quaternion throughout.
// Returns the iterations used (updates computed, including the last, tiny one).
int extractRotation(const Eigen::Matrix3d& F, Eigen::Quaterniond& q, int maxIterations = 20,
                    double angleTolerance = 1e-10);

} // namespace sf
