// The sphere probe against an embedded skin: no penetration after a resolve,
// supports never move, the reaction points out of the object, and friction
// sticks below mu times the normal correction and slides above it; and the
// probe simulation's quiet frames (asleep, tool away) change no result.
#include "BoxGrid.h"
#include "sim/contact/ProbeContact.h"
#include "sim/contact/ProbeSimulation.h"

#include <QtTest>

using namespace sf;

namespace {

// A slab of n x n x 1 unit cells, lower face fixed; the skin is the top face,
// sampled at the cell centres (each vertex embedded in its cell's top 4 nodes).
struct Slab {
    int n = 6;
    std::vector<Eigen::Vector3d> nodes;
    std::vector<char> fixed;
    std::vector<double> mass;
    std::vector<Eigen::Vector3d> skin, normals;
    ProbeContact::Embedding embedding;

    int node(int x, int y, int z) const { return (z * (n + 1) + y) * (n + 1) + x; }

    Slab() {
        for (int z = 0; z <= 1; ++z)
            for (int y = 0; y <= n; ++y)
                for (int x = 0; x <= n; ++x) {
                    nodes.emplace_back(x, y, z);
                    fixed.push_back(z == 0);
                    mass.push_back(1.0);
                }
        std::vector<Eigen::Triplet<double>> weights;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const int row = static_cast<int>(skin.size());
                skin.emplace_back(x + 0.5, y + 0.5, 1.0);
                normals.emplace_back(0, 0, 1);
                for (int dy = 0; dy <= 1; ++dy)
                    for (int dx = 0; dx <= 1; ++dx)
                        weights.emplace_back(row, node(x + dx, y + dy, 1), 0.25);
            }
        embedding.resize(static_cast<int>(skin.size()), static_cast<int>(nodes.size()));
        embedding.setFromTriplets(weights.begin(), weights.end());
    }
    Eigen::VectorXd positions() const {
        Eigen::VectorXd x(3 * nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i)
            x.segment<3>(3 * i) = nodes[i];
        return x;
    }
    ProbeContact contact(double friction) const {
        ContactSettings s;
        s.friction = friction;
        s.iterations = 8;
        return ProbeContact(embedding, skin, normals, mass, fixed, s);
    }
    Eigen::Vector3d skinAt(const Eigen::VectorXd& x, int j) const {
        Eigen::Vector3d s = Eigen::Vector3d::Zero();
        for (ProbeContact::Embedding::InnerIterator it(embedding, j); it; ++it)
            s += it.value() * x.segment<3>(3 * it.col());
        return s;
    }
};

SphereTool sphereAt(const Eigen::Vector3d& centre, double radius) {
    SphereTool t;
    t.radius = radius;
    t.pose.position = centre;
    return t;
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

} // namespace

class TestProbeContact : public QObject {
    Q_OBJECT

private slots:
    void noContactFarAway();
    void pressLeavesNoPenetration();
    void fixedNodesNeverMove();
    void contactPointAndNormal();
    void frictionSticksBelowTheCone();
    void frictionSlidesAboveTheCone();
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
    const SphereTool tool = sphereAt({3.5, 2.5, 1.0 + 1.0 - 0.3}, 1.0); // 0.3 deep at (3.5, 2.5)
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    QVERIFY(s.inContact());
    QVERIFY(std::abs(s.maxPenetration - 0.3) < 1e-12);
    for (int j = 0; j < static_cast<int>(slab.skin.size()); ++j)
        QVERIFY((slab.skinAt(x, j) - tool.pose.position).norm() > tool.radius - 1e-3);
    QVERIFY(s.toolForce.z() > 0); // the object pushes the tool back out
    QVERIFY(std::abs(s.toolForce.z()) > 10 * s.toolForce.head<2>().norm());
}

void TestProbeContact::fixedNodesNeverMove() {
    Slab slab;
    ProbeContact contact = slab.contact(0.5);
    Eigen::VectorXd x = slab.positions();
    const Eigen::VectorXd before = x;
    const SphereTool tool = sphereAt({3, 3, 1.2}, 0.8); // reaches through the slab
    contact.resolve(x, tool, tool.pose, 0.01);
    for (std::size_t i = 0; i < slab.nodes.size(); ++i)
        if (slab.fixed[i])
            QCOMPARE(Eigen::Vector3d(x.segment<3>(3 * i)),
                     Eigen::Vector3d(before.segment<3>(3 * i)));
    QVERIFY(x != before);
}

void TestProbeContact::contactPointAndNormal() {
    Slab slab;
    ProbeContact contact = slab.contact(0.0);
    Eigen::VectorXd x = slab.positions();
    const SphereTool tool = sphereAt({2.5, 3.5, 1.8}, 1.0);
    const ContactState& s = contact.resolve(x, tool, tool.pose, 0.01);
    QVERIFY(s.inContact());
    QCOMPARE(s.contactPoint, Eigen::Vector3d(2.5, 3.5, 1.0)); // the skin vertex under the tool
    QVERIFY((s.normal - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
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
        const Eigen::Vector3d start = slab.skinAt(x, 3 * slab.n + 3);
        tool.pose.position.x() += 0.02;
        contact.resolve(x, tool, previous, 0.01);
        return slab.skinAt(x, 3 * slab.n + 3).x() - start.x();
    };
    const double sticking = carried(2.0), frictionless = carried(0.0);
    QVERIFY2(sticking > 0.015, qPrintable(QString::number(sticking)));
    QVERIFY2(std::abs(frictionless) < 0.5 * sticking, qPrintable(QString::number(frictionless)));
}

void TestProbeContact::frictionSlidesAboveTheCone() {
    // A big sideways move with a small mu: the skin slips, carried at most by
    // about mu times the normal correction.
    Slab slab;
    const double mu = 0.1;
    ProbeContact contact = slab.contact(mu);
    Eigen::VectorXd x = slab.positions();
    SphereTool tool = sphereAt({3.0, 3.0, 1.9}, 1.0);
    contact.resolve(x, tool, tool.pose, 0.01);
    const int j = 3 * slab.n + 3;
    const Eigen::Vector3d start = slab.skinAt(x, j);
    const ToolPose previous = tool.pose;
    tool.pose.position.x() += 0.3;
    tool.pose.position.z() -= 0.05; // deeper, so there is a normal correction this frame
    contact.resolve(x, tool, previous, 0.01);
    const double moved = slab.skinAt(x, j).x() - start.x();
    QVERIFY2(moved < 0.3 * 0.5, qPrintable(QString::number(moved)));
}

QTEST_GUILESS_MAIN(TestProbeContact)
#include "tst_probecontact.moc"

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
