#pragma once
// The probe: a sphere tool that collides with the coarse object's skin
// triangles, position based, with Coulomb friction (method.md, Pre-computation
// step 2). After the dynamic step, each skin triangle near the tool whose
// closest point lies inside the sphere (by more than a millionth of its
// radius) is pushed out to the sphere's surface:
// radially while the tool's centre is on the triangle's outward side or by an
// edge, and along the triangle's inward normal once the centre has crossed
// its plane over its interior (never through to the far side). A correction at a point of a triangle goes
// to its vertices by barycentric weights and on to the grid nodes through the
// embedding, as the smallest mass-weighted node correction. The tangential
// motion relative to the tool sticks while it is below mu times the normal
// correction and slides otherwise. Corrections change positions only; the
// caller turns them into velocities (dx / h) so momentum follows.
//
// How the corrections reach the rest of the grid is the caller's to say
// (setResponse): ProbeSimulation spreads them as the coarse step's own system
// would (StepResponse), and the tool force is the force that makes that move.
// Without a response only the nodes under the touched points move, and the
// tool force is minus their mass times the correction over h^2.
//
// Skin within 1% of the radius outside the sphere counts as touching (a
// contact offset) without being pushed.
//
// Fast tools: the tool's move over the frame is split into substeps of at
// most half its radius, each resolved in turn, so a tool cannot pass through
// a triangle between two frames (tested at 10 m/s).

#include "common/Parameter.h"
#include "mesh/Embedding.h"
#include "mesh/IndexedMesh.h"
#include "sim/contact/SkinTriangleIndex.h"
#include "sim/contact/ToolPose.h"
#include "mesh/TriangleGeometry.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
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
    int iterations = 4; // Gauss-Seidel sweeps over the touched triangles, at most (until one pushes nothing)
    bool operator==(const ContactSettings&) const = default;
};

// What a frame's contact yields. All of it describes the tool's final pose.
struct ContactState {
    std::vector<int> vertices;  // the contact set: vertices of the touched triangles, sorted
    std::vector<int> triangles; // the touched triangles, in the order first touched
    // c: the area-weighted centre of the touched region in reference space,
    // projected to the closest point of the reference skin (on `contactTriangle`).
    Eigen::Vector3d contactPoint = Eigen::Vector3d::Zero();
    int contactTriangle = -1;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(); // outward, reference space, area-weighted
    double touchedArea = 0.0;   // reference space: the skin inside the sphere, before the push
    Eigen::Vector3d toolForce = Eigen::Vector3d::Zero(); // force of the object on the tool
    double maxPenetration = 0.0;                          // before the correction
    bool inContact() const { return !vertices.empty(); }
};

class ProbeContact {
public:
    // `restSkin`: the skin's reference positions and triangles (outward
    // orientation is found per component); `embedding` of the skin in the grid
    // with element nodes `elements`; `nodeMass`: lumped mass per node;
    // `fixed`: 1 for a Dirichlet node. The skin, embedding and elements must
    // outlive the contact.
    ProbeContact(const IndexedMesh& restSkin, const Embedding& embedding,
                 const std::vector<std::array<int, 8>>& elements, std::vector<double> nodeMass,
                 std::vector<char> fixed, ContactSettings settings = {});

    // Resolves contact for node positions `x` (3N, changed in place) after a step
    // of length `h`, the tool having moved from `previous` to `tool.pose`.
    // Allocates nothing once the buffers have grown to the largest contact seen.
    const ContactState& resolve(Eigen::VectorXd& x, const SphereTool& tool,
                                const ToolPose& previous, double h);

    // The skin vertices of the tool's footprint in the last resolve: the
    // contact set and the vertices connected to it over skin edges within
    // `margin` of the touched region (reference distance from c, less the
    // radius of a disc of the touched area). Written into `out`, sorted.
    void footprint(double margin, std::vector<int>& out);

    // The frame's corrections `dx` (3 N) and the contact vertices -> the move
    // of every node (into `move`, 3 N) and the force on the body that makes
    // it; nothing to keep the corrections as they are.
    using Response = std::function<std::optional<Eigen::Vector3d>(
        const Eigen::VectorXd& dx, const std::vector<int>& vertices, Eigen::VectorXd& move)>;
    void setResponse(Response response) { response_ = std::move(response); }
    Response response() const { return response_; }

