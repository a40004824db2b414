#pragma once
// The coarse grid's elements as co-rotated linear hexahedra (Mueller & Gross 2004,
// "Interactive Virtual Materials"): per element a rotation R_e from the polar
// decomposition of F at the centre, the elastic force f_e = -R_e K_e (R_e^T x_e -
// x0_e) and the warped stiffness R_e K_e R_e^T, applied matrix-free.
//
// K_e (hexStiffness; by default selective reduced, so that the few large
// elements do not lock) is built once at rest and used in the co-rotated
// frame, so the integration rule costs nothing per step. K_e is linear in
// Young's modulus, so congruent elements (all cells of a HexGrid) share one K
// for E = 1 and keep only their own E: the 4.6 KB matrix stays in L1.

#include "mesh/HexGrid.h"
#include "sim/fem/HexElement.h"
#include "sim/fem/HexShapes.h"
#include "sim/fem/Material.h"
#include "sim/fem/NodeElements.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

namespace sf {

class CorotationalHexes {
public:
    // `youngsModuli` per element; empty means the material's everywhere.
    CorotationalHexes(const HexGrid& grid, const ElasticMaterial& material,
                      VolumeIntegration integration, const std::vector<double>& youngsModuli);

    int elementCount() const { return static_cast<int>(elements_.size()); }
    const std::array<int, 8>& element(int e) const { return elements_[e]; }
    const Eigen::Matrix3d& rotation(int e) const { return rotations_[e]; }
    double youngsModulus(int e) const { return youngsModuli_[e]; }
    void setYoungsModuli(const std::vector<double>& youngsModuli);

    // Lumped nodal masses, one per DOF (3 N).
    Eigen::VectorXd lumpedMass(int nodeCount, double density) const;
    // The assembled rest stiffness K0 (3 N x 3 N, both triangles).
    Eigen::SparseMatrix<double> restStiffness(int nodeCount) const;

    void resetRotations();
    // R_e from F at the centre of each element at positions x (3 N): warm-started
    // from the last R_e (Mueller et al. 2016), or from scratch by SVD. Inverted
    // elements (det F <= 0) always take the sign-fixed SVD (Irving et al. 2004).
    // Returns the total number of polar iterations.
    int updateRotations(const Eigen::VectorXd& x, bool fromScratch);

    // Per node, the rotation nearest to the sum of its elements' R_e: the frame in
    // which the warped stiffness around the node looks like the rest one. Tracked
    // over the steps by one warm-started iteration, or from scratch by SVD.
    // Nodes with skip[node] (fixed ones: the preconditioner ignores their
    // frames) keep theirs. Returns the polar iterations.
    int updateNodeRotations(bool fromScratch, const std::vector<bool>& skip);
    const Eigen::Matrix3d& nodeRotation(int node) const { return nodeRotations_[node]; }
    const std::vector<Eigen::Matrix3d>& nodeRotations() const { return nodeRotations_; }

    // f += -R K (R^T x - x0) for every element; returns the co-rotated elastic
    // energy sum_e 0.5 (R^T x - x0)^T K (R^T x - x0).
    double addElasticForces(const Eigen::VectorXd& x, Eigen::VectorXd& f) const;
    // y += scale * sum_e R_e K_e R_e^T x_e, the warped stiffness times x.
    void addWarpedStiffnessTimes(const Eigen::VectorXd& x, double scale, Eigen::VectorXd& y) const;

private:
    struct Shape {
        HexNodes offsets;           // rest corners minus corner 0
        HexStiffness unitStiffness; // K_e for E = 1
        HexGradients centreGradients;
    };

    HexShapes<Shape> shapes_;
    std::vector<std::array<int, 8>> elements_;
    std::vector<double> youngsModuli_;
    std::vector<Eigen::Matrix3d> rotations_;
    std::vector<Eigen::Quaterniond> quaternions_;
    std::vector<Eigen::Vector3d> restNodes_;
    NodeElements nodeElements_;
    std::vector<Eigen::Matrix3d> nodeRotations_;
    std::vector<Eigen::Quaterniond> nodeQuaternions_;
};

} // namespace sf
