#include "sim/contact/ProbeContact.h"

#include "mesh/OutwardNormals.h"
#include "mesh/TriangleGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sf {
namespace {

// A fast tool moves at most this fraction of its radius per substep: a
// triangle it crosses is then at most half a radius behind its centre, on the
// side the push restores.
constexpr double kSubstepFraction = 0.5;

// The candidates are found for the tool's reach plus this fraction of its
// radius, and kept for the frames after while the tool and the skin move less
// than that margin (candidatesHold): a slow tool and a skin at rest query the
// index once in several frames.
constexpr double kQuerySlack = 0.1;

// Depths below this fraction of the tool's radius are left as they are (15 nm
// for a 15 mm tool): the round-off of earlier pushes, and the echoes of a
// push in its neighbours (shared nodes move them back in by 1e-9 to 1e-7 of
// the radius), whose pushes would send the sweep over every triangle after
// them once more for nothing any model resolves.
constexpr double kPushTolerance = 1e-6;

// Skin within this fraction of the tool's radius outside its surface is in
// contact too, though not pushed (a contact offset): a soft skin that the tool
// stops pushing runs ahead of it by a hair for a frame (0.17% of the radius on
// the Wuson model at the end of a press), and a frame whose contact set
// empties while the tool is in trains nothing.
constexpr double kContactMargin = 0.01;

// Skin vertex -> the vertices it shares an edge with (CSR, sorted, unique).
void vertexNeighbours(const IndexedMesh& skin, std::vector<int>& start, std::vector<int>& list) {
    std::vector<std::vector<int>> adjacent(skin.positions.size());
    for (const auto& t : skin.triangles)
        for (int k = 0; k < 3; ++k) {
            adjacent[std::size_t(t[k])].push_back(t[(k + 1) % 3]);
            adjacent[std::size_t(t[(k + 1) % 3])].push_back(t[k]);
        }
    start.assign(1, 0);
    for (auto& a : adjacent) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
        list.insert(list.end(), a.begin(), a.end());
        start.push_back(int(list.size()));
    }
}

} // namespace

ProbeContact::ProbeContact(const IndexedMesh& restSkin, const Embedding& embedding,
                           const std::vector<std::array<int, 8>>& elements,
                           std::vector<double> nodeMass, std::vector<char> fixed,
                           ContactSettings settings)
    : skin_(restSkin), embedding_(embedding), elements_(elements),
      index_(restSkin, embedding, elements),
      outward_(outwardSigns(restSkin)), nodeMass_(std::move(nodeMass)), fixed_(std::move(fixed)),
      settings_(settings),
      vertexMark_(restSkin.positions.size(), 0),
      elementChanged_(elements.size(), 0), elementTravel_(elements.size(), 0.0),
      pushTravel_(elements.size(), 0.0),
      elementNodes_(elements.size()), vertexPosition_(restSkin.positions.size()), vertexStamp_(restSkin.positions.size(), 0),
      previousX_(3 * nodeMass_.size()) {
    nodeMoved_.assign(nodeMass_.size(), 0);
    correction_.setZero(3 * Eigen::Index(nodeMass_.size()));
    move_.setZero(3 * Eigen::Index(nodeMass_.size()));
    vertexNeighbours(restSkin, neighbourStart_, neighbours_);
    restShape_.reserve(restSkin.triangles.size());
    for (std::size_t t = 0; t < restSkin.triangles.size(); ++t) {
        const auto& tri = restSkin.triangles[t];
        const Eigen::Vector3d& a = restSkin.positions[tri[0]];
        const Eigen::Vector3d& b = restSkin.positions[tri[1]];
        const Eigen::Vector3d& c = restSkin.positions[tri[2]];
        const Eigen::Vector3d area = 0.5 * outward_[t] * (b - a).cross(c - a);
        restShape_.emplace_back(area.normalized(), area.norm());
    }
    // The embedding's trilinear weights, in the element's corner order.
    cornerWeights_.resize(restSkin.positions.size());
    for (std::size_t v = 0; v < cornerWeights_.size(); ++v) {
        double sum = 0.0;
        for (std::size_t a = 0; a < 8; ++a) {
            double w = 1.0;
            for (std::size_t axis = 0; axis < 3; ++axis)
                w *= kHexCorners[a][axis] ? embedding.local[v][int(axis)] : 1.0 - embedding.local[v][int(axis)];
            cornerWeights_[v][a] = w;
            sum += std::abs(w);
        }
        weightBound_ = std::max(weightBound_, sum);
    }
    nodeElementStart_.assign(nodeMass_.size() + 1, 0);
    for (const auto& element : elements)
        for (int node : element)
            ++nodeElementStart_[std::size_t(node) + 1];
    std::partial_sum(nodeElementStart_.begin(), nodeElementStart_.end(), nodeElementStart_.begin());
    nodeElements_.resize(std::size_t(nodeElementStart_.back()));
    std::vector<int> fill(nodeElementStart_.begin(), nodeElementStart_.end() - 1);
    for (std::size_t e = 0; e < elements.size(); ++e)
        for (int node : elements[e])
            nodeElements_[std::size_t(fill[std::size_t(node)]++)] = int(e);
}

