#include "lm/kernel_choice.hpp"

#include <cstdlib>

namespace saycan::lm {

bool cpu_runs(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::Scalar: return true;
    case KernelIsa::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case KernelIsa::Avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vnni");
  }
  return false;
}

std::string_view kernel_isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::Scalar: return "scalar";
    case KernelIsa::Avx2: return "avx2";
    case KernelIsa::Avx512: return "avx512";
  }
  return "scalar";
}

integer::Kernel integer_kernel(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::Avx512: return integer::multiply_avx512;
    case KernelIsa::Avx2: return integer::multiply_avx2;
    case KernelIsa::Scalar: break;
  }
  return integer::multiply_scalar;
}

KernelIsa chosen_kernel_isa() {
  static const KernelIsa chosen = [] {
    KernelIsa best = KernelIsa::Scalar;
    for (KernelIsa isa : {KernelIsa::Avx2, KernelIsa::Avx512}) {
      if (cpu_runs(isa)) best = isa;
    }
    const char* asked = std::getenv("SAYCAN_LM_KERNEL");
    if (asked == nullptr) return best;
    for (KernelIsa isa : {KernelIsa::Scalar, KernelIsa::Avx2, KernelIsa::Avx512}) {
      if (kernel_isa_name(isa) == asked && cpu_runs(isa)) return isa;
    }
    return best;
  }();
  return chosen;
}

}  // namespace saycan::lm
