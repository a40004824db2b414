#pragma once
// The coarse model's innermost loops on raw arrays, compiled twice: for the
// baseline x86-64 (SSE2) the build targets, and for x86-64-v3 (AVX2, FMA), picked
// once at load time by the CPU (GCC/Clang target_clones). Eigen's own kernels
// stay at the build's baseline; these few loops are where twice the SIMD width
// shows in the step time (bench_coarse). Other compilers and CPUs get the
// baseline only.

namespace sf::simd {

// y = K u for a 24 x 24 column-major K.
void stiffnessTimes24(const double* K, const double* u, double* y);

// sum_i a[i] b[i]: the forward solve's row times the solution so far.
float dot(const float* a, const float* b, int n);

// y[i] -= x0 r0[i] + x1 r1[i] + x2 r2[i] (rows r1, r2 may be null, then x1, x2 are
// ignored): the backward solve's update of a group's shared columns.
void subtractRows(float* y, int n, const float* r0, float x0, const float* r1, float x1,
                  const float* r2, float x2);

// C = A B for column-major A (m x k), B (k x n) and C (m x n), each with its
// leading dimension: the contact's answer's small dense products.
void multiply(int m, int n, int k, const double* A, int lda, const double* B, int ldb, double* C,
              int ldc);

// C = A^T B for column-major A (k x m), B (k x n) and C (m x n).
void multiplyTransposed(int m, int n, int k, const double* A, int lda, const double* B, int ldb,
                        double* C, int ldc);

} // namespace sf::simd
