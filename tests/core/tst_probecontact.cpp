// The sphere probe against the skin's triangles: no penetration after a
// resolve, a tool smaller than the triangles still touches, supports never
// move, the reaction points out of the object, friction sticks below mu times
// the normal correction and slides above it (adding mu times the normal
// correction), a slide over the coarse model carries the skin as Cattaneo and
// Mindlin say and a frictionless one does not, the contact point, normal and
// touched area on a face and over an edge against hand computations, the
// footprint, the spatial index against brute force; and the probe
// simulation's quiet frames (asleep, tool away) change no result.
#include "AllocationCounter.h"
#include "BoxGrid.h"
#include "ContactFixtures.h"
#include "ShapeFixtures.h"
#include "sim/contact/ProbeContact.h"
#include "sim/contact/ProbeSimulation.h"
#include "sim/contact/SkinTriangleIndex.h"
#include "mesh/TriangleGeometry.h"
#include "mesh/Voxeliser.h"
#include "sim/fem/Supports.h"
#include "train/PressPoint.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <random>
#include <set>

using namespace sf;

Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace {

// A slab of 6 x 6 x 1 unit cells, its bottom nodes fixed, unit masses; the
// skin is the slab's surface, 12 x 12 quads a face.
struct Slab {
    HexGrid grid = test::boxGrid(6, 6, 1, 1.0);
    IndexedMesh skin = test::boxSkin({6, 6, 1}, 12);
    Embedding embedding = embedPoints(skin.positions, grid);
    std::vector<char> fixed;
    std::vector<double> mass;

    Slab() {
        for (const auto& n : grid.nodes) {
            fixed.push_back(n.z() == 0.0);
            mass.push_back(1.0);
        }
    }
    Eigen::VectorXd positions() const { return test::flatten(grid.nodes); }
    ProbeContact contact(double friction) const {
        ContactSettings s;
        s.friction = friction;
        s.iterations = 8;
        return ProbeContact(skin, embedding, grid.elements, mass, fixed, s);
    }
    std::vector<Eigen::Vector3d> skinAt(const Eigen::VectorXd& x) const {
        return test::deformedSkin(embedding, x);
    }
    int vertexNear(const Eigen::Vector3d& p) const {
        int best = 0;
        for (int j = 0; j < int(skin.positions.size()); ++j)
            if ((skin.positions[j] - p).norm() < (skin.positions[best] - p).norm())
                best = j;
        return best;
    }
};

SphereTool sphereAt(const Eigen::Vector3d& centre, double radius) {
    SphereTool t;
    t.radius = radius;
    t.pose.position = centre;
    return t;
}

// A 0.2 x 0.1 x 0.1 m block, its bottom fixed, 8 coarse cells along x.
struct Block {
    IndexedMesh skin;
    HexGrid grid;
    CoarseSettings settings;
    explicit Block(int quads = 8) : skin(test::boxSkin({0.2, 0.1, 0.1}, quads)) {
        HexGridOptions options;
        options.cellsAlongLongestAxis = 8;
        grid = buildHexGrid(skin, options).grid;
        settings.fixedNodes = fixedNodes(grid.nodes, {halfSpaceSupport({0, 0, 0.001}, {0, 0, 1})}, 1e-9);
        settings.timeStep = 0.005;
        settings.material.youngsModulus = 3e4;
    }
};

ToolPose at(const Eigen::Vector3d& p) {
    ToolPose pose;
    pose.position = p;
    return pose;
}

// A closed cube skin (8 vertices, 12 outward triangles) just inside `size`.
IndexedMesh cubeSkin(const Eigen::Vector3d& size) {
    IndexedMesh skin;
    const double inset = 1e-3 * size.minCoeff();
    for (int k = 0; k < 8; ++k)
        skin.positions.emplace_back(k & 1 ? size.x() - inset : inset,
                                    k & 2 ? size.y() - inset : inset,
                                    k & 4 ? size.z() - inset : inset);
    skin.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return skin;
}

// The area of the disc of `radius` beyond a chord at distance `e` from its
// centre, and that segment's centroid's distance from the centre:
// (2/3) (r^2 - e^2)^(3/2) / area.
struct Segment {
    double area, centroid;
};
Segment circularSegment(double radius, double e) {
    const double halfChord = std::sqrt(radius * radius - e * e);
    const double area = radius * radius * std::acos(e / radius) - e * halfChord;
    return {area, 2.0 / 3.0 * halfChord * halfChord * halfChord / area};
}

// The mean x motion from `before` to `after` of the skin under the touched
// triangles, weighted by their reference areas (a third to each corner).
double touchedMeanX(const IndexedMesh& skin, const std::vector<int>& triangles,
                    const std::vector<Eigen::Vector3d>& before,
                    const std::vector<Eigen::Vector3d>& after) {
    double moment = 0.0, area = 0.0;
    for (int t : triangles) {
        const auto& tri = skin.triangles[std::size_t(t)];
        const double a = 0.5 * (skin.positions[tri[1]] - skin.positions[tri[0]])
                                   .cross(skin.positions[tri[2]] - skin.positions[tri[0]])
                                   .norm();
        for (int v : tri)
            moment += a / 3.0 * (after[std::size_t(v)] - before[std::size_t(v)]).x();
        area += a;
    }
    return area > 0.0 ? moment / area : 0.0;
}

} // namespace

class TestProbeContact : public QObject {
    Q_OBJECT

private slots:
    void noContactFarAway();
    void pressLeavesNoPenetration();
    void fixedNodesNeverMove();
    void contactPointNormalAndAreaOnAFace();
    void contactPointNormalAndAreaOverAnEdge();
    void toolSmallerThanTheTriangles();
    void generatedPressOnACoarseMesh();
    void slowPressForceRises();
    void heldPressForceIsWhatTheSupportsHold();
    void heldPressForceTurnsWithTheBody();
    void contactAllocatesNothingOnceGrown();
    void fastToolDoesNotEndInside();
    void contactPointOnTheReferenceSkin_data();
    void contactPointOnTheReferenceSkin();
    void footprintFollowsTheSkin();
    void indexFindsEveryTriangleNearTheTool();
    void discAreaByHand_data();
    void discAreaByHand();
    void frictionSticksBelowTheCone();
    void frictionSlidesAboveTheCone();
    void slideCarriesTheSkinByFriction();
    void quietFramesChangeNothing();
};

