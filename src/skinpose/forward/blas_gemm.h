#pragma once
/// \file blas_gemm.h
/// Single-precision GEMM through the system BLAS (Debian: OpenBLAS behind libblas.so.3), the
/// library LibTorch's CPU matmuls call. The forward pass makes the same calls as LibTorch
/// (operands, transposes, β), so both produce the same bits: a kNN in feature space then
/// picks the same neighbours, where a rounding difference could swap two equidistant ones.

namespace skinpose {

/// C = α·A·op(B) + β·C, every matrix row-major; op(B) = Bᵀ when `transpose_b`.
///   A [m,k] (row stride lda), B [k,n] or [n,k] (ldb), C [m,n] (ldc). β = 0 ignores C's contents.
void gemm_row_major(bool transpose_b, int m, int n, int k, float alpha, const float* a, int lda, const float* b, int ldb, float beta, float* c, int ldc);

/// The threads BLAS uses for one call (OpenBLAS; no effect with another BLAS).
void set_blas_threads(int threads);

}  // namespace skinpose
