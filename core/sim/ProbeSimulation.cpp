#include "sim/ProbeSimulation.h"

#include "common/Error.h"
#include "mesh/SurfaceMesh.h"

#include <chrono>

namespace sf {
namespace {

std::vector<Eigen::Vector3d> vertexNormals(const IndexedMesh& skin) {
    const SurfaceMesh mesh = buildSurfaceMesh(skin);
    std::vector<Eigen::Vector3d> normals(skin.positions.size());
    for (auto v : mesh.vertices()) {
        const auto& n = mesh.normal(v);
        normals[v.idx()] = Eigen::Vector3d(n[0], n[1], n[2]);
    }
    return normals;
}

std::vector<double> nodeMasses(const CoarseModel& model) {
    std::vector<double> mass(model.nodeCount());
    for (int i = 0; i < model.nodeCount(); ++i)
        mass[i] = model.lumpedMass()[3 * i];
    return mass;
}

std::vector<char> fixedFlags(const CoarseModel& model) {
    std::vector<char> fixed(model.nodeCount(), 0);
    for (int i : model.settings().fixedNodes)
        fixed[i] = 1;
    return fixed;
}

double radiusChecked(double radius) {
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw InvalidParameter("tool_radius", "must be a positive length");
    return radius;
}

} // namespace

ProbeSimulation::ProbeSimulation(const HexGrid& grid, const CoarseSettings& settings,
                                 const IndexedMesh& skin, double toolRadius,
                                 const ContactSettings& contact)
    : model_(grid, settings), embedding_(embedPoints(skin.positions, grid)),
      contact_(embedding_.weights, skin.positions, vertexNormals(skin), nodeMasses(model_),
               fixedFlags(model_), contact) {
    tool_.radius = radiusChecked(toolRadius);
}

ProbeFrame ProbeSimulation::advance(const ToolPose& pose) {
    const auto start = std::chrono::steady_clock::now();
    ProbeFrame frame;
    frame.step = model_.step();
    tool_.pose = pose;
    x_ = model_.positions();
    contactState_ = contact_.resolve(x_, tool_, havePose_ ? previousPose_ : pose,
                                     model_.settings().timeStep);
    if (contactState_.inContact())
        model_.correctPositions(x_);
    previousPose_ = pose;
    havePose_ = true;
    frame.contactVertices = static_cast<int>(contactState_.vertices.size());
    frame.contactPoint = contactState_.contactPoint;
    frame.contactNormal = contactState_.normal;
    frame.toolForce = contactState_.toolForce;
    const Eigen::VectorXd& x = model_.positions();
    frame.finite = x.allFinite() && model_.velocities().allFinite();
    frame.maxDisplacement =
        (x - model_.restPositions()).reshaped(3, x.size() / 3).colwise().norm().maxCoeff();
    frame.milliseconds = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - start).count();
    return frame;
}

void ProbeSimulation::reset() {
    model_.reset();
    contact_.reset();
    havePose_ = false;
}

void ProbeSimulation::skinPositions(std::vector<Eigen::Vector3d>& out) const {
    const Eigen::VectorXd& x = model_.positions();
    out.resize(embedding_.weights.rows());
    for (int j = 0; j < embedding_.weights.rows(); ++j) {
        Eigen::Vector3d s = Eigen::Vector3d::Zero();
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(embedding_.weights, j);
             it; ++it)
            s += it.value() * x.segment<3>(3 * it.col());
        out[j] = s;
    }
}

} // namespace sf
