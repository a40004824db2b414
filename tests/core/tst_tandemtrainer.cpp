// Tandem training: results bit-identical with 1 and 2 worker threads, a
// cancelled run resumed to the same result as one uninterrupted run, a
// trajectory trained twice adding no example the second time, the keep and
// skip rules, failed frames kept apart from the converged ones, and frames
// without contact stepped coarsely only.
#include "ShapeFixtures.h"
#include "TrainingFixtures.h"
#include "common/Error.h"
#include "mesh/Voxeliser.h"
#include "sim/fem/Supports.h"
#include "mesh/OutwardNormals.h"
#include "mesh/SurfaceRegion.h"
#include "train/ShardMerge.h"
#include "train/StampBaker.h"
#include "train/TandemSimulation.h"
#include "train/TandemTrainer.h"
#include "train/TrajectoryGenerator.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QtTest>

using namespace sf;

namespace {

// A 5 cm ball held at its bottom, 4 coarse cells across, the accurate grid
// twice as fine; three slow presses at points spread over its top, and a
// test press that must not be trained.
Project ballProject() {
    Project p = test::heldProject(test::icosphere(2, 0.05), 4);
    p.probe.radius = 0.015;
    GeneratorSettings g;
    g.toolRadius = 0.015;
    g.depthFraction = 0.08;
    g.frames = 24;
    g.frameSeconds = p.coarse->settings.timeStep;
    std::string why;
    p.trajectories = gridTrajectories(p.skin, UpAxis::PlusZ, *parseSurfaceRegion("up", why), 3, g);
    Trajectory held = p.trajectories.front();
    held.name = "held out";
    held.role = TrajectoryRole::Test;
    p.trajectories.push_back(held);
    return p;
}

std::vector<std::uint64_t> digestsOf(const Project& p) {
    std::vector<std::uint64_t> d;
    for (std::size_t i = 0; i < p.trajectories.size(); ++i)
        d.push_back(1000 + i); // stand-ins: io/TrainingDigest makes the real ones
    return d;
}

TrainingSet trained(const Project& p, int threads) {
    TrainingOptions options;
    options.threads = threads;
    return trainProject(p, options, 7, digestsOf(p), nullptr, false, {}, nullptr).set;
}

TrainingExample state(const Eigen::VectorXd& u, const Eigen::Vector3d& c) {
    TrainingExample e;
    e.u = u;
    e.contactPoint = c;
    return e;
}

} // namespace

class TestTandemTrainer : public QObject {
    Q_OBJECT
private slots:
    // The whole set, trained once on one thread: what the others are compared with.
    void initTestCase() {
        project_ = ballProject();
        whole_ = trained(project_, 1);
    }
    void examplesAreTheFrameByFrameSolves();
    void oneAndTwoThreadsGiveTheSameBits();
    void cancelledRunResumesToTheSameResult();
    void trajectoryTrainedTwiceAddsNothing();
    void stampsReproduceTheirExamplesNearTheContact();
    void stampSettingsRebakeWithoutTraining();
    void shardsMergeToTheWholeRun();
    void smallStatesAreLeftOut();
    void similarityRule();
    void failedFramesAreReportedAndKeptOut();
    void projectWithoutGridsIsRefused();

private:
    Project project_;
    TrainingSet whole_;
};