// Skin vertex v from node positions x: the trilinear weights of its element's
// corners (the embedding's row, in corner order), without the sparse row's
// indirection.
Eigen::Vector3d ProbeContact::skinPoint(const Eigen::VectorXd& x, int v) const {
    const auto& nodes = elements_[std::size_t(embedding_.elementOf[std::size_t(v)])];
    const auto& w = cornerWeights_[std::size_t(v)];
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < 8; ++a)
        s += w[a] * x.segment<3>(3 * nodes[a]);
    return s;
}

// Skin vertex v (of element e) for the frame's node positions x, computed once
// until a push moves one of its element's nodes.
inline const Eigen::Vector3d& ProbeContact::skinVertex(const Eigen::VectorXd& x, int v, int e) {
    const std::uint64_t stamp = vertexStamp_[std::size_t(v)];
    const std::uint64_t changed = elementChanged_[std::size_t(e)];
    if (stamp < frameStart_ || stamp < changed) {
        // The element's nodes side by side, copied once until a push moves one.
        ElementNodes& nodes = elementNodes_[std::size_t(e)];
        if (nodes.stamp < frameStart_ || nodes.stamp < changed) {
            const auto& corner = elements_[std::size_t(e)];
            for (int a = 0; a < 8; ++a)
                nodes.x.col(a) = x.segment<3>(3 * corner[std::size_t(a)]);
            nodes.stamp = clock_;
        }
        vertexPosition_[std::size_t(v)] =
            nodes.x * Eigen::Map<const Eigen::Matrix<double, 8, 1>>(cornerWeights_[std::size_t(v)].data());
        vertexStamp_[std::size_t(v)] = clock_;
    }
    return vertexPosition_[std::size_t(v)];
}

// No push has moved a node of the probe's elements since it was made.
inline bool ProbeContact::unchanged(const Probe& p) const {
    for (int e : p.element)
        if (elementChanged_[std::size_t(e)] > p.stamp)
            return false;
    return true;
}

// Element e's travel this frame.
inline double ProbeContact::travelOf(int e) const {
    return elementChanged_[std::size_t(e)] >= frameStart_ ? elementTravel_[std::size_t(e)] : 0.0;
}

// How far the probe's triangle can have moved since it was made: a point of
// it moves by a combination of its vertices' moves, each at most its
// element's travel since (times weightBound_).
inline double ProbeContact::movedSince(const Probe& p) const {
    double moved = 0.0;
    for (std::size_t i = 0; i < 3; ++i)
        moved = std::max(moved, travelOf(p.element[i]) - p.travel[i]);
    return weightBound_ * moved;
}

