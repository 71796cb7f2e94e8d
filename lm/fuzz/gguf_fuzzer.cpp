// libFuzzer entry for the GGUF reader and the model layers above it: any input must either
// load or be refused with a GgufError or LmError; ASan/UBSan turn any out-of-bounds read or
// UB on the way into a crash, and libFuzzer's -rss_limit_mb an allocation that a hostile
// header inflates.
// Parsed files are walked (every value, every dequantisable tensor); then the vocabulary
// and tokenizer, the hyperparameters and the weights are built from them, and a model that
// loads runs a short prompt and scores two candidates.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "lm/dequantize.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "lm/lm_error.hpp"
#include "lm/session.hpp"
#include "lm/tokenizer.hpp"
#include "lm/transformer.hpp"

namespace {

using namespace saycan::lm;

volatile float g_sink;  // keeps the computed values observable

void walk(const GgufArray& array) {
  for (std::string_view s : array.strings) g_sink = g_sink + static_cast<float>(s.size());
  for (const auto& inner : array.arrays) walk(inner);
}

void walk_container(const GgufFile& file) {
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
}

void run_tokenizer(const GgufFile& file) {
  try {
    const Tokenizer tokenizer = Tokenizer::from_gguf(file);
    const std::vector<Token> tokens = tokenizer.encode("Human: bring me a <s> snack\n\xff\xfe 12", true, true);
    g_sink = static_cast<float>(tokenizer.decode(tokens).size() + tokenizer.encode_continuation(" ok").size());
  } catch (const GgufError&) {
  } catch (const LmError&) {
  }
}

// A forward pass costs about n_layer · n_embd · (n_embd + n_ff) per token; a model the
// input's few kilobytes can hold is far below this.
constexpr std::size_t kMaxWork = std::size_t{1} << 24;

void run_model(GgufFile file) {
  try {
    const Transformer net = Transformer::from_gguf(std::move(file));
    const ModelConfig& c = net.config();
    if (c.n_layer * c.n_embd * (c.n_embd + c.n_ff) + c.n_vocab * c.n_embd > kMaxWork) return;
    Session session(net, {.n_ctx = 16, .threads = 1});
    const Token last = static_cast<Token>(c.n_vocab - 1);
    const std::vector<Token> prompt{0, last};
    session.set_prompt(prompt);
    const std::vector<std::vector<Token>> candidates{{last, 0}, {last}};
    for (const CandidateScore& s : session.score(candidates)) g_sink = static_cast<float>(s.sum_logprob);
  } catch (const LmError&) {
  } catch (const GgufError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    GgufFile file = GgufFile::from_bytes(std::as_bytes(std::span(data, size)), "<fuzz input>");
    walk_container(file);
    run_tokenizer(file);
    run_model(std::move(file));
  } catch (const GgufError&) {
    // Refusing the input is the expected outcome for almost all of them.
  }
  return 0;
}
