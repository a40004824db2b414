#include "sim/solve/SimdKernels.h"

#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__) && (!defined(__clang__) || __clang_major__ >= 14)
#define SF_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SF_SIMD_CLONES
#endif

namespace sf::simd {

SF_SIMD_CLONES
void stiffnessTimes24(const double* __restrict K, const double* __restrict u,
                      double* __restrict y) {
    for (int i = 0; i < 24; ++i)
        y[i] = K[i] * u[0];
    for (int j = 1; j < 24; ++j)
        for (int i = 0; i < 24; ++i)
            y[i] += K[24 * j + i] * u[j];
}

// Eight independent partial sums: the compiler may not reassociate a float sum
// on its own, and with one sum the loop waits on each addition.
SF_SIMD_CLONES
float dot(const float* __restrict a, const float* __restrict b, int n) {
    float s[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int i = 0;
    for (; i + 8 <= n; i += 8)
        for (int k = 0; k < 8; ++k)
            s[k] += a[i + k] * b[i + k];
    float total = ((s[0] + s[4]) + (s[1] + s[5])) + ((s[2] + s[6]) + (s[3] + s[7]));
    for (; i < n; ++i)
        total += a[i] * b[i];
    return total;
}

SF_SIMD_CLONES
void subtractRows(float* __restrict y, int n, const float* __restrict r0, float x0,
                  const float* __restrict r1, float x1, const float* __restrict r2, float x2) {
    if (r2) {
        for (int i = 0; i < n; ++i)
            y[i] -= x0 * r0[i] + x1 * r1[i] + x2 * r2[i];
    } else if (r1) {
        for (int i = 0; i < n; ++i)
            y[i] -= x0 * r0[i] + x1 * r1[i];
    } else {
        for (int i = 0; i < n; ++i)
            y[i] -= x0 * r0[i];
    }
}

SF_SIMD_CLONES
void multiply(int m, int n, int k, const double* __restrict A, int lda, const double* __restrict B,
              int ldb, double* __restrict C, int ldc) {
    for (int j = 0; j < n; ++j) {
        double* __restrict c = C + std::ptrdiff_t(j) * ldc;
        for (int i = 0; i < m; ++i)
            c[i] = 0.0;
        for (int p = 0; p < k; ++p) {
            const double b = B[p + std::ptrdiff_t(j) * ldb];
            const double* __restrict a = A + std::ptrdiff_t(p) * lda;
            for (int i = 0; i < m; ++i)
                c[i] += a[i] * b;
        }
    }
}

// Four independent partial sums per dot product, as in dot.
SF_SIMD_CLONES
void multiplyTransposed(int m, int n, int k, const double* __restrict A, int lda,
                        const double* __restrict B, int ldb, double* __restrict C, int ldc) {
    for (int j = 0; j < n; ++j) {
        const double* __restrict b = B + std::ptrdiff_t(j) * ldb;
        for (int i = 0; i < m; ++i) {
            const double* __restrict a = A + std::ptrdiff_t(i) * lda;
            double s[4] = {0, 0, 0, 0};
            int p = 0;
            for (; p + 4 <= k; p += 4)
                for (int q = 0; q < 4; ++q)
                    s[q] += a[p + q] * b[p + q];
            double total = (s[0] + s[2]) + (s[1] + s[3]);
            for (; p < k; ++p)
                total += a[p] * b[p];
            C[i + std::ptrdiff_t(j) * ldc] = total;
        }
    }
}

} // namespace sf::simd