// Moves the free nodes under the point sum_i b_i s_i of a triangle so that the
// point moves by `delta`: with the point's node coefficients c_a = sum_i b_i A_ia,
// the smallest mass-weighted correction, dx_a = c_a / m_a * delta / sum_k c_k^2 / m_k.
void ProbeContact::movePoint(Eigen::VectorXd& x, const std::array<int, 3>& triangle,
                             const Eigen::Vector3d& barycentric, const Eigen::Vector3d& delta) {
    std::array<std::pair<int, double>, 24> coefficient;
    int n = 0;
    const int e0 = embedding_.elementOf[std::size_t(triangle[0])];
    const bool oneElement = embedding_.elementOf[std::size_t(triangle[1])] == e0 &&
                            embedding_.elementOf[std::size_t(triangle[2])] == e0;
    for (int i = 0; i < 3; ++i) {
        const int v = triangle[std::size_t(i)];
        const auto& nodes = elements_[std::size_t(embedding_.elementOf[std::size_t(v)])];
        for (std::size_t a = 0; a < 8; ++a) {
            const double c = barycentric[i] * cornerWeights_[std::size_t(v)][a];
            if (oneElement) { // the usual case: the same 8 nodes for all three
                if (i == 0)
                    coefficient[a] = {nodes[a], c};
                else
                    coefficient[a].second += c;
                continue;
            }
            auto slot = std::find_if(coefficient.begin(), coefficient.begin() + n,
                                     [&](const auto& k) { return k.first == nodes[a]; });
            if (slot == coefficient.begin() + n)
                coefficient[std::size_t(n++)] = {nodes[a], 0.0};
            slot->second += c;
        }
    }
    if (oneElement)
        n = 8;
    double denominator = 0.0;
    for (int k = 0; k < n; ++k) {
        const auto [node, c] = coefficient[std::size_t(k)];
        if (!fixed_[std::size_t(node)])
            denominator += c * c / nodeMass_[std::size_t(node)];
    }
    if (!(denominator > 0.0))
        return; // held by fixed nodes only: the support wins
    // Every element with a moved node: its skin points have moved, by at most
    // its nodes' largest move (times weightBound_); its travel adds that.
    const std::uint64_t now = ++clock_;
    const double size = delta.norm();
    for (int k = 0; k < n; ++k) {
        const auto [node, c] = coefficient[std::size_t(k)];
        if (fixed_[std::size_t(node)])
            continue;
        const double share = c / nodeMass_[std::size_t(node)] / denominator;
        x.segment<3>(3 * node) += share * delta;
        correction_.segment<3>(3 * node) += share * delta;
        if (nodeMoved_[std::size_t(node)] != frameStart_) {
            nodeMoved_[std::size_t(node)] = frameStart_;
            movedNodes_.push_back(node);
        }
        if (share == 0.0) // a corner the point does not weigh: unmoved
            continue;
        const double move = std::abs(share) * size;
        for (int i = nodeElementStart_[std::size_t(node)]; i < nodeElementStart_[std::size_t(node) + 1]; ++i) {
            const auto e = std::size_t(nodeElements_[std::size_t(i)]);
            if (elementChanged_[e] != now) {
                if (elementChanged_[e] < frameStart_)
                    elementTravel_[e] = 0.0;
                elementChanged_[e] = now;
                pushTravel_[e] = 0.0;
            }
            if (move > pushTravel_[e]) {
                elementTravel_[e] += move - pushTravel_[e];
                pushTravel_[e] = move;
            }
        }
    }
}

