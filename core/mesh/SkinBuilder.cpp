#include "mesh/SkinBuilder.h"

#include "common/Error.h"
#include "mesh/SurfaceMesh.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LongestEdgeT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf {
namespace {

IndexedMesh withoutUnusedVertices(const IndexedMesh& mesh) {
    std::vector<int> newIndex(mesh.positions.size(), -1);
    IndexedMesh out;
    out.triangles = mesh.triangles;
    for (auto& t : out.triangles)
        for (int& v : t) {
            int& n = newIndex[std::size_t(v)];
            if (n < 0) {
                n = int(out.positions.size());
                out.positions.push_back(mesh.positions[std::size_t(v)]);
            }
            v = n;
        }
    return out;
}

IndexedMesh toIndexedMesh(const SurfaceMesh& mesh) {
    IndexedMesh out;
    out.positions.reserve(mesh.n_vertices());
    for (auto v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        out.positions.emplace_back(p[0], p[1], p[2]);
    }
    out.triangles.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
        std::array<int, 3> t{};
        int i = 0;
        for (auto v : mesh.fv_range(f))
            t[std::size_t(i++)] = v.idx();
        out.triangles.push_back(t);
    }
    return out;
}

// The source as OpenMesh holds it, or why it cannot be built on: OpenMesh's
// subdividers and decimater assume a manifold mesh (and assert it).
std::optional<SkinProblem> sourceProblem(const IndexedMesh& source, SurfaceMesh& built) {
    if (source.empty())
        return SkinProblem{SkinField::Source, "has no triangles"};
    try {
        // OpenMesh would print its own complaint ("complex edge") to stderr.
        struct Quiet {
            Quiet() { omerr().disable(); }
            ~Quiet() { omerr().enable(); }
        } quiet;
        built = buildSurfaceMesh(withoutUnusedVertices(source));
    } catch (const Error&) {
        return SkinProblem{SkinField::Source, "is not manifold (OpenMesh refuses a triangle)"};
    }
    for (auto v : built.vertices())
        if (!built.is_manifold(v))
            return SkinProblem{SkinField::Source,
                               "is not manifold at vertex " + std::to_string(v.idx())};
    return std::nullopt;
}

std::size_t boundaryVertexCount(const SurfaceMesh& mesh) {
    return std::size_t(std::count_if(mesh.vertices_begin(), mesh.vertices_end(),
                                     [&](auto v) { return mesh.is_boundary(v); }));
}

std::size_t boundaryEdgeCount(const SurfaceMesh& mesh) {
    return std::size_t(std::count_if(mesh.edges_begin(), mesh.edges_end(),
                                     [&](auto e) { return mesh.is_boundary(e); }));
}

std::string faceCount(std::size_t faces) {
    return std::to_string(faces) + " faces";
}

std::optional<SkinProblem> settingProblem(const SurfaceMesh& mesh, const IndexedMesh& source,
                                          const SkinRecipe& recipe) {
    switch (recipe.method) {
    case SkinMethod::Imported:
        return std::nullopt;
    case SkinMethod::Sqrt3:
        if (const std::size_t b = boundaryEdgeCount(mesh); b > 0)
            return SkinProblem{SkinField::Method,
                               "sqrt(3) subdivision needs a closed mesh, and this one has " +
                                   std::to_string(b) + " boundary edges (use Loop)"};
        [[fallthrough]];
    case SkinMethod::Loop:
        if (!kSkinLevels.accepts(recipe.levels))
            return SkinProblem{SkinField::Levels, std::to_string(recipe.levels) +
                                                      " is out of range: must be in [1, 8]"};
        break;
    case SkinMethod::EdgeLength:
        if (!kSkinEdgeLength.accepts(recipe.edgeLength)) {
            char text[96];
            std::snprintf(text, sizeof text, "%g is not a positive length (m)", recipe.edgeLength);
            return SkinProblem{SkinField::EdgeLength, text};
        }
        break;
    case SkinMethod::Decimate: {
        const std::size_t n = recipe.targetVertices, have = mesh.n_vertices();
        if (n > have)
            return SkinProblem{SkinField::TargetVertices,
                               std::to_string(n) + " is above the source's " +
                                   std::to_string(have) + " vertices (decimation only removes)"};
        const std::size_t kept = std::max<std::size_t>(4, boundaryVertexCount(mesh));
        if (n < kept)
            return SkinProblem{SkinField::TargetVertices,
                               std::to_string(n) + " is below " + std::to_string(kept) +
                                   " (the boundary's vertices are kept, and a closed mesh "
                                   "needs 4)"};
        return std::nullopt;
    }
    }
    if (const std::size_t faces = estimatedFaces(source, recipe); faces > kMaxSkinFaces)
        return SkinProblem{recipe.method == SkinMethod::EdgeLength ? SkinField::EdgeLength
                                                                   : SkinField::Levels,
                           "would make about " + faceCount(faces) + ", above the budget of " +
                               faceCount(kMaxSkinFaces)};
    return std::nullopt;
}

// Reports the decimater's steps as progress, and aborts it when asked.
class DecimationObserver : public OpenMesh::Decimater::Observer {
public:
    DecimationObserver(std::size_t collapses, const SkinProgress& progress)
        : Observer(std::max<std::size_t>(1, collapses / 100)), collapses_(collapses),
          progress_(progress) {}
    void notify(std::size_t step) override {
        cancelled_ =
            progress_ && !progress_(double(step) / double(std::max<std::size_t>(1, collapses_)));
    }
    bool abort() const override { return cancelled_; }

private:
    std::size_t collapses_;
    const SkinProgress& progress_;
    bool cancelled_ = false;
};

