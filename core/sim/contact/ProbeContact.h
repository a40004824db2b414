#pragma once
// The probe: a sphere tool that collides with the coarse object, position
// based, with Coulomb friction (method.md, Pre-computation step 2). After the
// dynamic step, skin vertices inside the sphere are pushed to its surface and
// the corrections are carried to the grid nodes through the embedding; the
// tangential motion relative to the tool sticks while it is below mu times the
// normal correction and slides otherwise. Corrections change positions only;
// the caller turns them into velocities (dx / h) so momentum follows.

#include "common/Parameter.h"
#include "sim/contact/ToolPose.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace sf {

struct SphereTool {
    double radius = 0.0;
    ToolPose pose;
};

inline constexpr ParameterInfo kFriction{
    "friction",
    "Friction (mu)",
    "",
    0.0,
    10.0,
    true,
    true,
    0.5,
    "Coulomb friction between tool and skin: the skin sticks to the tool while the "
    "tangential pull stays below mu times the normal push, and slides above it."};
inline constexpr ParameterInfo kToolRadius{
    "tool_radius",
    "Tool radius",
    "m",
    0.0,
    1e6,
    false,
    true,
    0.0,
    "Radius of the sphere probe; 0 picks 8% of the skin's bounding-box diagonal."};

struct ContactSettings {
    double friction = kFriction.defaultValue; // Coulomb coefficient mu (static = kinetic here)
    int iterations = 4;                       // Gauss-Seidel sweeps over the contact vertices
    bool operator==(const ContactSettings&) const = default;
};

// What a frame's contact yields.
struct ContactState {
    std::vector<int> vertices;                            // skin vertices in contact
    Eigen::Vector3d contactPoint = Eigen::Vector3d::Zero(); // c: reference space, on the skin
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();       // outward, reference space
    Eigen::Vector3d toolForce = Eigen::Vector3d::Zero();    // force of the object on the tool
    double maxPenetration = 0.0;                            // before the correction
    bool inContact() const { return !vertices.empty(); }
};

class ProbeContact {
public:
    using Embedding = Eigen::SparseMatrix<double, Eigen::RowMajor>;

    // `embedding`: skin (rows) from grid nodes (columns); `restSkin` and
    // `restNormals`: the skin's reference positions and vertex normals;
    // `nodeMass`: lumped mass per node; `fixed`: 1 for a Dirichlet node.
    ProbeContact(const Embedding& embedding, std::vector<Eigen::Vector3d> restSkin,
                 std::vector<Eigen::Vector3d> restNormals, std::vector<double> nodeMass,
                 std::vector<char> fixed, ContactSettings settings = {});

    // Resolves contact for node positions `x` (3N, changed in place) after a step
    // of length `h`, the tool having moved from `previous` to `tool.pose`.
    // Allocates nothing once the buffers have grown to the largest contact seen.
    const ContactState& resolve(Eigen::VectorXd& x, const SphereTool& tool,
                                const ToolPose& previous, double h);

    // Forget the skin's previous positions (after a reset or a teleport).
    void reset() { havePrevious_ = false; }
    const ContactSettings& settings() const { return settings_; }

private:
    Eigen::Vector3d skinPosition(const Eigen::VectorXd& x, int vertex) const;
    void gatherCandidates(const Eigen::VectorXd& x, const SphereTool& tool);
    void correctVertex(Eigen::VectorXd& x, int vertex, const Eigen::Vector3d& delta);
    Eigen::Vector3d vertexCorrection(const Eigen::VectorXd& x, int k, const SphereTool& tool,
                                     const Eigen::Vector3d& toolMotion);
    void summarise(const Eigen::VectorXd& before, const Eigen::VectorXd& x, double h);
    bool mayTouch(const Eigen::VectorXd& x, const SphereTool& tool) const;

    const Embedding& embedding_;
    std::vector<Eigen::Vector3d> restSkin_, restNormals_;
    std::vector<double> nodeMass_;
    std::vector<char> fixed_;
    ContactSettings settings_;
    ContactState state_;
    std::vector<double> penetration_;            // per contact vertex, before correction
    Eigen::VectorXd before_;                     // node positions before the correction
    Eigen::VectorXd previousX_;                  // node positions after the last frame
    bool havePrevious_ = false;
};

} // namespace sf