// Candidate `slot` against the sphere at `centre`, the tool moving by
// `stepMotion` this substep: whether its closest point is within the margin,
// and the push that resolves it.
void ProbeContact::probe(const Eigen::VectorXd& x, int slot, const Eigen::Vector3d& centre,
                         double radius, const Eigen::Vector3d& stepMotion) {
    Probe& p = probes_[std::size_t(slot)];
    const int t = candidates_[std::size_t(slot)];
    const Eigen::Vector3d& a = skinVertex(x, p.vertex[0], p.element[0]);
    const Eigen::Vector3d& b = skinVertex(x, p.vertex[1], p.element[1]);
    const Eigen::Vector3d& c = skinVertex(x, p.vertex[2], p.element[2]);
    p.stamp = clock_;
    for (std::size_t i = 0; i < 3; ++i)
        p.travel[i] = travelOf(p.element[i]);
    p.touching = false;
    // The triangle's box first: most candidates away from the contact miss
    // the sphere by more than their size, and their box's distance is a bound
    // on theirs that serves as well as it (a lower bound, see pushTriangle).
    const double touch = (1.0 + kContactMargin) * radius;
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    const double boxGap2 = (centre.cwiseMax(lo).cwiseMin(hi) - centre).squaredNorm();
    if (boxGap2 >= touch * touch) {
        p.distance = std::sqrt(boxGap2);
        return;
    }
    p.closest = closestPointOnTriangle(centre, a, b, c);
    const Eigen::Vector3d offset = centre - p.closest.point;
    p.distance = offset.norm();
    if (p.distance >= touch)
        return;
    const Eigen::Vector3d area = outward_[std::size_t(t)] * (b - a).cross(c - a);
    p.twiceArea = area.norm();
    if (!(p.twiceArea > 0.0))
        return;
    const Eigen::Vector3d n = area / p.twiceArea;
    p.height = n.dot(offset);
    if (p.distance < radius && p.height < 0.0 && (p.closest.barycentric.array() > 0.0).all()) {
        // The centre is behind the triangle, over its interior: the tool has come
        // through it (or appeared inside), so the triangle goes back under the
        // sphere, never out through to its far side. Unless the tool is leaving
        // through it outwards: then the triangle is the object's far side.
        if (n.dot(stepMotion) > 0.0)
            return;
        p.direction = -n;
        p.depth = radius - p.height;
    } else {
        // In front, or touching an edge or a corner: straight away from the centre.
        p.direction = p.distance > 1e-12 * radius ? Eigen::Vector3d(-offset / p.distance)
                                                  : Eigen::Vector3d(-n);
        p.depth = radius - p.distance; // <= 0 within the margin: touching, not pushed
    }
    p.touching = true;
}

// Orders the candidates deepest first, so that a press is resolved from its
// centre outwards: the first push is then the straightest, and the order of
// the triangles does not tilt the whole push. Keeps for the sweeps only the
// triangles the pushes can reach: a push moves skin by about its depth (a
// vertex on a node by up to twice that), so those farther from the sphere
// than a few times the deepest penetration stay where they are. On the
// frame's last substep, records the touched triangles before any push: the
// contact as found.
void ProbeContact::orderByDepth(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                                double radius, const Eigen::Vector3d& stepMotion, bool record) {
    byDepth_.clear();
    double deepest = 0.0;
    for (int slot = 0; slot < int(candidates_.size()); ++slot) {
        probe(x, slot, centre, radius, stepMotion);
        const Probe& p = probes_[std::size_t(slot)];
        const int t = candidates_[std::size_t(slot)];
        if (!p.touching) {
            byDepth_.push_back({std::max(0.0, p.distance - radius), t, slot});
            continue;
        }
        byDepth_.push_back({-std::max(p.depth, 0.0), t, slot});
        deepest = std::max(deepest, p.depth);
        if (!record)
            continue;
        const double planeRadius = std::sqrt(std::max(0.0, radius * radius - p.height * p.height));
        const Eigen::Vector3d& a = skinVertex(x, p.vertex[0], p.element[0]);
        const Eigen::Vector3d& b = skinVertex(x, p.vertex[1], p.element[1]);
        const Eigen::Vector3d& c = skinVertex(x, p.vertex[2], p.element[2]);
        // Touching within the margin only: the sphere's disc misses the triangle.
        const DiscCut cut = p.distance < radius
                                ? triangleDiscCut(a, b, c, centre, planeRadius)
                                : DiscCut{0.0, p.closest.point, p.closest.barycentric};
        touches_.push_back({t, p.closest.barycentric, cut.weights, p.depth, cut.area, 0.5 * p.twiceArea});
    }
    // Only the reachable ones are ordered: most candidates are beyond reach.
    const double reach = kContactMargin * radius + 4.0 * deepest;
    const auto end = std::partition(byDepth_.begin(), byDepth_.end(), [reach](const Ordered& o) { return o.key <= reach; });
    std::sort(byDepth_.begin(), end);
    nearby_.clear();
    for (auto it = byDepth_.begin(); it != end; ++it)
        nearby_.push_back(it->slot);
}

