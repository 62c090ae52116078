#include "skinpose/forward/blas_gemm.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

// The Fortran interface every BLAS exports (column-major).
using Sgemm = void (*)(const char* transa, const char* transb, const int* m, const int* n, const int* k, const float* alpha, const float* a,
                       const int* lda, const float* b, const int* ldb, const float* beta, float* c, const int* ldc);
using SetThreads = void (*)(int count);

constexpr const char* kBlasLibrary = "libblas.so.3";

struct Blas {
  Sgemm sgemm = nullptr;
  SetThreads set_threads = nullptr;  // OpenBLAS's; null with another BLAS
};

/// The system BLAS, opened on first use rather than linked: commands that run no network do
/// not load it, and where nothing else has loaded it yet (no LibTorch in the process) OpenBLAS
/// starts without a pool of threads, which on a few cores would spin beside the caller's.
const Blas& blas() {
  static Blas loaded;
  static std::once_flag once;
  std::call_once(once, [] {
    if (dlopen(kBlasLibrary, RTLD_NOW | RTLD_NOLOAD) == nullptr) setenv("OPENBLAS_NUM_THREADS", "1", /*overwrite=*/0);
    void* library = dlopen(kBlasLibrary, RTLD_NOW | RTLD_GLOBAL);
    if (library == nullptr) throw IoError(fmt::format("cannot load the BLAS library {} ({}); Debian installs it with libopenblas0-pthread", kBlasLibrary, dlerror()));
    loaded.sgemm = reinterpret_cast<Sgemm>(dlsym(library, "sgemm_"));
    loaded.set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (loaded.sgemm == nullptr) throw IoError(fmt::format("{} has no sgemm_", kBlasLibrary));
  });
  if (loaded.sgemm == nullptr) throw IoError(fmt::format("cannot load the BLAS library {}", kBlasLibrary));
  return loaded;
}

}  // namespace

void gemm_row_major(bool transpose_b, int m, int n, int k, float alpha, const float* a, int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  // Row-major C = A·op(B) is column-major Cᵀ = op(B)ᵀ·Aᵀ: the operands swap, as LibTorch
  // swaps them for a row-major result.
  const char transa = transpose_b ? 'T' : 'N', transb = 'N';
  blas().sgemm(&transa, &transb, &n, &m, &k, &alpha, b, &ldb, a, &lda, &beta, c, &ldc);
}

void set_blas_threads(int threads) {
  if (blas().set_threads != nullptr) blas().set_threads(threads);
}

}  // namespace skinpose
