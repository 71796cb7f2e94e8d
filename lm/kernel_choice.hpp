#pragma once
// Which integer kernel this CPU runs (internal to lm/): chosen once at run time, so that a
// binary built for plain x86-64 still uses AVX2 or AVX-512 where they are.
#include <string_view>

#include "lm/integer_kernels.hpp"

namespace saycan::lm {

enum class KernelIsa { Scalar, Avx2, Avx512 };

bool cpu_runs(KernelIsa isa);
std::string_view kernel_isa_name(KernelIsa isa);
integer::Kernel integer_kernel(KernelIsa isa);

// The best the CPU runs: AVX-512 with VNNI, else AVX2 with FMA, else the portable kernel.
// SAYCAN_LM_KERNEL=scalar|avx2|avx512 asks for a lesser one (for comparisons); one the CPU
// does not run is not taken.
KernelIsa chosen_kernel_isa();

}  // namespace saycan::lm