// Pushes candidate `slot` out of the sphere. `frameMotion` is given on the
// frame's last substep, where friction acts on the motion relative to the tool
// since the last frame (Macklin et al. 2014, Sec. 6.1). A candidate is
// evaluated again only when a push has moved its elements since, and not even
// then while it stays outside the sphere by more than they have moved.
bool ProbeContact::pushTriangle(Eigen::VectorXd& x, int slot, const Eigen::Vector3d& centre,
                                double radius, const Eigen::Vector3d& stepMotion,
                                const Eigen::Vector3d* frameMotion) {
    const Probe& p = probes_[std::size_t(slot)];
    const auto& tri = skin_.triangles[std::size_t(candidates_[std::size_t(slot)])];
    if (!unchanged(p)) {
        // Outside the sphere by more than anything can have moved it (the
        // 1e-9 covers the round-off of the bound): neither in front nor, having
        // come through, behind it.
        if (p.distance - movedSince(p) > (1.0 + 1e-9) * radius)
            return false;
        probe(x, slot, centre, radius, stepMotion);
    }
    if (!p.touching || !(p.depth > kPushTolerance * radius))
        return false;
    const Eigen::Vector3d& b = p.closest.barycentric;
    Eigen::Vector3d delta = p.depth * p.direction;
    if (frameMotion && havePrevious_ && settings_.friction > 0.0) {
        Eigen::Vector3d previous = Eigen::Vector3d::Zero();
        for (int i = 0; i < 3; ++i)
            previous += b[i] * skinPoint(previousX_, tri[std::size_t(i)]);
        const Eigen::Vector3d relative = (p.closest.point + delta - previous) - *frameMotion;
        const Eigen::Vector3d tangential = relative - relative.dot(p.direction) * p.direction;
        const double slip = tangential.norm();
        const double limit = settings_.friction * p.depth;
        delta -= slip <= limit ? tangential : Eigen::Vector3d(tangential * (limit / slip));
    }
    movePoint(x, tri, b, delta);
    return true;
}

// The frame's corrections as the grid takes them (see setResponse), and the
// force of the object on the tool: minus the force that made them.
void ProbeContact::respond(Eigen::VectorXd& x, double h) {
    state_.toolForce.setZero();
    if (movedNodes_.empty())
        return;
    const std::optional<Eigen::Vector3d> force =
        response_ ? response_(correction_, state_.vertices, move_) : std::nullopt;
    if (force) {
        x += move_ - correction_;
        state_.toolForce = -*force;
    } else {
        Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
        for (int node : movedNodes_)
            impulse += nodeMass_[std::size_t(node)] * correction_.segment<3>(3 * node);
        state_.toolForce = -impulse / (h * h);
    }
    for (int node : movedNodes_)
        correction_.segment<3>(3 * node).setZero();
    movedNodes_.clear();
}

