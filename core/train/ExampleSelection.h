#pragma once
// Which training states are kept (method.md, pre-computation step 4): a state
// that adds nothing new is skipped. A state is like a kept example when
//   - their coarse displacements point the same way: the correlation of the
//     normalised u is at least `correlation`,
//   - with a similar size: the larger |u| is at most 1 + sizeRatio times the
//     smaller, and
//   - their contact points are within `contactDistance` of each other.
// The run time scales an example's detail by |u| / |u_i| (method.md), so
// states of one direction whose sizes differ by less than a factor 2 add
// little: with these defaults a press keeps about 3 states (at a fifth, two
// fifths and four fifths of its deepest, say), the paper's 119 examples from
// about 40 interactions. Within a trajectory the trainer leaves out states
// below `smallestShare` of its largest |u| and then those like a state kept
// before them; across trajectories selectExamples skips examples like one of
// an earlier trajectory (in the project's order), so the selection does not
// depend on which trajectory finished first, and training a trajectory twice
// adds nothing the second time.

#include "train/TrainingSet.h"

#include <vector>

namespace sf {

struct SimilarityRule {
    double correlation = 0.95;
    double sizeRatio = 1.0;
    double smallestShare = 0.2;
    double contactDistance = 0.0; // m; the trainer's default: a tenth of the tool radius
    bool operator==(const SimilarityRule&) const = default;
};

// Whether state b is like example a (see above). A state without
// displacement is like any other without.
bool similarStates(const TrainingExample& a, const TrainingExample& b, const SimilarityRule& rule);

struct ExampleRef {
    int trajectory = 0; // into TrainingSet::trajectories
    int example = 0;    // into its examples
    bool operator==(const ExampleRef&) const = default;
};

// The examples of the set that are kept: each one not like an example kept
// from an earlier trajectory. In order: trajectory, then frame.
std::vector<ExampleRef> selectExamples(const TrainingSet& set, const SimilarityRule& rule);

// How many of `examples` have a baked stamp.
int stampedExamples(const TrainingSet& set, const std::vector<ExampleRef>& examples);

} // namespace sf