void TestProbeContact::noContactFarAway() {
    Slab slab;
    ProbeContact contact = slab.contact(0.5);
    Eigen::VectorXd x = slab.positions();
    const Eigen::VectorXd before = x;
    const SphereTool tool = sphereAt({3, 3, 5}, 0.5);
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    QVERIFY(!s.inContact());
    QCOMPARE(x, before);
    QCOMPARE(s.toolForce, Eigen::Vector3d::Zero());
}

void TestProbeContact::pressLeavesNoPenetration() {
    Slab slab;
    ProbeContact contact = slab.contact(0.0);
    Eigen::VectorXd x = slab.positions();
    // 0.3 deep over a cell centre: grid and skin are symmetric through it, so the
    // frictionless push has no net sideways part.
    const SphereTool tool = sphereAt({3.5, 2.5, 1.0 + 1.0 - 0.3}, 1.0);
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    QVERIFY(s.inContact());
    QVERIFY2(std::abs(s.maxPenetration - 0.3) < 1e-12, qPrintable(QString::number(s.maxPenetration)));
    const double gap = test::distanceToSkin(slab.skinAt(x), slab.skin.triangles, tool.pose.position);
    QVERIFY2(gap > tool.radius - 1e-3, qPrintable(QString::number(gap)));
    QVERIFY(s.toolForce.z() > 0); // the object pushes the tool back out
    QVERIFY2(std::abs(s.toolForce.z()) > 10 * s.toolForce.head<2>().norm(),
             qPrintable(QString("%1 %2 %3").arg(s.toolForce.x()).arg(s.toolForce.y()).arg(s.toolForce.z())));
}

void TestProbeContact::fixedNodesNeverMove() {
    Slab slab;
    ProbeContact contact = slab.contact(0.5);
    Eigen::VectorXd x = slab.positions();
    const Eigen::VectorXd before = x;
    const SphereTool tool = sphereAt({3, 3, 1.2}, 0.8); // reaches through the slab
    contact.resolve(x, tool, tool.pose, 0.01);
    for (std::size_t i = 0; i < slab.grid.nodes.size(); ++i)
        if (slab.fixed[i])
            QCOMPARE(Eigen::Vector3d(x.segment<3>(3 * i)), Eigen::Vector3d(before.segment<3>(3 * i)));
    QVERIFY(x != before);
}

