#include "train/StampBaker.h"

#include "common/Error.h"
#include "mesh/OutwardNormals.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {
namespace {

constexpr int kMinSamples = 8, kMaxSamples = 32;
// The harmonic fill's pull towards zero, against a neighbour's weight of 1:
// enough to keep a hole without a covered neighbour at zero, too little to
// change a filled one measurably.
constexpr double kFillRegularisation = 1e-9;

// Fills the nodes without a value with the harmonic interpolation of the
// covered ones (mirror conditions at the chart's edges).
void fillHoles(std::vector<Eigen::Vector3d>& values, const std::vector<bool>& covered, int n) {
    std::vector<int> unknown(values.size(), -1);
    int holes = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
        if (!covered[k])
            unknown[k] = holes++;
    if (holes == 0)
        return;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(holes, 3);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int row = unknown[std::size_t(j * n + i)];
            if (row < 0)
                continue;
            double diagonal = kFillRegularisation;
            const int neighbours[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
            for (const auto& nb : neighbours) {
                if (nb[0] < 0 || nb[1] < 0 || nb[0] >= n || nb[1] >= n)
                    continue;
                const std::size_t k = std::size_t(nb[1] * n + nb[0]);
                diagonal += 1.0;
                if (unknown[k] >= 0)
                    entries.emplace_back(row, unknown[k], -1.0);
                else
                    rhs.row(row) += values[k].transpose();
            }
            entries.emplace_back(row, row, diagonal);
        }
    Eigen::SparseMatrix<double> laplacian(holes, holes);
    laplacian.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(laplacian);
    if (factor.info() != Eigen::Success)
        throw Error("the stamp's hole fill could not be factored");
    const Eigen::MatrixXd filled = factor.solve(rhs);
    for (std::size_t k = 0; k < values.size(); ++k)
        if (unknown[k] >= 0)
            values[k] = filled.row(unknown[k]).transpose();
}

} // namespace

void checkStampSettings(const StampSettings& settings) {
    kStampRadius.check(settings.radius);
    kStampSamples.check(settings.samples);
    if (settings.samples == 1)
        throw InvalidParameter(kStampSamples.key, "1 is too few: a chart needs at least 2 samples a side");
}

StampBaker::StampBaker(const IndexedMesh& skin, const StampSettings& settings, double toolRadius)
    : skin_(skin), normals_(outwardVertexNormals(skin)), settings_(settings),
      radius_(settings.radius > 0.0 ? settings.radius : kStampRadii * toolRadius) {
    checkStampSettings(settings);
    if (!(radius_ > 0.0))
        throw InvalidParameter(kStampRadius.key, "the stamp radius must be positive");
}

std::vector<bool> StampBaker::chartVertices(const ChartFrame& frame, double radius) const {
    std::vector<bool> in(skin_.positions.size(), false);
    for (std::size_t j = 0; j < in.size(); ++j) {
        const Eigen::Vector3d p = frame.toLocal(skin_.positions[j] - frame.origin);
        in[j] = normals_[j].dot(frame.normal) >= kChartNormalAgreement && std::abs(p.z()) <= radius &&
                std::abs(p.x()) <= radius && std::abs(p.y()) <= radius;
    }
    return in;
}

int StampBaker::samplesAt(const ChartFrame& frame) const {
    if (settings_.samples > 0)
        return settings_.samples;
    const std::vector<bool> in = chartVertices(frame, radius_);
    double length = 0.0;
    int edges = 0;
    for (const auto& t : skin_.triangles)
        for (int e = 0; e < 3; ++e) {
            const int a = t[std::size_t(e)], b = t[std::size_t((e + 1) % 3)];
            if (in[std::size_t(a)] || in[std::size_t(b)]) {
                length += (skin_.positions[std::size_t(a)] - skin_.positions[std::size_t(b)]).norm();
                ++edges;
            }
        }
    if (edges == 0)
        return kMinSamples;
    const double spacing = 0.25 * length / edges;
    return std::clamp(int(std::ceil(2.0 * radius_ / spacing)) + 1, kMinSamples, kMaxSamples);
}