void TestTandemTrainer::oneAndTwoThreadsGiveTheSameBits() {
    const TrainingSet& one = whole_;
    const TrainingSet two = trained(project_, 2);
    QCOMPARE(one.trajectories.size(), std::size_t(3)); // the test press is not trained
    int examples = 0, small = 0;
    for (const TrajectoryTraining& t : one.trajectories) {
        QVERIFY(t.contactFrames > 0);
        // Every contact frame (solved every frame here) is skipped, solved or failed; only
        // the kept ones are solved.
        QCOMPARE(t.skippedMoving + t.skippedSmall + t.skippedSimilar + t.solvedFrames + int(t.failed.size()),
                 t.contactFrames);
        QCOMPARE(t.solvedFrames, int(t.examples.size()));
        QVERIFY(t.contactFrames < t.frames); // the approach is stepped coarsely only
        examples += int(t.examples.size());
        double largest = 0.0;
        for (const TrainingExample& e : t.examples)
            largest = std::max(largest, e.u.norm());
        small += t.skippedSmall;
        for (const TrainingExample& e : t.examples) {
            QVERIFY(e.u.norm() >= SimilarityRule{}.smallestShare * largest); // the small ones are left out
            QCOMPARE(e.u.size(), Eigen::Index(3 * project_.coarse->grid.nodeCount()));
            QVERIFY(e.kineticEnergy <= kKineticRatio.defaultValue * e.elasticEnergy);
            QVERIFY(std::is_sorted(e.detail.vertices.begin(), e.detail.vertices.end()));
        }
        qInfo("%s: %d frames, %d in contact, %zu examples, %d like an earlier one, %d moving, "
              "near share %.2f, detail %.2f of the motion",
              t.trajectory.c_str(), t.frames, t.contactFrames, t.examples.size(), t.skippedSimilar,
              t.skippedMoving, t.split.nearShare(), t.split.detailOverMotion());
    }
    QVERIFY(examples > 3);
    qInfo("%d frames left out as small", small);
    QVERIFY(one == two);
    // The stand-in digests are what each result records.
    QCOMPARE(one.setupDigest, std::uint64_t(7));
    QCOMPARE(one.trajectories[1].digest, std::uint64_t(1001));
}

void TestTandemTrainer::cancelledRunResumesToTheSameResult() {
    const TrainingSet& whole = whole_;
    TrainingOptions options;
    options.threads = 1;
    std::atomic<bool> cancel{false};
    // Cancel as soon as the first trajectory has finished, in the second's first frames.
    const TrainingRun partial = trainProject(project_, options, 7, digestsOf(project_), nullptr, false,
                                             [&](const TrainingProgress& p) {
                                                 if (p.job == 1 && p.frame == 3)
                                                     cancel = true;
                                             },
                                             &cancel);
    QCOMPARE(partial.set.trajectories.size(), std::size_t(1));
    QCOMPARE(partial.unfinished, 2);
    QCOMPARE(partial.set.trajectories[0], whole.trajectories[0]);
    const TrainingRun resumed =
        trainProject(project_, options, 7, digestsOf(project_), &partial.set, true, {}, nullptr);
    QCOMPARE(resumed.trained, 2);
    QCOMPARE(resumed.reused, (std::vector<bool>{true, false, false}));
    QVERIFY(resumed.set == whole);
    // Another set-up digest: nothing is kept (one trajectory's project, to keep it short).
    Project one = project_;
    one.trajectories.resize(1);
    const TrainingRun first = trainProject(one, options, 7, digestsOf(one), nullptr, false, {}, nullptr);
    const TrainingRun changed = trainProject(one, options, 8, digestsOf(one), &first.set, true, {}, nullptr);
    QCOMPARE(changed.trained, 1);
    QCOMPARE(changed.reused, std::vector<bool>{false});
    // Training again from scratch and cancelled: the trajectories it did not
    // finish keep the results they had (nothing valid is thrown away).
    cancel = false;
    const TrainingRun again = trainProject(project_, options, 7, digestsOf(project_), &whole, false,
                                           [&](const TrainingProgress& p) {
                                               if (p.job == 1 && p.frame == 3)
                                                   cancel = true;
                                           },
                                           &cancel);
    QCOMPARE(again.trained, 1);
    QCOMPARE(again.unfinished, 0);
    QCOMPARE(again.reused, (std::vector<bool>{false, true, true}));
    QVERIFY(again.set == whole);
}

void TestTandemTrainer::trajectoryTrainedTwiceAddsNothing() {
    Project twice = project_;
    twice.trajectories.resize(1);
    Trajectory again = twice.trajectories[0];
    again.name = "again";
    twice.trajectories.push_back(again);
    const TrainingSet set = trained(twice, 2);
    QCOMPARE(set.trajectories.size(), std::size_t(2));
    QVERIFY(!set.trajectories[0].examples.empty());
    SimilarityRule rule;
    rule.contactDistance = 0.1 * twice.probe.radius;
    const std::vector<ExampleRef> kept = selectExamples(set, rule);
    QCOMPARE(kept.size(), set.trajectories[0].examples.size());
    for (const ExampleRef& r : kept)
        QCOMPARE(r.trajectory, 0);
}