void ProbeContact::summarise() {
    state_.vertices.clear();
    state_.triangles.clear();
    state_.maxPenetration = 0.0;
    state_.touchedArea = 0.0;
    state_.contactPoint.setZero();
    state_.normal.setZero();
    state_.contactTriangle = -1;
    if (touches_.empty())
        return;
    ++mark_;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), byDepth = Eigen::Vector3d::Zero();
    double depthSum = 0.0;
    for (const Touch& touch : touches_) {
        const auto& tri = skin_.triangles[std::size_t(touch.triangle)];
        state_.triangles.push_back(touch.triangle);
        for (int v : tri)
            if (vertexMark_[std::size_t(v)] != mark_) {
                vertexMark_[std::size_t(v)] = mark_;
                state_.vertices.push_back(v);
            }
        const Eigen::Vector3d& a = skin_.positions[tri[0]];
        const Eigen::Vector3d& b = skin_.positions[tri[1]];
        const Eigen::Vector3d& c = skin_.positions[tri[2]];
        const auto [restNormal, restArea] = restShape_[std::size_t(touch.triangle)];
        // The touched part of the triangle, carried back to reference space.
        const double area = touch.deformedArea > 0.0 ? touch.area * restArea / touch.deformedArea : 0.0;
        auto atWeights = [&](const Eigen::Vector3d& w) { return Eigen::Vector3d(w[0] * a + w[1] * b + w[2] * c); };
        centre += area * atWeights(touch.centroid);
        // Touches within the margin only weigh a hair (they have no depth).
        const double depth = std::max(touch.depth, 0.0) + 1e-12;
        byDepth += depth * atWeights(touch.barycentric);
        depthSum += depth;
        state_.normal += (area > 0.0 ? area : depth) * restNormal;
        state_.touchedArea += area;
        state_.maxPenetration = std::max(state_.maxPenetration, touch.depth);
    }
    std::sort(state_.vertices.begin(), state_.vertices.end());
    // A touch grazing edges only has no area: its points weigh by depth.
    centre = state_.touchedArea > 0.0 ? Eigen::Vector3d(centre / state_.touchedArea)
                                      : Eigen::Vector3d(byDepth / depthSum);
    const SkinTriangleIndex::ReferencePoint onSkin = index_.closestReferencePoint(centre);
    state_.contactPoint = onSkin.point;
    state_.contactTriangle = onSkin.triangle;
    if (state_.normal.norm() > 0.0)
        state_.normal.normalize();
}

// The tool's reach against the box around the grid: nothing to do when apart.
bool ProbeContact::mayTouch(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                            double reach) const {
    const auto nodes = x.reshaped(3, x.size() / 3);
    const Eigen::Vector3d lo = nodes.rowwise().minCoeff(), hi = nodes.rowwise().maxCoeff();
    return (centre.cwiseMax(lo).cwiseMin(hi) - centre).squaredNorm() < reach * reach;
}

// The last query's candidates are every triangle that could come within its
// radius of its centre for its node positions; a triangle within `reach` of
// `centre` now was within reach + |centre - then| + weightBound_ d of the old
// centre then, d the largest node move since (a skin point moves by at most
// weightBound_ times that). A set found for a much larger reach (a fast move,
// a larger tool) is not kept: its extra triangles would cost every frame.
bool ProbeContact::candidatesHold(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                                  double reach, double slack) const {
    if (!(queryRadius_ > 0.0) || queryRadius_ > reach + 2.0 * slack || queryX_.size() != x.size())
        return false;
    const double room = queryRadius_ - reach - (centre - queryCentre_).norm();
    if (!(room > 0.0))
        return false;
    const double d2 = (x - queryX_).reshaped(3, x.size() / 3).colwise().squaredNorm().maxCoeff();
    return weightBound_ * std::sqrt(d2) <= room;
}

