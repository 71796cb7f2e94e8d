#pragma once
// Eigen for lm/'s own translation units only; no public lm/ header includes it.
//
// lm/ is compiled for the building machine's vector instructions (see lm/CMakeLists.txt) while
// the rest of the project is not. Eigen's out-of-line template instantiations (its GEMM
// kernels) would then exist twice under the same symbol names, and the linker would keep one
// of the two for every caller: lm/ might run the SSE2 kernels, or another part the AVX-512
// ones. Renaming Eigen's namespace here gives lm/'s instantiations names of their own.
#ifdef EIGEN_CORE_H
#error "Eigen was included before lm/eigen.hpp, under its own namespace"
#endif
#define Eigen saycan_lm_eigen
// GCC 12 warns inside its own AVX-512 intrinsics as Eigen uses them (GCC bug 105593); clang,
// which builds the fuzz target, knows no such warning.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace saycan::lm {

// Activations and weights are row-major: one token, or one output unit, per row.
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatrixMap = Eigen::Map<RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;
using ConstMatrixMap = Eigen::Map<const RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;

}  // namespace saycan::lm