// Every example has its stamp, and a stamp sampled back at its own contact
// point reproduces its example's detail on the chart's vertices within R/2.
// The tolerance, from interpolation: the chart holds the detail linear over
// each projected triangle, so it is Lipschitz with the largest gradient L of
// those triangles, and a bilinear sample misses by at most L h / sqrt 2 (the
// farthest a point is from its cell's nodes; h the node spacing), plus the
// quantisation. A stamp placed wrongly (another example's, a frame turned)
// misses by the detail's whole size.
void TestTandemTrainer::stampsReproduceTheirExamplesNearTheContact() {
    const IndexedMesh& skin = project_.skin;
    const StampBaker baker(skin, {}, project_.probe.radius);
    int checked = 0;
    double worstShare = 0.0, worstOfLargest = 0.0;
    for (const TrajectoryTraining& t : whole_.trajectories) {
        QCOMPARE(t.stamps.size(), t.examples.size());
        for (std::size_t i = 0; i < t.examples.size(); ++i) {
            const TrainingExample& e = t.examples[i];
            const Stamp& stamp = t.stamps[i];
            QCOMPARE(stamp.radius, kStampRadii * project_.probe.radius);
            QVERIFY(stamp.samples >= 8 && stamp.samples <= 32);
            QCOMPARE(stamp, baker.bake(e)); // a bake of the stored example: the same bits
            std::vector<Eigen::Vector3d> d(skin.positions.size(), Eigen::Vector3d::Zero());
            for (std::size_t k = 0; k < e.detail.vertices.size(); ++k)
                d[std::size_t(e.detail.vertices[k])] = e.detail.values[k].cast<double>();
            const ChartFrame frame = chartFrame(e.contactPoint, e.contactNormal);
            const std::vector<bool> in = baker.chartVertices(frame, stamp.radius + stamp.spacing());
            // L: the largest gradient of the detail over the chart's projected triangles.
            double lipschitz = 0.0;
            for (const auto& tri : skin.triangles) {
                if (!in[std::size_t(tri[0])] || !in[std::size_t(tri[1])] || !in[std::size_t(tri[2])])
                    continue;
                Eigen::Matrix2d edges;
                Eigen::Matrix<double, 3, 2> change;
                for (int k = 0; k < 2; ++k) {
                    const auto a = std::size_t(tri[0]), b = std::size_t(tri[std::size_t(k + 1)]);
                    edges.col(k) = frame.toLocal(skin.positions[b] - skin.positions[a]).head<2>();
                    change.col(k) = frame.toLocal(d[b] - d[a]);
                }
                if (std::abs(edges.determinant()) > 1e-14)
                    lipschitz = std::max(lipschitz, (change * edges.inverse()).norm()); // Frobenius: at least the operator norm
            }
            const double bound = lipschitz * stamp.spacing() / std::sqrt(2.0) +
                                 std::sqrt(3.0) * 0.5 * (stamp.values.step + e.detail.values.step);
            const std::vector<Eigen::Vector3f> values = editedValues(stamp);
            double largest = 0.0, worst = 0.0;
            for (std::size_t j = 0; j < skin.positions.size(); ++j) {
                if (!in[j] || (skin.positions[j] - e.contactPoint).norm() > stamp.radius / 2)
                    continue;
                const Eigen::Vector3d p = frame.toLocal(skin.positions[j] - e.contactPoint);
                const Eigen::Vector3d back =
                    frame.toWorld(sampleChart(values, stamp.samples, stamp.radius, p.x(), p.y()).cast<double>());
                largest = std::max(largest, d[j].norm());
                worst = std::max(worst, (back - d[j]).norm());
                ++checked;
            }
            worstShare = std::max(worstShare, bound > 0.0 ? worst / bound : 0.0);
            if (largest > 0.0)
                worstOfLargest = std::max(worstOfLargest, worst / largest);
            QVERIFY2(worst <= bound * (1 + 1e-6),
                     qPrintable(QString("%1 frame %2: %3 over the bound %4").arg(t.trajectory.c_str())
                                    .arg(e.frame).arg(worst).arg(bound)));
        }
    }
    QVERIFY(checked > 20);
    qInfo("stamps sampled back at %d vertices within R/2: at most %.2f of the bound, %.3g of the largest detail",
          checked, worstShare, worstOfLargest);
}