void ProbeContact::findCandidates(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                                  double radius) {
    queryX_ = x;
    queryCentre_ = centre;
    queryRadius_ = radius;
    candidates_.clear();
    index_.query(x, centre, radius, candidates_);
    probes_.resize(candidates_.size());
    for (std::size_t slot = 0; slot < candidates_.size(); ++slot) {
        Probe& p = probes_[slot];
        p.vertex = skin_.triangles[std::size_t(candidates_[slot])];
        for (int i = 0; i < 3; ++i)
            p.element[std::size_t(i)] = embedding_.elementOf[std::size_t(p.vertex[std::size_t(i)])];
    }
}

const ContactState& ProbeContact::resolve(Eigen::VectorXd& x, const SphereTool& tool,
                                          const ToolPose& previous, double h) {
    const Eigen::Vector3d end = tool.pose.position, move = end - previous.position;
    const double moved = move.norm();
    // The sphere swept from the last pose to this one lies in this ball.
    const Eigen::Vector3d middle = end - 0.5 * move;
    const double reach = tool.radius + 0.5 * moved;
    touches_.clear();
    ++mark_;
    frameStart_ = ++clock_;
    // The candidates kept, or the tool near the grid's box: a query.
    const double slack = kQuerySlack * tool.radius;
    bool near = candidatesHold(x, middle, reach, slack);
    if (!near && mayTouch(x, middle, reach)) {
        findCandidates(x, middle, reach + slack);
        near = true;
    }
    if (near) {
        const int substeps =
            std::max(1, int(std::ceil(moved / (kSubstepFraction * tool.radius))));
        const Eigen::Vector3d stepMotion = move / substeps;
        for (int s = 1; s <= substeps && !candidates_.empty(); ++s) {
            const Eigen::Vector3d centre = s == substeps ? end : Eigen::Vector3d(previous.position + s * stepMotion);
            const Eigen::Vector3d* frameMotion = s == substeps ? &move : nullptr;
            orderByDepth(x, centre, tool.radius, stepMotion, frameMotion != nullptr);
            // Sweeps until one pushes nothing (deepest first, one or two do). A
            // sweep that has pushed nothing by the place of the last sweep's last
            // push would push nothing after it either: each candidate there was
            // evaluated after that push, or is farther out than anything has
            // moved since, and nothing has moved since. So it stops there.
            int lastPush = int(nearby_.size()) - 1;
            for (int sweep = 0; sweep < settings_.iterations; ++sweep) {
                int pushedAt = -1;
                for (int k = 0; k < int(nearby_.size()); ++k) {
                    if (pushTriangle(x, nearby_[std::size_t(k)], centre, tool.radius, stepMotion, frameMotion))
                        pushedAt = k;
                    else if (pushedAt < 0 && k >= lastPush)
                        break;
                }
                if (pushedAt < 0)
                    break;
                lastPush = pushedAt;
            }
        }
    }
    summarise();
    respond(x, h);
    previousX_ = x;
    havePrevious_ = true;
    return state_;
}

void ProbeContact::footprint(double margin, std::vector<int>& out) {
    out.clear();
    if (state_.vertices.empty())
        return;
    const double reach = std::sqrt(state_.touchedArea / M_PI) + margin;
    ++mark_;
    queue_.assign(state_.vertices.begin(), state_.vertices.end());
    for (int v : queue_)
        vertexMark_[std::size_t(v)] = mark_;
    for (std::size_t k = 0; k < queue_.size(); ++k) {
        const int v = queue_[k];
        out.push_back(v);
        for (int n = neighbourStart_[std::size_t(v)]; n < neighbourStart_[std::size_t(v) + 1]; ++n) {
            const int w = neighbours_[std::size_t(n)];
            if (vertexMark_[std::size_t(w)] == mark_ ||
                (skin_.positions[std::size_t(w)] - state_.contactPoint).norm() > reach)
                continue;
            vertexMark_[std::size_t(w)] = mark_;
            queue_.push_back(w);
        }
    }
    std::sort(out.begin(), out.end());
}

} // namespace sf
