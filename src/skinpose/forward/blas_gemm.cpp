#include "skinpose/forward/blas_gemm.h"

extern "C" {
// The Fortran interface every BLAS exports (column-major).
void sgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const float* alpha, const float* a, const int* lda,
            const float* b, const int* ldb, const float* beta, float* c, const int* ldc);
// OpenBLAS's own thread pool, where OpenBLAS is the BLAS loaded (weak: null elsewhere).
void openblas_set_num_threads(int count) __attribute__((weak));
}

namespace skinpose {

void gemm_row_major(bool transpose_b, int m, int n, int k, float alpha, const float* a, int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  // Row-major C = A·op(B) is column-major Cᵀ = op(B)ᵀ·Aᵀ: the operands swap, as LibTorch
  // swaps them for a row-major result.
  const char transa = transpose_b ? 'T' : 'N', transb = 'N';
  sgemm_(&transa, &transb, &n, &m, &k, &alpha, b, &ldb, a, &lda, &beta, c, &ldc);
}

void set_blas_threads(int threads) {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(threads);
}

}  // namespace skinpose