// Other stamp settings re-bake the kept trajectories' stamps from their
// examples, without training them again, and keep the stamps' edits.
void TestTandemTrainer::stampSettingsRebakeWithoutTraining() {
    TrainingSet edited = whole_;
    edited.trajectories[0].stamps[0].edit.gain = 3.0;
    TrainingOptions options;
    options.threads = 1;
    options.stamps = {0.01, 10};
    const TrainingRun run = trainProject(project_, options, 7, digestsOf(project_), &edited, true, {}, nullptr);
    QCOMPARE(run.trained, 0);
    QCOMPARE(run.rebaked, 3);
    QCOMPARE(run.set.stampSettings, options.stamps);
    const TrajectoryTraining& t = run.set.trajectories[0];
    QCOMPARE(t.examples, whole_.trajectories[0].examples);
    QCOMPARE(t.stamps[0].samples, 10);
    QCOMPARE(t.stamps[0].radius, 0.01);
    QCOMPARE(t.stamps[0].edit.gain, 3.0);
    // The same settings again: nothing is baked.
    const TrainingRun same = trainProject(project_, options, 7, digestsOf(project_), &run.set, true, {}, nullptr);
    QCOMPARE(same.rebaked, 0);
    QVERIFY(same.set == run.set);
}

// Shards 0/3, 1/3 and 2/3 (one trajectory each) merge to the set one run
// makes; a missing, duplicated, foreign or unfinished part is refused.
void TestTandemTrainer::shardsMergeToTheWholeRun() {
    std::vector<TrainingPart> parts;
    for (int k = 0; k < 3; ++k) {
        TrainingOptions options;
        options.threads = 1;
        options.shard = {k, 3};
        const TrainingSet part = trainProject(project_, options, 7, digestsOf(project_), nullptr, false, {}, nullptr).set;
        QCOMPARE(part.shardIndex, k);
        QCOMPARE(part.shardCount, 3);
        QCOMPARE(part.trajectories.size(), std::size_t(1));
        parts.push_back({"part" + std::to_string(k), part});
    }
    // In any order of the parts.
    std::vector<TrainingPart> shuffled = {parts[2], parts[0], parts[1]};
    QVERIFY(mergeShards(project_, 7, digestsOf(project_), shuffled) == whole_);
    auto refused = [&](const std::vector<TrainingPart>& p, std::uint64_t setup, const char* reason) {
        try {
            mergeShards(project_, setup, digestsOf(project_), p);
        } catch (const InvalidParameter& e) {
            QVERIFY2(QString(e.what()).contains(reason), e.what());
            return;
        }
        QFAIL(reason);
    };
    refused({parts[0], parts[2]}, 7, "shard 1 of 3 is missing");
    refused({parts[0], parts[1], parts[1], parts[2]}, 7, "are both shard 1/3");
    refused(parts, 8, "another project or another set-up");
    refused({{"whole", whole_}}, 7, "not a part of a sharded");
    std::vector<TrainingPart> unfinished = parts;
    unfinished[1].set.trajectories.clear();
    refused(unfinished, 7, "no result for trajectory 'grid-02'");
    std::vector<TrainingPart> otherRun = parts;
    otherRun[2].set.every = 2;
    refused(otherRun, 7, "another run");
    std::vector<TrainingPart> extra = parts;
    extra[0].set.trajectories.push_back(parts[1].set.trajectories[0]);
    refused(extra, 7, "not its share");
}

