#include "train/ExampleSelection.h"

namespace sf {

bool similarStates(const TrainingExample& a, const TrainingExample& b, const SimilarityRule& rule) {
    if ((a.contactPoint - b.contactPoint).norm() > rule.contactDistance)
        return false;
    if (a.u.size() != b.u.size()) // of different grids: never alike
        return false;
    const double na = a.u.norm(), nb = b.u.norm();
    if (!(na > 0.0) || !(nb > 0.0))
        return !(na > 0.0) && !(nb > 0.0);
    if (std::max(na, nb) > (1.0 + rule.sizeRatio) * std::min(na, nb))
        return false;
    return a.u.dot(b.u) / (na * nb) >= rule.correlation;
}

std::vector<ExampleRef> selectExamples(const TrainingSet& set, const SimilarityRule& rule) {
    std::vector<ExampleRef> kept;
    for (int t = 0; t < int(set.trajectories.size()); ++t) {
        const std::size_t earlier = kept.size(); // those of earlier trajectories
        const auto& examples = set.trajectories[std::size_t(t)].examples;
        for (int e = 0; e < int(examples.size()); ++e) {
            bool seen = false;
            for (std::size_t k = 0; k < earlier && !seen; ++k) {
                const ExampleRef& r = kept[k];
                seen = similarStates(set.trajectories[std::size_t(r.trajectory)].examples[std::size_t(r.example)],
                                     examples[std::size_t(e)], rule);
            }
            if (!seen)
                kept.push_back({t, e});
        }
    }
    return kept;
}

int stampedExamples(const TrainingSet& set, const std::vector<ExampleRef>& examples) {
    int stamped = 0;
    for (const ExampleRef& r : examples)
        stamped += std::size_t(r.example) < set.trajectories[std::size_t(r.trajectory)].stamps.size();
    return stamped;
}

} // namespace sf