// Halfedge collapses keep the surviving vertex where it is, so locking the
// boundary vertices (the decimater never removes a locked one) keeps the
// boundary exactly.
bool decimate(SurfaceMesh& mesh, std::size_t target, const SkinProgress& progress) {
    mesh.request_vertex_status();
    mesh.request_edge_status();
    mesh.request_face_status();
    for (auto v : mesh.vertices())
        if (mesh.is_boundary(v))
            mesh.status(v).set_locked(true);
    using Decimater = OpenMesh::Decimater::DecimaterT<SurfaceMesh>;
    Decimater decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<SurfaceMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<SurfaceMesh>::Handle noFlips;
    decimater.add(quadric);
    decimater.add(noFlips);
    decimater.module(quadric).unset_max_err();
    decimater.initialize();
    DecimationObserver observer(mesh.n_vertices() - target, progress);
    decimater.set_observer(&observer);
    decimater.decimate_to(target);
    if (observer.abort())
        return false;
    mesh.garbage_collection();
    return true;
}

std::size_t largestValence(const SurfaceMesh& mesh) {
    std::size_t largest = 0;
    for (auto v : mesh.vertices())
        largest = std::max<std::size_t>(largest, mesh.valence(v));
    return largest;
}

template <class Subdivider>
bool subdivide(SurfaceMesh& mesh, int levels, const SkinProgress& progress) {
    Subdivider subdivider;
    // Both schemes look their smoothing weights up by valence in a table of 50
    // by default, and read past it at a vertex of more neighbours (the pole of a
    // latitude-longitude sphere). Subdivision never raises a vertex's valence.
    subdivider.init_weights(largestValence(mesh) + 1);
    for (int level = 0; level < levels; ++level) {
        if (progress && !progress(double(level) / levels))
            return false;
        subdivider(mesh, 1);
    }
    return true;
}

bool splitLongEdges(SurfaceMesh& mesh, double edgeLength) {
    OpenMesh::Subdivider::Uniform::LongestEdgeT<SurfaceMesh, double> splitter;
    splitter.attach(mesh);
    splitter.set_max_edge_length(edgeLength);
    splitter(1);
    splitter.detach();
    return true;
}

} // namespace

const char* skinFieldName(SkinField field) {
    switch (field) {
    case SkinField::Source:
        return "source mesh";
    case SkinField::Method:
        return "method";
    case SkinField::Levels:
        return kSkinLevels.key;
    case SkinField::EdgeLength:
        return kSkinEdgeLength.key;
    case SkinField::TargetVertices:
        return kSkinTargetVertices.key;
    }
    return "";
}

std::size_t estimatedFaces(const IndexedMesh& source, const SkinRecipe& recipe) {
    const double faces = double(source.triangles.size());
    double estimate = faces;
    switch (recipe.method) {
    case SkinMethod::Loop:
        estimate = faces * std::pow(4.0, recipe.levels);
        break;
    case SkinMethod::Sqrt3:
        estimate = faces * std::pow(3.0, recipe.levels);
        break;
    case SkinMethod::EdgeLength:
        estimate = 0.0;
        for (const auto& t : source.triangles) {
            double longest = 0.0;
            for (int i = 0; i < 3; ++i)
                longest =
                    std::max(longest, (source.positions[std::size_t(t[std::size_t(i)])] -
                                       source.positions[std::size_t(t[std::size_t((i + 1) % 3)])])
                                          .norm());
            // Halving until short enough splits each edge into a power of two of
            // pieces; bisection leaves about twice the square of that in triangles.
            const double pieces =
                std::exp2(std::ceil(std::log2(std::max(1.0, longest / recipe.edgeLength))));
            estimate += 2.0 * pieces * pieces;
            if (estimate > 1e18)
                break;
        }
        break;
    case SkinMethod::Imported:
    case SkinMethod::Decimate:
        break;
    }
    return estimate > 1e18 ? std::size_t(1e18) : std::size_t(estimate);
}

std::optional<SkinProblem> skinProblem(const IndexedMesh& source, const SkinRecipe& recipe) {
    if (recipe.method == SkinMethod::Imported)
        return std::nullopt;
    SurfaceMesh mesh;
    if (auto problem = sourceProblem(source, mesh))
        return problem;
    return settingProblem(mesh, source, recipe);
}

std::optional<IndexedMesh> buildSkin(const IndexedMesh& source, const SkinRecipe& recipe,
                                     const SkinProgress& progress) {
    if (recipe.method == SkinMethod::Imported)
        return source;
    SurfaceMesh mesh;
    std::optional<SkinProblem> problem = sourceProblem(source, mesh);
    if (!problem)
        problem = settingProblem(mesh, source, recipe);
    if (problem)
        throw InvalidParameter(skinFieldName(problem->field), problem->reason);
    bool done = false;
    switch (recipe.method) {
    case SkinMethod::Loop:
        done = subdivide<OpenMesh::Subdivider::Uniform::LoopT<SurfaceMesh, double>>(
            mesh, recipe.levels, progress);
        break;
    case SkinMethod::Sqrt3:
        done = subdivide<OpenMesh::Subdivider::Uniform::Sqrt3T<SurfaceMesh, double>>(
            mesh, recipe.levels, progress);
        break;
    case SkinMethod::EdgeLength:
        done = splitLongEdges(mesh, recipe.edgeLength);
        break;
    case SkinMethod::Decimate:
        done = decimate(mesh, recipe.targetVertices, progress);
        break;
    case SkinMethod::Imported:
        break;
    }
    if (!done)
        return std::nullopt;
    return toIndexedMesh(mesh);
}

} // namespace sf