// A slow press: its first frames in contact are far smaller than its
// deepest, and are left out; without the rule they are kept.
void TestTandemTrainer::smallStatesAreLeftOut() {
    Project slow = project_;
    slow.trajectories.resize(1);
    GeneratorSettings g;
    g.toolRadius = 0.015;
    g.depthFraction = 0.08;
    g.frames = 80;
    g.frameSeconds = slow.coarse->settings.timeStep;
    std::string why;
    slow.trajectories = gridTrajectories(slow.skin, UpAxis::PlusZ, *parseSurfaceRegion("up", why), 1, g);
    TrainingOptions options;
    options.threads = 1;
    const TrajectoryTraining with =
        trainProject(slow, options, 7, digestsOf(slow), nullptr, false, {}, nullptr).set.trajectories.at(0);
    options.similarity.smallestShare = 0.0;
    const TrajectoryTraining without =
        trainProject(slow, options, 7, digestsOf(slow), nullptr, false, {}, nullptr).set.trajectories.at(0);
    QVERIFY(with.skippedSmall > 0);
    QCOMPARE(without.skippedSmall, 0);
    QVERIFY(without.examples.size() > with.examples.size());
    double largest = 0.0;
    for (const TrainingExample& e : without.examples)
        largest = std::max(largest, e.u.norm());
    int small = 0;
    for (const TrainingExample& e : without.examples)
        small += e.u.norm() < 0.2 * largest;
    QVERIFY(small > 0);
    for (const TrainingExample& e : with.examples)
        QVERIFY(e.u.norm() >= 0.2 * largest * (1 - 1e-12));
}

void TestTandemTrainer::similarityRule() {
    SimilarityRule rule;
    rule.contactDistance = 1e-3;
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(30, -1.0, 2.0);
    const Eigen::Vector3d c(0, 0, 1);
    const TrainingExample a = state(u, c);
    // Sizes within a factor 2 (the default), either way.
    QVERIFY(similarStates(a, state(1.9 * u, c), rule));
    QVERIFY(similarStates(state(1.9 * u, c), a, rule));
    QVERIFY(similarStates(a, state(0.55 * u, c), rule));
    QVERIFY(!similarStates(a, state(2.1 * u, c), rule));
    QVERIFY(!similarStates(a, state(0.45 * u, c), rule));
    QVERIFY(!similarStates(a, state(u, c + Eigen::Vector3d(2e-3, 0, 0)), rule)); // elsewhere
    Eigen::VectorXd turned = u;
    turned[0] += 0.4 * u.norm(); // another direction (correlation 0.93), the same size
    turned *= u.norm() / turned.norm();
    QVERIFY(u.dot(turned) / (u.norm() * turned.norm()) < 0.95);
    QVERIFY(!similarStates(a, state(turned, c), rule));
    Eigen::VectorXd close = u;
    close[0] += 0.1 * u.norm(); // nearly the same direction (0.995)
    QVERIFY(similarStates(a, state(close, c), rule));
    SimilarityRule strict = rule; // the rule's own thresholds, not the defaults'
    strict.sizeRatio = 0.02;
    QVERIFY(similarStates(a, state(1.01 * u, c), strict));
    QVERIFY(!similarStates(a, state(1.05 * u, c), strict));
    QVERIFY(!similarStates(a, state(-u, c), rule)); // the opposite press
    QVERIFY(similarStates(state(0 * u, c), state(0 * u, c), rule));
    QVERIFY(!similarStates(a, state(0 * u, c), rule));
}