// A sphere of radius 1 with its centre 0.6 above the top face cuts it in a
// disc of radius 0.8: the touched area is pi 0.64, its centre the point under
// the tool, the normal +z, whatever the tessellation under it.
void TestProbeContact::contactPointNormalAndAreaOnAFace() {
    Slab slab;
    ProbeContact contact = slab.contact(0.0);
    Eigen::VectorXd x = slab.positions();
    const SphereTool tool = sphereAt({2.37, 3.61, 1.6}, 1.0);
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    QVERIFY(s.triangles.size() > 10); // the disc covers many triangles: the weighting matters
    QVERIFY2(std::abs(s.touchedArea - M_PI * 0.64) < 1e-9, qPrintable(QString::number(s.touchedArea)));
    QVERIFY2((s.contactPoint - Eigen::Vector3d(2.37, 3.61, 1.0)).norm() < 1e-9,
             qPrintable(QString("%1 %2 %3").arg(s.contactPoint.x()).arg(s.contactPoint.y()).arg(s.contactPoint.z())));
    QVERIFY((s.normal - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
    QVERIFY(s.contactTriangle >= 0);
    // The contact set: the vertices of the touched triangles, on the top face.
    for (int v : s.vertices)
        QCOMPARE(slab.skin.positions[std::size_t(v)].z(), 1.0);
}

// The sphere over the slab's back edge (top z = 1, back face y = 6), radius 1,
// its centre d = 0.6 above the top and e = 0.3 in front of the back face. The
// top is cut in the disc of radius sqrt(1 - d^2) less the segment beyond y = 6,
// the back face in the segment below z = 1 of the disc of radius sqrt(1 - e^2);
// both chords are the edge's piece inside the sphere, of half-length
// sqrt(1 - d^2 - e^2). The contact point is the two pieces' area-weighted
// centroid (inside the slab, nearer the top) projected onto the top, the
// normal the area-weighted (0, A_back, A_top).
void TestProbeContact::contactPointNormalAndAreaOverAnEdge() {
    Slab slab;
    ProbeContact contact = slab.contact(0.0);
    Eigen::VectorXd x = slab.positions();
    const double d = 0.6, e = 0.3;
    const Eigen::Vector3d centre(2.37, 6.0 - e, 1.0 + d);
    const ContactState& s = contact.resolve(x, sphereAt(centre, 1.0), at(centre), 0.01);
    const double topRadius = std::sqrt(1.0 - d * d), backRadius = std::sqrt(1.0 - e * e);
    const Segment cutOff = circularSegment(topRadius, e); // the top's part beyond y = 6
    const Segment back = circularSegment(backRadius, d);  // the back's part below z = 1
    const double topArea = M_PI * topRadius * topRadius - cutOff.area;
    const double area = topArea + back.area;
    const double y =
        (topArea * centre.y() - cutOff.area * cutOff.centroid + back.area * 6.0) / area;
    const double z = (topArea * 1.0 + back.area * (centre.z() - back.centroid)) / area;
    QVERIFY(1.0 - z < 6.0 - y); // nearer the top than the back: it projects onto the top
    const Eigen::Vector3d point(centre.x(), y, 1.0);
    const Eigen::Vector3d normal = Eigen::Vector3d(0.0, back.area, topArea).normalized();
    QVERIFY(s.triangles.size() > 10);
    QVERIFY2(std::abs(s.touchedArea - area) < 1e-9,
             qPrintable(QStringLiteral("%1 vs %2").arg(s.touchedArea).arg(area)));
    QVERIFY2((s.contactPoint - point).norm() < 1e-9,
             qPrintable(QStringLiteral("(%1 %2 %3) vs (%4 %5 %6)")
                            .arg(s.contactPoint.x())
                            .arg(s.contactPoint.y())
                            .arg(s.contactPoint.z())
                            .arg(point.x())
                            .arg(point.y())
                            .arg(point.z())));
    QVERIFY2(
        (s.normal - normal).norm() < 1e-9,
        qPrintable(
            QStringLiteral("(%1 %2 %3)").arg(s.normal.x()).arg(s.normal.y()).arg(s.normal.z())));
    // Both faces are in the contact set, and nothing else.
    bool onTop = false, onBack = false;
    for (int v : s.vertices) {
        const Eigen::Vector3d& p = slab.skin.positions[std::size_t(v)];
        onTop = onTop || (p.z() == 1.0 && p.y() < 6.0);
        onBack = onBack || (p.y() == 6.0 && p.z() < 1.0);
        QVERIFY(p.z() == 1.0 || p.y() == 6.0);
    }
    QVERIFY(onTop && onBack);
}

// The case: a box face of two triangles and a sphere of 0.3 times the
// mean edge length pressed onto its middle, no vertex under the tool. It
// touches, the face goes in by the press depth, the object pushes back.
void TestProbeContact::toolSmallerThanTheTriangles() {
    const HexGrid grid = test::boxGrid(2, 2, 2, 0.5);
    const IndexedMesh skin = test::boxSkin({1, 1, 1}, 1);
    QCOMPARE(int(skin.triangles.size()), 12);
    const Embedding embedding = embedPoints(skin.positions, grid);
    std::vector<char> fixed;
    for (const auto& n : grid.nodes)
        fixed.push_back(n.z() == 0.0);
    ContactSettings settings;
    settings.friction = 0.0;
    settings.iterations = 8;
    ProbeContact contact(skin, embedding, grid.elements, std::vector<double>(grid.nodes.size(), 1.0),
                         fixed, settings);
    const double radius = 0.3 * test::meanEdgeLength(skin), depth = 0.05;
    const SphereTool tool = sphereAt({0.47, 0.55, 1.0 + radius - depth}, radius);
    Eigen::VectorXd x = test::flatten(grid.nodes);
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    QVERIFY(s.inContact());
    QVERIFY(s.toolForce.z() > 0);
    // Where the top face now is under the tool's axis.
    const auto deformed = test::deformedSkin(embedding, x);
    double top = -1;
    const Eigen::Vector2d axis = tool.pose.position.head<2>();
    for (const auto& t : skin.triangles) {
        if (skin.positions[t[0]].z() != 1.0 || skin.positions[t[1]].z() != 1.0 || skin.positions[t[2]].z() != 1.0)
            continue;
        // The axis through the deformed triangle: barycentric weights in the xy plane.
        Eigen::Matrix2d m;
        m << (deformed[t[1]] - deformed[t[0]]).head<2>(), (deformed[t[2]] - deformed[t[0]]).head<2>();
        const Eigen::Vector2d vw = m.inverse() * (axis - deformed[t[0]].head<2>());
        if (vw.minCoeff() >= 0 && vw.sum() <= 1)
            top = ((1 - vw.sum()) * deformed[t[0]] + vw[0] * deformed[t[1]] + vw[1] * deformed[t[2]]).z();
    }
    QVERIFY2(std::abs((1.0 - top) - depth) < 0.05 * depth, qPrintable(QString::number(1.0 - top)));
}

// A generated press with a tool smaller than the skin's triangles on a coarsely
// tessellated sphere (320 triangles): in every frame of the hold the tool
// touches, its centre stays outside the deformed skin, and it feels a force.
void TestProbeContact::generatedPressOnACoarseMesh() {
    const IndexedMesh skin = test::icosphere(2, 0.05);
    QCOMPARE(int(skin.triangles.size()), 320);
    HexGridOptions options;
    options.cellsAlongLongestAxis = 6;
    const HexGrid grid = buildHexGrid(skin, options).grid;
    CoarseSettings settings;
    settings.fixedNodes = fixedNodes(grid.nodes, {halfSpaceSupport({0, 0, -0.03}, {0, 0, 1})}, 1e-9);
    settings.timeStep = 0.01;
    settings.material.youngsModulus = 3e4;
    const double radius = 0.5 * test::meanEdgeLength(skin);
    ProbeSimulation sim(grid, settings, skin, radius);
    const int frames = 120;
    const Trajectory press = generatedTrajectory(skin, UpAxis::PlusZ, GeneratedMove::Press, 0.2, radius, frames);
    const int holdBegin = frames * 4 / 10, holdEnd = holdBegin + frames / 10;
    std::vector<Eigen::Vector3d> deformed;
    for (int f = 0; f < press.frameCount(); ++f) {
        const ProbeFrame frame = sim.advance(press.poses[std::size_t(f)]);
        if (f < holdBegin || f >= holdEnd)
            continue;
        sim.skinPositions(deformed);
        QVERIFY2(frame.contactVertices > 0, qPrintable(QString("frame %1").arg(f)));
        QVERIFY2(!test::insideSkin(deformed, skin.triangles, press.poses[std::size_t(f)].position),
                 qPrintable(QString("frame %1").arg(f)));
        QVERIFY2(frame.toolForce.norm() > 0.0, qPrintable(QString("frame %1").arg(f)));
    }
}

// Pressed slowly (1 cm/s) into the supported block, the tool's force rises
// with depth: no drop between two frames larger than 2% of the peak.
void TestProbeContact::slowPressForceRises() {
    const Block block;
    ProbeSimulation sim(block.grid, block.settings, block.skin, 0.02);
    const double speed = 0.01, h = block.settings.timeStep;
    double peak = 0.0, previous = 0.0, worstDrop = 0.0;
    int contactFrames = 0;
    for (int f = 0; f * h * speed < 0.02; ++f) { // 2 cm deep
        const double z = 0.1 + 0.02 - f * h * speed;
        const ProbeFrame frame = sim.advance(at({0.1, 0.05, z}));
        const double force = frame.toolForce.z();
        if (frame.contactVertices > 0)
            ++contactFrames;
        peak = std::max(peak, force);
        worstDrop = std::max(worstDrop, previous - force);
        previous = force;
    }
    QVERIFY(contactFrames > 300);
    QVERIFY(peak > 0.0);
    QVERIFY2(worstDrop <= 0.02 * peak, qPrintable(QString("drop %1 of peak %2").arg(worstDrop).arg(peak)));
}

namespace {

// A 5 cm ball (E 30 kPa, nu 0.45) on 6 coarse cells, held on its bottom slab,
// pressed 2 mm at its top by a 2 cm tool and held for 3 s: all of it turned by
// `q` (every node, the held ones too, so that at rest it is the ball at rest,
// turned). What the held press leaves: the tool force, the supports'
// reaction (minus the fixed nodes' elastic forces) and the state's motion.
struct HeldBallPress {
    static constexpr double kToolRadius = 0.02, kDepth = 0.002;
    Eigen::Vector3d toolForce, supports;
    int contactVertices = 0;
    double kineticEnergy = 0.0;

    explicit HeldBallPress(const Eigen::Matrix3d& q = Eigen::Matrix3d::Identity()) {
        const IndexedMesh skin = test::icosphere(3, 0.05);
        HexGridOptions options;
        options.cellsAlongLongestAxis = 6;
        const HexGrid grid = buildHexGrid(skin, options).grid;
        CoarseSettings settings;
        settings.fixedNodes = heldNodes(grid, {bottomSupport()}, grid, UpAxis::PlusZ);
        settings.sleepSpeed = 0.0; // rest is measured, not assumed
        ProbeSimulation sim(grid, settings, skin, kToolRadius);
        Eigen::VectorXd x(3 * grid.nodeCount());
        for (int n = 0; n < grid.nodeCount(); ++n)
            x.segment<3>(3 * n) = q * grid.nodes[std::size_t(n)];
        sim.setPositions(x);
        const Eigen::Vector3d touching(0, 0, 0.05 + kToolRadius);
        const int in = 40, hold = int(3.0 / settings.timeStep);
        ProbeFrame frame;
        for (int f = 1; f <= in + hold; ++f)
            frame = sim.advance(
                at(q * (touching - Eigen::Vector3d(0, 0, kDepth * std::min(1.0, double(f) / in)))));
        toolForce = frame.toolForce;
        contactVertices = frame.contactVertices;
        kineticEnergy = sim.model().kineticEnergy();
        supports.setZero();
        for (int node : settings.fixedNodes)
            supports -= sim.model().elasticForces().segment<3>(3 * node);
    }
};

} // namespace

// The held ball press (HeldBallPress). At rest, the elastic forces of the free
// nodes balance the contact and those of the fixed nodes the supports, so the
// tool force must equal the supports' reaction (an independent figure: the
// model's own forces at its rest state, not the contact's account of its
// pushes): within 2%. And Hertz: two spheres, one rigid, F = 4/3 E* sqrt(R)
// d^1.5 with E* = E / (1 - nu^2), 1/R = 1/0.05 + 1/0.02: 0.54 N. A ball on a
// bonded slab, meshed by 6 coarse cells, is not Hertz's half-spaces, so the
// band is a factor of 2 either way: it catches a force of the wrong scale (the
// mass-weighted correction's m dx / h^2 reported 0.023 N here).
void TestProbeContact::heldPressForceIsWhatTheSupportsHold() {
    const CoarseSettings defaults;
    QCOMPARE(defaults.material.youngsModulus, 3e4);
    QCOMPARE(defaults.material.poissonRatio, 0.45);
    const HeldBallPress held;
    QVERIFY(held.contactVertices > 0);
    QVERIFY2(held.kineticEnergy < 1e-12, qPrintable(QString::number(held.kineticEnergy)));
    const double nu = 0.45, E = 3e4, R = 1.0 / (1.0 / 0.05 + 1.0 / HeldBallPress::kToolRadius);
    const double hertz =
        4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(R) * std::pow(HeldBallPress::kDepth, 1.5);
    qInfo("tool force %.4f N, supports %.4f N, Hertz %.4f N", held.toolForce.z(), held.supports.z(),
          hertz);
    QVERIFY2((held.toolForce - held.supports).norm() < 0.02 * held.supports.norm(),
             qPrintable(QString("%1 vs %2").arg(held.toolForce.z()).arg(held.supports.z())));
    QVERIFY(held.toolForce.z() > 0.5 * hertz && held.toolForce.z() < 2.0 * hertz);
}

// The same press on the ball turned a quarter turn about x: the body's answer
// works in the contact's rotated frame, so the tool force is the upright one
// turned (within 2%) and still what the supports hold. A rotation applied the
// wrong way round (R^T for R) fails the second (checked by hand).
void TestProbeContact::heldPressForceTurnsWithTheBody() {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const HeldBallPress upright, turned(turn);
    const Eigen::Vector3d expected = turn * upright.toolForce;
    qInfo("upright %.4f %.4f %.4f N, turned %.4f %.4f %.4f N (upright turned %.4f %.4f %.4f)",
          upright.toolForce.x(), upright.toolForce.y(), upright.toolForce.z(),
          turned.toolForce.x(), turned.toolForce.y(), turned.toolForce.z(), expected.x(),
          expected.y(), expected.z());
    QVERIFY(upright.toolForce.z() > 0.1);
    QVERIFY2((turned.toolForce - expected).norm() < 0.02 * upright.toolForce.norm(),
             qPrintable(QString::number((turned.toolForce - expected).norm() /
                                        upright.toolForce.norm())));
    QVERIFY((turned.toolForce - turned.supports).norm() < 0.02 * turned.supports.norm());
}

// A press, its hold and a slide, twice: the second time every buffer of the
// contact (candidates, probes, touches, the kept query) has grown to what the
// first needed, and the frames allocate nothing, the frames that query the
// index again and those that keep its candidates alike.
void TestProbeContact::contactAllocatesNothingOnceGrown() {
    const Block block;
    ProbeSimulation sim(block.grid, block.settings, block.skin, 0.02);
    const auto press = [&] {
        int contactFrames = 0;
        for (int f = 0; f < 120; ++f) {
            const double down = std::min(f, 60) * 1e-4, along = std::max(f - 60, 0) * 2e-4;
            contactFrames += sim.advance(at({0.1 + along, 0.05, 0.1 + 0.02 - down})).contactVertices > 0;
        }
        return contactFrames;
    };
    QVERIFY(press() > 60);
    sim.reset();
    test::startCountingAllocations();
    const int contactFrames = press();
    QCOMPARE(test::stopCountingAllocations(), 0L);
    QVERIFY(contactFrames > 60);
}

// 10 m/s straight down into the block, 5 cm a frame, to 3 cm inside its top:
// the skin goes ahead of the tool, whose centre is never inside the skin. The
// skin leaves the frame of the impact at the tool's speed, so when the tool
// stops it runs on for a frame and comes back: out of contact for at most one
// frame of the hold, and in contact from then on.
void TestProbeContact::fastToolDoesNotEndInside() {
    const Block block;
    ProbeSimulation sim(block.grid, block.settings, block.skin, 0.01);
    std::vector<ToolPose> poses;
    for (double z = 0.17; z > 0.07 + 1e-9; z -= 0.05)
        poses.push_back(at({0.1, 0.05, z}));
    const std::size_t impact = poses.size(); // the first frame at 3 cm inside
    for (int hold = 0; hold < 20; ++hold)
        poses.push_back(at({0.1, 0.05, 0.07}));
    QVERIFY((poses[1].position - poses[0].position).norm() / block.settings.timeStep >= 10.0);
    std::vector<Eigen::Vector3d> deformed;
    for (std::size_t f = 0; f < poses.size(); ++f) {
        const ProbeFrame frame = sim.advance(poses[f]);
        QVERIFY(frame.finite);
        sim.skinPositions(deformed);
        QVERIFY2(!test::insideSkin(deformed, block.skin.triangles, poses[f].position),
                 qPrintable(QString("frame %1").arg(f)));
        if (f == impact || f > impact + 1)
            QVERIFY2(frame.contactVertices > 0, qPrintable(QString("frame %1").arg(f)));
    }
}

void TestProbeContact::contactPointOnTheReferenceSkin_data() {
    QTest::addColumn<QString>("shape");
    QTest::addColumn<Eigen::Vector3d>("point"); // on the skin
    QTest::addColumn<Eigen::Vector3d>("inward");
    QTest::newRow("convex: sphere") << "sphere" << Eigen::Vector3d(0, 0, 1) << Eigen::Vector3d(0, 0, -1);
    QTest::newRow("concave: inside corner of an L")
        << "L" << Eigen::Vector3d(1.0, 1.0, 1.0) << Eigen::Vector3d(-1, -1, -1).normalized();
    QTest::newRow("edge of a slab") << "slab" << Eigen::Vector3d(2.0, 2.0, 1.0)
                                    << Eigen::Vector3d(0, -1, -1).normalized();
}

// Along a straight press on convex, concave and edge regions: c lies on the
// reference skin and stays within one triangle of the tool's axis.
void TestProbeContact::contactPointOnTheReferenceSkin() {
    QFETCH(QString, shape);
    QFETCH(Eigen::Vector3d, point);
    QFETCH(Eigen::Vector3d, inward);
    const IndexedMesh skin = test::namedShape(shape.toStdString());
    HexGridOptions options;
    options.cellsAlongLongestAxis = 6;
    const HexGrid grid = buildHexGrid(skin, options).grid;
    CoarseSettings settings;
    const BoundingBox box = skin.bounds();
    settings.fixedNodes = fixedNodes(grid.nodes, {halfSpaceSupport(box.min + 0.01 * (box.max - box.min), {0, 0, 1})}, 1e-9);
    settings.timeStep = 0.01;
    const double diagonal = box.diagonal();
    const double radius = 0.08 * diagonal;
    ProbeSimulation sim(grid, settings, skin, radius);
    double longestEdge = 0.0;
    for (const auto& t : skin.triangles)
        for (int k = 0; k < 3; ++k)
            longestEdge = std::max(longestEdge, (skin.positions[t[k]] - skin.positions[t[(k + 1) % 3]]).norm());
    PressMove move;
    move.surfacePoint = point;
    move.inwardNormal = inward;
    move.toolRadius = radius;
    move.depth = 0.05 * diagonal;
    move.framesIn = 40;
    move.framesHold = 10;
    move.framesOut = 10;
    const Trajectory press = pressTrajectory(move);
    int contactFrames = 0;
    for (const ToolPose& pose : press.poses) {
        const ProbeFrame frame = sim.advance(pose);
        if (frame.contactVertices == 0)
            continue;
        ++contactFrames;
        const double offSkin = test::distanceToSkin(skin.positions, skin.triangles, frame.contactPoint);
        QVERIFY2(offSkin < 1e-9 * diagonal, qPrintable(QString::number(offSkin)));
        const Eigen::Vector3d fromAxis = frame.contactPoint - point;
        const double offAxis = (fromAxis - fromAxis.dot(inward) * inward).norm();
        QVERIFY2(offAxis <= longestEdge, qPrintable(QString("%1 > %2").arg(offAxis).arg(longestEdge)));
    }
    QVERIFY(contactFrames >= 20);
}

// The footprint holds the contact set, grows with the margin, and follows the
// skin: the slab's bottom face, within the reach in a straight line but not
// over the skin, is never in it.
void TestProbeContact::footprintFollowsTheSkin() {
    Slab slab;
    ProbeContact contact = slab.contact(0.0);
    Eigen::VectorXd x = slab.positions();
    const SphereTool tool = sphereAt({3.0, 3.0, 1.6}, 1.0); // touched disc of radius 0.8
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    std::vector<int> narrow, wide;
    contact.footprint(0.0, narrow);
    contact.footprint(1.5, wide); // reach 2.3 > the slab's thickness
    QVERIFY(std::includes(narrow.begin(), narrow.end(), s.vertices.begin(), s.vertices.end()));
    QVERIFY(std::includes(wide.begin(), wide.end(), narrow.begin(), narrow.end()));
    QVERIFY(wide.size() > narrow.size());
    for (int v : wide) {
        const Eigen::Vector3d& p = slab.skin.positions[std::size_t(v)];
        QVERIFY(p.z() == 1.0);
        QVERIFY((p - s.contactPoint).norm() <= 2.3 + 1e-12 || std::binary_search(s.vertices.begin(), s.vertices.end(), v));
    }
    // Every top-face vertex within the reach is in it.
    for (int v = 0; v < int(slab.skin.positions.size()); ++v)
        if (slab.skin.positions[std::size_t(v)].z() == 1.0 && (slab.skin.positions[std::size_t(v)] - s.contactPoint).norm() < 2.3)
            QVERIFY(std::binary_search(wide.begin(), wide.end(), v));
}

// Against brute force on a bent, twisted and shaken grid: every triangle that
// comes within the radius is found; a small sphere finds few of the rest.
void TestProbeContact::indexFindsEveryTriangleNearTheTool() {
    const IndexedMesh skin = test::icosphere(3, 1.0);
    HexGridOptions options;
    options.cellsAlongLongestAxis = 5;
    const HexGrid grid = buildHexGrid(skin, options).grid;
    const Embedding embedding = embedPoints(skin.positions, grid);
    SkinTriangleIndex index(skin, embedding, grid.elements);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Eigen::VectorXd x(3 * grid.nodeCount());
    for (int i = 0; i < grid.nodeCount(); ++i) {
        const Eigen::Vector3d p = grid.nodes[std::size_t(i)];
        const Eigen::Vector3d bent(p.x(), p.y() + 0.3 * p.x() * p.x(), p.z() * (1.0 + 0.2 * p.y()));
        x.segment<3>(3 * i) = turn * bent + 0.05 * Eigen::Vector3d(unit(random), unit(random), unit(random));
    }
    const auto deformed = test::deformedSkin(embedding, x);
    std::vector<int> found;
    std::size_t smallTotal = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Vector3d centre = 1.3 * Eigen::Vector3d(unit(random), unit(random), unit(random));
        const double radius = trial % 2 ? 0.05 : 0.3 * (1.0 + unit(random));
        found.clear();
        index.query(x, centre, radius, found);
        const std::set<int> got(found.begin(), found.end());
        QCOMPARE(got.size(), found.size()); // each triangle once
        for (int t = 0; t < int(skin.triangles.size()); ++t) {
            const auto& tri = skin.triangles[std::size_t(t)];
            const double d = (closestPointOnTriangle(centre, deformed[tri[0]], deformed[tri[1]], deformed[tri[2]]).point - centre).norm();
            if (d < radius)
                QVERIFY2(got.count(t), qPrintable(QString("trial %1 triangle %2").arg(trial).arg(t)));
        }
        if (radius == 0.05)
            smallTotal += found.size();
    }
    QVERIFY2(smallTotal < 100 * skin.triangles.size() / 10, qPrintable(QString::number(smallTotal))); // < 10% on average
}

void TestProbeContact::discAreaByHand_data() {
    QTest::addColumn<Eigen::Vector3d>("centre");
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("area");
    QTest::addColumn<Eigen::Vector3d>("centroid");
    // The right triangle (0,0,0), (10,0,0), (0,10,0). A half disc's centroid is
    // 4 r / (3 pi) from its diameter.
    const double half = 4.0 / (3.0 * M_PI);
    QTest::newRow("disc inside") << Eigen::Vector3d(2, 2, 0) << 1.0 << M_PI << Eigen::Vector3d(2, 2, 0);
    QTest::newRow("centre on an edge") << Eigen::Vector3d(5, 0, 0) << 1.0 << M_PI / 2
                                       << Eigen::Vector3d(5, half, 0);
    QTest::newRow("centre on the right angle") << Eigen::Vector3d(0, 0, 0) << 1.0 << M_PI / 4
                                               << Eigen::Vector3d(half, half, 0);
    QTest::newRow("triangle inside the disc") << Eigen::Vector3d(3, 3, 0) << 20.0 << 50.0
                                              << Eigen::Vector3d(10.0 / 3, 10.0 / 3, 0);
    QTest::newRow("disc outside") << Eigen::Vector3d(-3, -3, 0) << 1.0 << 0.0 << Eigen::Vector3d(-3, -3, 0);
    // Centre 0.5 inside the edge y = 0: the circular segment cut off by y = 0,
    // r^2 acos(d/r) - d sqrt(r^2 - d^2), removed from pi r^2; the segment's
    // centroid is 2/3 (r^2 - d^2)^(3/2) / its area below the centre.
    const double segment = std::acos(0.5) - 0.5 * std::sqrt(0.75);
    const double below = 2.0 / 3.0 * std::pow(0.75, 1.5) / segment;
    QTest::newRow("segment cut off") << Eigen::Vector3d(5, 0.5, 0) << 1.0 << M_PI - segment
                                     << Eigen::Vector3d(5, 0.5 + segment * below / (M_PI - segment), 0);
    QTest::newRow("centre above the plane") << Eigen::Vector3d(2, 2, 7) << 1.0 << M_PI << Eigen::Vector3d(2, 2, 0);
}

void TestProbeContact::discAreaByHand() {
    QFETCH(Eigen::Vector3d, centre);
    QFETCH(double, radius);
    QFETCH(double, area);
    QFETCH(Eigen::Vector3d, centroid);
    const Eigen::Vector3d a(0, 0, 0), b(10, 0, 0), c(0, 10, 0);
    // Either winding: the same cut, and weights that give the centroid back.
    for (const bool reversed : {false, true}) {
        const DiscCut cut = reversed ? triangleDiscCut(a, c, b, centre, radius) : triangleDiscCut(a, b, c, centre, radius);
        QVERIFY2(std::abs(cut.area - area) < 1e-12 * (1 + area), qPrintable(QString("%1 vs %2").arg(cut.area).arg(area)));
        QVERIFY2((cut.centroid - centroid).norm() < 1e-12 * 10, qPrintable(QString("%1 %2").arg(cut.centroid.x()).arg(cut.centroid.y())));
        const Eigen::Vector3d& w = cut.weights;
        const Eigen::Vector3d fromWeights = reversed ? Eigen::Vector3d(w[0] * a + w[1] * c + w[2] * b)
                                                     : Eigen::Vector3d(w[0] * a + w[1] * b + w[2] * c);
        QVERIFY2((fromWeights - centroid).norm() < 1e-12 * 10, qPrintable(QString("%1 %2").arg(fromWeights.x()).arg(fromWeights.y())));
        QVERIFY(std::abs(w.sum() - 1.0) < 1e-12);
    }
}

void TestProbeContact::frictionSticksBelowTheCone() {
    // Pressed in, then the tool moves sideways a little: with a high mu the skin
    // under it is carried along; with mu = 0 it is not.
    auto carried = [](double mu) {
        Slab slab;
        ProbeContact contact = slab.contact(mu);
        Eigen::VectorXd x = slab.positions();
        SphereTool tool = sphereAt({3.0, 3.0, 1.7}, 1.0);
        contact.resolve(x, tool, tool.pose, 0.01);
        const ToolPose previous = tool.pose;
        const auto start = slab.skinAt(x);
        tool.pose.position.x() += 0.02;
        const std::vector<int> touched = contact.resolve(x, tool, previous, 0.01).vertices;
        // The skin in contact, on average (a single vertex may move more or
        // less than the point the tool holds: corrections spread over nodes).
        const auto end = slab.skinAt(x);
        double moved = 0.0;
        for (int j : touched)
            moved += (end[std::size_t(j)] - start[std::size_t(j)]).x() / double(touched.size());
        return moved;
    };
    // Carried at least half the tool's 0.02 and never past it; more with more
    // friction (the cone mu times this frame's small normal push grows with mu).
    const double sticking = carried(2.0), frictionless = carried(0.0);
    const double some = carried(0.5), most = carried(10.0);
    QVERIFY2(sticking > 0.5 * 0.02 && most <= 0.02 * (1 + 1e-9),
             qPrintable(QString("%1 %2").arg(sticking).arg(most)));
    QVERIFY2(most >= sticking && sticking >= some && some > frictionless,
             qPrintable(QString("%1 %2 %3 %4").arg(most).arg(sticking).arg(some).arg(frictionless)));
    QVERIFY2(std::abs(frictionless) < 0.5 * sticking, qPrintable(QString::number(frictionless)));
}

// A big sideways move in one frame (0.3 while going 0.05 deeper, far outside
// the cone of mu = 0.1): the skin slips. Coulomb's slide moves a pushed point
// along the tool's motion by mu times its push, so friction adds mu times the
// normal correction to how far the skin under the tool goes with the tool:
// the same move with mu = 0 carries it too (the sphere's front pushes it
// forwards), by that much less.
void TestProbeContact::frictionSlidesAboveTheCone() {
    auto slide = [](double friction) {
        Slab slab;
        ProbeContact contact = slab.contact(friction);
        Eigen::VectorXd x = slab.positions();
        SphereTool tool = sphereAt({3.0, 3.0, 1.9}, 1.0);
        contact.resolve(x, tool, tool.pose, 0.01);
        const int j = slab.vertexNear({3, 3, 1});
        const Eigen::Vector3d start = slab.skinAt(x)[std::size_t(j)];
        const ToolPose previous = tool.pose;
        tool.pose.position.x() += 0.3;
        tool.pose.position.z() -= 0.05; // deeper, so there is a normal correction this frame
        contact.resolve(x, tool, previous, 0.01);
        return Eigen::Vector3d(slab.skinAt(x)[std::size_t(j)] - start);
    };
    const double mu = 0.1;
    const Eigen::Vector3d slipping = slide(mu), frictionless = slide(0.0);
    const double pushed = -slipping.z(), byFriction = slipping.x() - frictionless.x();
    QVERIFY2(pushed > 0.05, qPrintable(QString::number(pushed)));
    QVERIFY2(std::abs(byFriction - mu * pushed) < 0.1 * mu * pushed,
             qPrintable(QStringLiteral("%1 vs mu %2 x %3").arg(byFriction).arg(mu).arg(pushed)));
}

// The coarse model pressed 4 mm deep by a sphere of radius 20 mm, then slid
// 30 mm sideways: how far the touched skin goes with the tool (the mean x
// motion since the slide began, over the touched triangles by area). By
// Cattaneo and Mindlin (Johnson, Contact Mechanics, 7.2), a rigid sphere
// pressed delta into an elastic half-space and moved sideways sticks at the
// contact's centre and slips at its rim, until it has moved
// delta* = mu delta (2 - nu) / (2 (1 - nu)); then the whole contact slides,
// under the traction mu p, which holds the contact's centre delta* and its
// area's mean 3/4 delta* ahead of where it would be frictionless. So:
// - after a travel s the stick zone's radius is sqrt(1 - s / delta*) of the
//   contact's: within delta*/4 three quarters of the contact area still
//   sticks, and at mu = 0.5 the touched skin goes at least half as far as the
//   tool;
// - sliding (the last two of three cells of travel, whole cells so that the
//   cells' pattern under the tool averages out), it stays between 0.3 delta*
//   (a layer two radii thick on a fixed base, in 10 mm hexahedra, is stiffer
//   than the half-space) and delta*;
// - at mu = 0 it moves with neither (by a fifth of the travel, a twentieth
//   of delta*, at most).
void TestProbeContact::slideCarriesTheSkinByFriction() {
    const double depth = 0.004, radius = 0.02, travel = 0.03, nu = 0.3;
    const IndexedMesh skin = test::boxSkin({0.12, 0.08, 0.04}, 32);
    HexGridOptions options;
    options.cellsAlongLongestAxis = 12;
    const HexGrid grid = buildHexGrid(skin, options).grid;
    QCOMPARE(grid.cellSize, 0.01);
    CoarseSettings settings;
    settings.fixedNodes =
        fixedNodes(grid.nodes, {halfSpaceSupport({0, 0, 0.001}, {0, 0, 1})}, 1e-9);
    settings.timeStep = 0.005;
    settings.material.poissonRatio = nu;
    const double mu = 0.5, slipAfter = mu * depth * (2 - nu) / (2 * (1 - nu));
    // While sticking, the least carry over the travel and the largest carry
    // (m); the mean carry while sliding (m); the frames of each.
    struct Carried {
        double stickingRatio = 1e9, stickingMost = 0.0, sliding = 0.0;
        int stickingFrames = 0, slidingFrames = 0;
    };
    auto slide = [&](double friction) {
        ContactSettings contact;
        contact.friction = friction;
        ProbeSimulation sim(grid, settings, skin, radius, contact);
        const Eigen::Vector3d top(0.04, 0.04, 0.04 + radius); // touching, over a cell boundary
        const int pressFrames = 60, settleFrames = 20, slideFrames = 300;
        for (int f = 1; f <= pressFrames + settleFrames; ++f)
            sim.advance(at(top - std::min(f, pressFrames) * depth / pressFrames *
                                     Eigen::Vector3d::UnitZ()));
        const Eigen::Vector3d pressed = top - depth * Eigen::Vector3d::UnitZ();
        std::vector<Eigen::Vector3d> start, now;
        sim.skinPositions(start);
        Carried carried;
        for (int f = 1; f <= slideFrames; ++f) {
            const double moved = travel * f / slideFrames;
            sim.advance(at(pressed + moved * Eigen::Vector3d::UnitX()));
            sim.skinPositions(now);
            const double mean = touchedMeanX(skin, sim.contact().triangles, start, now);
            if (moved <= slipAfter / 4) {
                carried.stickingRatio = std::min(carried.stickingRatio, mean / moved);
                carried.stickingMost = std::max(carried.stickingMost, std::abs(mean));
                ++carried.stickingFrames;
            } else if (moved > grid.cellSize) {
                carried.sliding += mean;
                ++carried.slidingFrames;
            }
        }
        carried.sliding /= std::max(carried.slidingFrames, 1);
        qInfo("mu %g: sticking, carried at least %.3f of the travel and at most %.3g m; sliding, "
              "%.3f delta*",
              friction, carried.stickingRatio, carried.stickingMost, carried.sliding / slipAfter);
        return carried;
    };
    const Carried rough = slide(mu), smooth = slide(0.0);
    QVERIFY(rough.stickingFrames >= 5 && rough.slidingFrames >= 100);
    QVERIFY2(rough.stickingRatio >= 0.5, qPrintable(QString::number(rough.stickingRatio)));
    QVERIFY2(rough.sliding >= 0.3 * slipAfter && rough.sliding <= slipAfter,
             qPrintable(QString::number(rough.sliding / slipAfter)));
    // Frictionless, less than a fifth of the travel by the end of the sticking phase.
    QVERIFY2(smooth.stickingMost <= 0.2 * slipAfter / 4,
             qPrintable(QString::number(smooth.stickingMost)));
    QVERIFY2(std::abs(smooth.sliding) <= 0.05 * slipAfter,
             qPrintable(QString::number(smooth.sliding / slipAfter)));
}

// Asleep with the tool away, a frame reuses the last one's results: the same
// frames, positions and velocities, bit for bit, as computing every frame, over
// rest, a press (it wakes the model), settling and a second press.
void TestProbeContact::quietFramesChangeNothing() {
    const HexGrid grid = test::boxGrid(4, 2, 2, 0.01);
    CoarseSettings settings;
    settings.fixedNodes = test::nodesAt(grid, 2, 0.0);
    const IndexedMesh skin = cubeSkin({0.04, 0.02, 0.02});
    ProbeSimulation reusing(grid, settings, skin, 0.01);
    ProbeSimulation computing(grid, settings, skin, 0.01);
    computing.setReuseQuietFrames(false);
    ToolPose away, press;
    away.position = {0.02, 0.01, 0.5};
    press.position = {0.039, 0.019, 0.027}; // the top corner vertex, 3 mm deep
    int reused = 0, contactFrames = 0;
    for (int frame = 0; frame < 1200; ++frame) {
        const bool pressing = (frame >= 100 && frame < 120) || (frame >= 1100 && frame < 1110);
        const ProbeFrame a = reusing.advance(pressing ? press : away);
        const ProbeFrame b = computing.advance(pressing ? press : away);
        QVERIFY(!b.reused);
        reused += a.reused;
        contactFrames += a.contactVertices > 0;
        QCOMPARE(a.step.asleep, b.step.asleep);
        QCOMPARE(a.contactVertices, b.contactVertices);
        QCOMPARE(a.contactPoint, b.contactPoint);
        QCOMPARE(a.toolForce, b.toolForce);
        QCOMPARE(a.maxDisplacement, b.maxDisplacement);
        QCOMPARE(a.finite, b.finite);
        QCOMPARE(reusing.model().positions(), computing.model().positions());
        QCOMPARE(reusing.model().velocities(), computing.model().velocities());
    }
    QVERIFY(contactFrames >= 20);
    QVERIFY(reused > 500); // asleep before the first press and after settling
}

QTEST_GUILESS_MAIN(TestProbeContact)
#include "tst_probecontact.moc"
