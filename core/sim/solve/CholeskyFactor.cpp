#include "sim/solve/CholeskyFactor.h"

#include <cholmod.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace sf {
namespace {

// Looked up at run time: the BLAS behind CHOLMOD is whatever the system's
// alternatives select (reference BLAS has no threads), and libgomp comes with
// CHOLMOD; neither is a link dependency of ours.
void singleThreadedBlas() {
    static std::once_flag once;
    std::call_once(once, [] {
        if (auto* set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
            set(1);
    });
}

// OpenMP's max-active-levels is an ICV of the calling thread's data
// environment: 0 makes CHOLMOD's parallel regions run on this thread alone.
void noOpenMpTeams() {
    static auto* set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
    if (set)
        set(0);
}

cholmod_sparse view(const HexSparsity::Matrix& A) {
    cholmod_sparse s{};
    s.nrow = std::size_t(A.rows());
    s.ncol = std::size_t(A.cols());
    s.nzmax = std::size_t(A.nonZeros());
    s.p = const_cast<int*>(A.outerIndexPtr());
    s.i = const_cast<int*>(A.innerIndexPtr());
    s.x = const_cast<double*>(A.valuePtr());
    s.stype = 1; // the upper triangle
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
}

} // namespace

struct CholeskyFactor::State {
    cholmod_common common{};
    cholmod_factor* factor = nullptr;
    cholmod_dense* x = nullptr; // cholmod_solve2's reused workspace
    cholmod_dense* y = nullptr;
    cholmod_dense* e = nullptr;
};

CholeskyFactor::CholeskyFactor(const HexSparsity::Matrix& upper) : state_(std::make_unique<State>()) {
    singleThreadedBlas();
    cholmod_common& c = state_->common;
    cholmod_start(&c);
    // An indefinite exact Hessian is an expected outcome (the solver then
    // projects it), not a message for stderr.
    c.print = 0;
    c.error_handler = nullptr;
    c.supernodal = CHOLMOD_SUPERNODAL; // also for small systems: 2x the simplicial speed at 3.5K DOFs
    c.final_ll = 1;
    // METIS nested dissection: on a 3.5K-DOF slab 2/3 of the flops of the AMD
    // order CHOLMOD picks by default there (15.9 against 18.8 ms), for 35 ms
    // more analysis, once; larger systems got METIS by default already.
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_METIS;
    cholmod_sparse A = view(upper);
    // One analysis at a time: METIS draws from a random generator that is
    // global to the process (GKlib's), seeded per call. Two models analysed at
    // once on two threads (the trainer's workers) interleave its draws, get
    // orderings that depend on the timing, and factors that round differently:
    // training would not be bit-identical whatever the thread count.
    static std::mutex analysis;
    std::lock_guard<std::mutex> lock(analysis);
    state_->factor = cholmod_analyze(&A, &c);
}

CholeskyFactor::~CholeskyFactor() {
    cholmod_common& c = state_->common;
    cholmod_free_dense(&state_->x, &c);
    cholmod_free_dense(&state_->y, &c);
    cholmod_free_dense(&state_->e, &c);
    cholmod_free_factor(&state_->factor, &c);
    cholmod_finish(&c);
}

bool CholeskyFactor::factorize(const HexSparsity::Matrix& upper) {
    noOpenMpTeams();
    cholmod_sparse A = view(upper);
    cholmod_common& c = state_->common;
    valid_ = state_->factor && cholmod_factorize(&A, state_->factor, &c) &&
             c.status == CHOLMOD_OK && state_->factor->minor == state_->factor->n;
    return valid_;
}

void CholeskyFactor::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    cholmod_dense B{};
    B.nrow = std::size_t(b.size());
    B.ncol = 1;
    B.nzmax = B.nrow;
    B.d = B.nrow;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    State& s = *state_;
    cholmod_solve2(CHOLMOD_A, s.factor, &B, nullptr, &s.x, nullptr, &s.y, &s.e, &s.common);
    std::memcpy(x.data(), s.x->x, sizeof(double) * std::size_t(b.size()));
}

double CholeskyFactor::nonZeros() const {
    return state_->common.lnz;
}

} // namespace sf
