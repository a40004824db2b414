#include "sim/coarse/CorotationalHexes.h"

#include "common/Error.h"
#include "sim/coarse/PolarDecomposition.h"
#include "sim/solve/SimdKernels.h"

#include <Eigen/LU>
#include <string>

namespace sf {
namespace {

void checkYoungsModuli(const std::vector<double>& moduli, std::size_t elementCount) {
    if (moduli.size() != elementCount)
        throw InvalidParameter(kYoungsModulus.key, "one value per element needed: got " +
                                                       std::to_string(moduli.size()) + " for " +
                                                       std::to_string(elementCount) + " elements");
    for (std::size_t e = 0; e < moduli.size(); ++e) {
        if (!kYoungsModulus.accepts(moduli[e]))
            throw InvalidParameter(kYoungsModulus.key, "element " + std::to_string(e) + ": " +
                                                           std::to_string(moduli[e]) +
                                                           " is out of range: must be > 0 Pa");
    }
}

} // namespace

CorotationalHexes::CorotationalHexes(const HexGrid& grid, const ElasticMaterial& material,
                                     VolumeIntegration integration,
                                     const std::vector<double>& youngsModuli)
    : elements_(grid.elements), restNodes_(grid.nodes) {
    ElasticMaterial unit = material;
    unit.youngsModulus = 1.0;
    for (int e = 0; e < elementCount(); ++e) {
        HexNodes offsets;
        for (int a = 0; a < 8; ++a)
            offsets.col(a) = restNodes_[element(e)[a]] - restNodes_[element(e)[0]];
        shapes_.add(offsets, [&](const HexNodes& rest) {
            return Shape{rest, hexStiffness(rest, unit, integration),
                         hexShapeGradients(rest, Eigen::Vector3d::Zero())};
        });
    }
    nodeElements_ = NodeElements(elements_, int(restNodes_.size()));
    setYoungsModuli(youngsModuli.empty()
                        ? std::vector<double>(elements_.size(), material.youngsModulus)
                        : youngsModuli);
    resetRotations();
}

void CorotationalHexes::setYoungsModuli(const std::vector<double>& youngsModuli) {
    checkYoungsModuli(youngsModuli, elements_.size());
    youngsModuli_ = youngsModuli;
}

Eigen::VectorXd CorotationalHexes::lumpedMass(int nodeCount, double density) const {
    Eigen::VectorXd mass = Eigen::VectorXd::Zero(3 * nodeCount);
    for (int e = 0; e < elementCount(); ++e) {
        const Eigen::Matrix<double, 8, 1> m = hexLumpedMass(shapes_.ofElement(e).offsets, density);
        for (int a = 0; a < 8; ++a)
            mass.segment<3>(3 * element(e)[a]).array() += m[a];
    }
    return mass;
}

Eigen::SparseMatrix<double> CorotationalHexes::restStiffness(int nodeCount) const {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(elements_.size() * 576);
    for (int e = 0; e < elementCount(); ++e) {
        const HexStiffness& K = shapes_.ofElement(e).unitStiffness;
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        entries.emplace_back(3 * element(e)[a] + i, 3 * element(e)[b] + j,
                                             youngsModulus(e) * K(3 * a + i, 3 * b + j));
    }
    Eigen::SparseMatrix<double> K0(3 * nodeCount, 3 * nodeCount);
    K0.setFromTriplets(entries.begin(), entries.end());
    return K0;
}

void CorotationalHexes::resetRotations() {
    rotations_.assign(elements_.size(), Eigen::Matrix3d::Identity());
    quaternions_.assign(elements_.size(), Eigen::Quaterniond::Identity());
    nodeRotations_.assign(restNodes_.size(), Eigen::Matrix3d::Identity());
    nodeQuaternions_.assign(restNodes_.size(), Eigen::Quaterniond::Identity());
}

int CorotationalHexes::updateNodeRotations(bool fromScratch, const std::vector<bool>& skip) {
    int iterations = 0;
    for (std::size_t n = 0; n < restNodes_.size(); ++n) {
        if (skip[n])
            continue;
        Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
        for (int e : nodeElements_.of(int(n)))
            sum += rotations_[std::size_t(e)];
        Eigen::Quaterniond& q = nodeQuaternions_[n];
        if (!fromScratch && sum.determinant() > 0.0) {
            iterations += extractRotation(sum, q, 1, 1e-6);
        } else {
            q = Eigen::Quaterniond(polarRotationSvd(sum));
            ++iterations;
        }
        nodeRotations_[n] = q.toRotationMatrix();
    }
    return iterations;
}

int CorotationalHexes::updateRotations(const Eigen::VectorXd& x, bool fromScratch) {
    int iterations = 0;
    for (int e = 0; e < elementCount(); ++e) {
        const HexNodes xe = gatherCorners(x, elements_[e]);
        // F is translation invariant (the gradients sum to zero); subtracting corner
        // 0 keeps digits when the object is far from the origin.
        const Eigen::Matrix3d F =
            deformationGradient(xe.colwise() - xe.col(0), shapes_.ofElement(e).centreGradients);
        Eigen::Quaterniond& q = quaternions_[e];
        if (fromScratch || !(F.determinant() > 0.0)) {
            q = Eigen::Quaterniond(polarRotationSvd(F));
            ++iterations;
        } else {
            iterations += extractRotation(F, q);
        }
        rotations_[e] = q.toRotationMatrix();
    }
    return iterations;
}

namespace {

// y = K u as 24 column axpys, without the run-time dispatch of Eigen's general
// matrix-vector kernel, and AVX2 where the CPU has it (SimdKernels).
inline void stiffnessTimes(const HexStiffness& K, const HexVector& u, HexVector& y) {
    simd::stiffnessTimes24(K.data(), u.data(), y.data());
}

} // namespace

double CorotationalHexes::addElasticForces(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    double energy = 0.0;
    for (int e = 0; e < elementCount(); ++e) {
        const Shape& shape = shapes_.ofElement(e);
        const Eigen::Matrix3d& R = rotations_[e];
        const std::array<int, 8>& nodes = elements_[e];
        const Eigen::Vector3d x0 = x.segment<3>(3 * nodes[0]);
        HexVector u; // R^T (x - x_0) - (X - X_0)
        for (int a = 0; a < 8; ++a)
            u.segment<3>(3 * a).noalias() =
                R.transpose() * (x.segment<3>(3 * nodes[a]) - x0) - shape.offsets.col(a);
        HexVector Ku;
        stiffnessTimes(shape.unitStiffness, u, Ku);
        Ku *= youngsModulus(e);
        energy += 0.5 * u.dot(Ku);
        for (int a = 0; a < 8; ++a)
            f.segment<3>(3 * nodes[a]).noalias() -= R * Ku.segment<3>(3 * a);
    }
    return energy;
}

void CorotationalHexes::addWarpedStiffnessTimes(const Eigen::VectorXd& x, double scale,
                                                Eigen::VectorXd& y) const {
    for (int e = 0; e < elementCount(); ++e) {
        const Shape& shape = shapes_.ofElement(e);
        const std::array<int, 8>& nodes = elements_[e];
        const Eigen::Matrix3d Rt = rotations_[e].transpose();
        HexVector u;
        for (int a = 0; a < 8; ++a)
            u.segment<3>(3 * a).noalias() = Rt * x.segment<3>(3 * nodes[a]);
        HexVector Ku;
        stiffnessTimes(shape.unitStiffness, u, Ku);
        const Eigen::Matrix3d R = (scale * youngsModulus(e)) * rotations_[e];
        for (int a = 0; a < 8; ++a)
            y.segment<3>(3 * nodes[a]).noalias() += R * Ku.segment<3>(3 * a);
    }
}

} // namespace sf