// The trainer solves only the frames it keeps, each from the last one solved,
// not frame by frame. The accurate model is quasi-static, so the result must
// be the equilibrium that solving every frame in turn reaches (the independent
// reference: TandemSimulation::advance along the whole trajectory), within the
// stored precision: half a quantisation step per component, the detail
// tolerance below which vertices are not stored, and the solver's own error
// (its tolerance is 1e-6 of the residual; 1e-3 of the largest detail allowed).
void TestTandemTrainer::examplesAreTheFrameByFrameSolves() {
    const TrainingOptions options;
    const double dropped = options.detailTolerance * project_.skin.bounds().diagonal();
    int compared = 0;
    for (const TrajectoryTraining& t : whole_.trajectories) {
        const auto it = std::find_if(project_.trajectories.begin(), project_.trajectories.end(),
                                     [&](const Trajectory& tr) { return tr.name == t.trajectory; });
        QVERIFY(it != project_.trajectories.end());
        AccurateSettings accurate = project_.accurate->settings;
        accurate.threads = 1;
        TandemSimulation reference(project_.coarse->grid, project_.coarse->settings, project_.accurate->grid, accurate,
                                   project_.skin, project_.probe.radius, project_.probe.contact,
                                   project_.accurate->constraint);
        std::size_t next = 0;
        for (int f = 0; f < it->frameCount() && next < t.examples.size(); ++f) {
            const TandemFrame& frame = reference.advance(it->poses[std::size_t(f)]);
            const TrainingExample& e = t.examples[next];
            if (e.frame != f)
                continue;
            ++next;
            QVERIFY(frame.accurate.converged);
            std::vector<Eigen::Vector3d> stored(project_.skin.positions.size(), Eigen::Vector3d::Zero());
            std::vector<bool> kept(stored.size(), false);
            for (std::size_t k = 0; k < e.detail.vertices.size(); ++k) {
                stored[std::size_t(e.detail.vertices[k])] = e.detail.values[k].cast<double>();
                kept[std::size_t(e.detail.vertices[k])] = true;
            }
            double largest = 0.0;
            for (const Eigen::Vector3d& d : frame.detail)
                largest = std::max(largest, d.norm());
            // Where it was stored, the same detail; where not, the reference's is below the tolerance.
            double storedError = 0.0, droppedLargest = 0.0;
            for (std::size_t j = 0; j < stored.size(); ++j) {
                if (kept[j])
                    storedError = std::max(storedError, (stored[j] - frame.detail[j]).norm());
                else
                    droppedLargest = std::max(droppedLargest, frame.detail[j].norm());
            }
            const double solver = 1e-3 * largest;
            const double bound = 0.5 * std::sqrt(3.0) * e.detail.values.step + solver;
            QVERIFY2(storedError <= bound, qPrintable(QString("%1 frame %2: %3 > %4 (largest %5)")
                                                          .arg(QString::fromStdString(t.trajectory))
                                                          .arg(f)
                                                          .arg(storedError)
                                                          .arg(bound)
                                                          .arg(largest)));
            QVERIFY2(droppedLargest <= dropped + solver, qPrintable(QString::number(droppedLargest)));
            // The coarse state stored is the frame's too.
            QVERIFY((e.u - (reference.coarse().model().positions() - reference.coarse().model().restPositions()))
                        .norm() <= 1e-12 * (1.0 + e.u.norm()));
            ++compared;
        }
        QCOMPARE(next, t.examples.size());
    }
    QVERIFY(compared >= 3);
}

void TestTandemTrainer::failedFramesAreReportedAndKeptOut() {
    Project hard = project_;
    hard.trajectories.resize(1);
    hard.accurate->settings.newtonMaxIterations = 1; // most frames cannot converge in one
    hard.accurate->settings.loadHalvings = 0;
    const TrainingSet set = trained(hard, 1);
    const TrajectoryTraining& t = set.trajectories.at(0);
    QVERIFY(!t.failed.empty());
    // Each contact frame accounted for, up to where the trajectory was given up:
    // after kAbandonAfterFailures failed solves in a row.
    const int accounted = t.skippedMoving + t.skippedSmall + t.skippedSimilar + t.solvedFrames + int(t.failed.size());
    if (t.abandonedAt < 0) {
        QCOMPARE(accounted, t.contactFrames);
    } else {
        QVERIFY(accounted < t.contactFrames);
        QCOMPARE(t.failed.back().frame, t.abandonedAt);
        QVERIFY(int(t.failed.size()) >= kAbandonAfterFailures);
    }
    for (const FailedFrame& f : t.failed) {
        QVERIFY(f.relativeResidual > 0.0);
        for (const TrainingExample& e : t.examples)
            QVERIFY(e.frame != f.frame);
    }
}

void TestTandemTrainer::projectWithoutGridsIsRefused() {
    Project bare = project_;
    bare.accurate.reset();
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, TandemTrainer(bare, TrainingOptions{}));
    TrainingOptions zero;
    zero.every = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, TandemTrainer(project_, zero));
}

QTEST_GUILESS_MAIN(TestTandemTrainer)
#include "tst_tandemtrainer.moc"