Stamp StampBaker::bake(const TrainingExample& example) const {
    std::vector<Eigen::Vector3d> detail(skin_.positions.size(), Eigen::Vector3d::Zero());
    for (std::size_t k = 0; k < example.detail.vertices.size(); ++k)
        detail[std::size_t(example.detail.vertices[k])] = example.detail.values[k].cast<double>();
    return bake(example.contactPoint, example.contactNormal, detail);
}

Stamp StampBaker::bake(const Eigen::Vector3d& contactPoint, const Eigen::Vector3d& contactNormal,
                       const std::vector<Eigen::Vector3d>& detail) const {
    const ChartFrame frame = chartFrame(contactPoint, contactNormal);
    Stamp stamp;
    stamp.radius = radius_;
    stamp.samples = samplesAt(frame);
    const int n = stamp.samples;
    const double h = stamp.spacing();
    // Vertices a little beyond the square still belong, so that the triangles
    // across its edges cover the edge nodes.
    const std::vector<bool> in = chartVertices(frame, radius_ + h);
    std::vector<Eigen::Vector3d> local(skin_.positions.size());
    for (std::size_t j = 0; j < local.size(); ++j)
        if (in[j])
            local[j] = frame.toLocal(skin_.positions[j] - frame.origin);

    std::vector<Eigen::Vector3d> values(std::size_t(n * n), Eigen::Vector3d::Zero());
    std::vector<double> height(values.size(), std::numeric_limits<double>::infinity());
    std::vector<bool> covered(values.size(), false);
    for (const auto& t : skin_.triangles) {
        const auto a = std::size_t(t[0]), b = std::size_t(t[1]), c = std::size_t(t[2]);
        if (!in[a] || !in[b] || !in[c])
            continue;
        const Eigen::Vector2d pa = local[a].head<2>(), pb = local[b].head<2>(), pc = local[c].head<2>();
        const double area = (pb - pa).x() * (pc - pa).y() - (pb - pa).y() * (pc - pa).x();
        if (std::abs(area) < 1e-300)
            continue; // seen edge-on: its neighbours cover it
        const Eigen::Vector2d lo = pa.cwiseMin(pb).cwiseMin(pc), hi = pa.cwiseMax(pb).cwiseMax(pc);
        const int i0 = std::max(0, int(std::ceil((lo.x() + stamp.radius) / h)));
        const int i1 = std::min(n - 1, int(std::floor((hi.x() + stamp.radius) / h)));
        const int j0 = std::max(0, int(std::ceil((lo.y() + stamp.radius) / h)));
        const int j1 = std::min(n - 1, int(std::floor((hi.y() + stamp.radius) / h)));
        const double slack = -1e-12 * std::abs(area);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const Eigen::Vector2d p(-stamp.radius + i * h, -stamp.radius + j * h);
                const double wa = ((pb - p).x() * (pc - p).y() - (pb - p).y() * (pc - p).x()) / area;
                const double wb = ((pc - p).x() * (pa - p).y() - (pc - p).y() * (pa - p).x()) / area;
                const double wc = 1.0 - wa - wb;
                if (wa < slack || wb < slack || wc < slack)
                    continue;
                // Where the projection folds, the sheet nearest the chart's plane wins.
                const double z = std::abs(wa * local[a].z() + wb * local[b].z() + wc * local[c].z());
                const std::size_t k = std::size_t(j * n + i);
                if (z >= height[k])
                    continue;
                height[k] = z;
                covered[k] = true;
                values[k] = frame.toLocal(wa * detail[a] + wb * detail[b] + wc * detail[c]);
            }
    }
    if (std::find(covered.begin(), covered.end(), true) != covered.end())
        fillHoles(values, covered, n);
    stamp.values = quantise(values);
    return stamp;
}

} // namespace sf