    // Forget the skin's previous positions (after a reset or a teleport).
    void reset() {
        havePrevious_ = false;
        queryRadius_ = 0.0;
    }
    const ContactSettings& settings() const { return settings_; }
    const SkinTriangleIndex& index() const { return index_; }

private:
    struct Touch {
        int triangle;
        Eigen::Vector3d barycentric; // of the closest point
        Eigen::Vector3d centroid;    // barycentric weights of the touched part's centroid
        double depth;
        double area;         // deformed, inside the sphere
        double deformedArea; // of the whole triangle, deformed
    };
    // A candidate triangle against the sphere of the current substep, as last
    // evaluated, and when: its elements' clock and travel then (see
    // elementChanged_).
    struct Probe {
        std::array<int, 3> vertex, element; // the triangle's skin vertices, and their elements
        ClosestPoint closest;
        Eigen::Vector3d direction = Eigen::Vector3d::Zero(); // where its closest point goes
        double distance = 0.0;  // of the tool's centre from the triangle
        double height = 0.0;    // of the tool's centre above the triangle's plane
        double depth = 0.0;     // of the push; <= 0 within the margin: touching, not pushed
        double twiceArea = 0.0; // of the triangle, deformed
        bool touching = false;  // within the margin, and not a far side the tool is leaving by
        std::uint64_t stamp = 0;
        std::array<double, 3> travel{}; // of its vertices' elements then
    };
    struct Ordered { // a candidate in the sweeps' order: (key, triangle), deepest first
        double key;  // -depth, or the gap outside the sphere
        int triangle, slot;
        bool operator<(const Ordered& o) const {
            return key < o.key || (key == o.key && triangle < o.triangle);
        }
    };
    Eigen::Vector3d skinPoint(const Eigen::VectorXd& x, int v) const;
    const Eigen::Vector3d& skinVertex(const Eigen::VectorXd& x, int v, int e);
    bool unchanged(const Probe& p) const;
    double travelOf(int e) const;
    double movedSince(const Probe& p) const;
    bool candidatesHold(const Eigen::VectorXd& x, const Eigen::Vector3d& centre, double reach,
                        double slack) const;
    void findCandidates(const Eigen::VectorXd& x, const Eigen::Vector3d& centre, double radius);
    bool mayTouch(const Eigen::VectorXd& x, const Eigen::Vector3d& centre, double reach) const;
    void probe(const Eigen::VectorXd& x, int slot, const Eigen::Vector3d& centre, double radius,
               const Eigen::Vector3d& stepMotion);
    void orderByDepth(const Eigen::VectorXd& x, const Eigen::Vector3d& centre, double radius,
                      const Eigen::Vector3d& stepMotion, bool record);
    bool pushTriangle(Eigen::VectorXd& x, int slot, const Eigen::Vector3d& centre, double radius,
                      const Eigen::Vector3d& stepMotion, const Eigen::Vector3d* frameMotion);
    void movePoint(Eigen::VectorXd& x, const std::array<int, 3>& triangle,
                   const Eigen::Vector3d& barycentric, const Eigen::Vector3d& delta);
    void respond(Eigen::VectorXd& x, double h);
    void summarise();

    const IndexedMesh& skin_;
    const Embedding& embedding_;
    const std::vector<std::array<int, 8>>& elements_;
    std::vector<std::array<double, 8>> cornerWeights_; // per skin vertex, in corner order
    SkinTriangleIndex index_;
    std::vector<double> outward_;   // +1 or -1 per triangle: its winding's normal points out
    std::vector<std::pair<Eigen::Vector3d, double>> restShape_; // per triangle: outward normal, area
    std::vector<int> neighbourStart_, neighbours_; // CSR: skin vertex -> vertices over an edge
    std::vector<double> nodeMass_;
    std::vector<char> fixed_;
    ContactSettings settings_;
    ContactState state_;
    std::vector<int> candidates_;   // triangles near the tool's swept sphere
    Eigen::VectorXd queryX_;        // the node positions, centre and radius they were found for
    Eigen::Vector3d queryCentre_ = Eigen::Vector3d::Zero();
    double queryRadius_ = 0.0;      // 0: none yet
    std::vector<Probe> probes_;     // per candidate
    std::vector<Ordered> byDepth_;  // the candidates, sorted
    std::vector<int> nearby_;       // the candidates a substep's pushes can reach, deepest first
    std::vector<Touch> touches_;    // per touched triangle, as found
    std::vector<int> vertexMark_;   // == mark_: seen in this search
    int mark_ = 0;
    std::vector<int> queue_;        // footprint's breadth-first search
    // What a push changed, so that the sweeps recompute only what moved. The
    // clock ticks at each frame and each push; an element's entry is the tick of
    // the last push that moved one of its nodes, and its travel this frame the
    // sum of those pushes' largest moves of its nodes (pushTravel_: the push
    // being applied), which bounds how far any skin point it carries has moved
    // (its weights are convex).
    std::uint64_t clock_ = 0, frameStart_ = 0;
    std::vector<std::uint64_t> elementChanged_;
    std::vector<double> elementTravel_, pushTravel_;
    std::vector<int> nodeElementStart_, nodeElements_; // CSR: node -> its elements
    double weightBound_ = 1.0; // the largest sum of |weights| of a skin vertex
    struct ElementNodes {
        Eigen::Matrix<double, 3, 8> x;
        std::uint64_t stamp = 0;
    };
    std::vector<ElementNodes> elementNodes_;      // per element, when copied
    std::vector<Eigen::Vector3d> vertexPosition_; // deformed skin vertices, when computed
    std::vector<std::uint64_t> vertexStamp_;      // ... at this tick
    // This frame's corrections: the nodes moved, in order, and by how much (3 N,
    // zero elsewhere); the response's move of every node.
    std::vector<int> movedNodes_;
    std::vector<std::uint64_t> nodeMoved_; // frameStart_ of the frame that last moved it
    Eigen::VectorXd correction_, move_;
    Response response_;
    Eigen::VectorXd previousX_;     // node positions after the last frame
    bool havePrevious_ = false;
};

} // namespace sf
