// libFuzzer entry for the GGUF reader: any input must either parse or be refused with a
// GgufError; ASan/UBSan turn any out-of-bounds read or UB on the way into a crash.
// Parsed files are also walked (every value, every dequantisable tensor) so the accessors
// see the same hostile data.
#include <cstddef>
#include <cstdint>
#include <span>

#include "lm/dequantize.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"

namespace {

volatile float g_sink;  // keeps the dequantised values observable

void walk(const saycan::lm::GgufArray& array) {
  for (std::string_view s : array.strings) g_sink = g_sink + static_cast<float>(s.size());
  for (const auto& inner : array.arrays) walk(inner);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saycan::lm;
  try {
    const GgufFile file = GgufFile::from_bytes(std::as_bytes(std::span(data, size)), "<fuzz input>");
    for (const auto& entry : file.metadata()) {
      (void)entry.value.description();
      if (entry.value.type() == GgufValueType::Array) walk(entry.value.array());
    }
    (void)file.get_optional<std::uint32_t>("general.quantization_version");
    for (const GgufTensor& tensor : file.tensors()) {
      if (!can_dequantize(tensor.type) || tensor.n_elements > (1u << 16)) continue;
      for (float x : dequantize(tensor)) g_sink = x;
      if (tensor.n_rows() > 0) g_sink = dequantize_row(tensor, tensor.n_rows() - 1).front();
    }
  } catch (const GgufError&) {
    // Refusing the input is the expected outcome for almost all of them.
  }
  return 0;
}
