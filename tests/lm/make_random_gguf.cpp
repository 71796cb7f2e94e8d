// make_random_gguf: writes a small Llama-, Qwen2-, Qwen3-, Phi-3- or Gemma 2-layout GGUF model with random weights (see
// random_model.hpp), for holding our engine against llama.cpp on the same file.
//
//   make_random_gguf --arch llama --type q8_0 --vocab ggml-vocab-llama-spm.gguf --out m.gguf
//
// Exits 0 on success, 2 on a usage error, 1 on any other failure, with one line on stderr.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "random_model.hpp"

namespace {

const saycan::cli::Options kOptions = {
    {"arch", "A", "llama, qwen2, qwen3, phi3, gemma2 or gemma3"},
    {"type", "TYPE", "of the matrices: f32, q8_0, q4_0, q4_1, q5_0, q5_1, iq4_nl, q2_K, q3_K, q4_K, q5_K, q6_K"},
    {"out", "FILE", "the model file to write"},
    {"vocab", "FILE",
     "copy the tokenizer (every tokenizer.* key) of this GGUF file; without it the model has --vocab-size tokens and "
     "no tokenizer"},
    {"vocab-size", "N", "tokens without --vocab (default 256)"},
    {"embd", "N", "embedding length (default 64)"},
    {"layers", "N", "blocks (default 2)"},
    {"heads", "N", "attention heads (default 4)"},
    {"kv-heads", "N", "key/value heads (default 2)"},
    {"ff", "N", "feed-forward length (default 96)"},
    {"ctx", "N", "context length (default 1024)"},
    {"rope-base", "B", "RoPE frequency base (default 10000)"},
    {"rope-scale", "F", "linear RoPE scaling factor (default none)"},
    {"untied", "", "a separate output matrix (default: tied to token_embd)"},
    {"qkv-bias", "", "Q/K/V biases for llama and qwen3 too (qwen2 always has them)"},
    {"longrope", "N", "phi3: LongRoPE factors for an original context of N (default none)"},
    {"window", "N", "gemma2, gemma3: the sliding window (default 4096; gemma3: 0 for none)"},
    {"attn-softcap", "C", "gemma2: the soft cap of the attention scores (default 50)"},
    {"final-softcap", "C", "gemma2, gemma3: the soft cap of the logits (default 30 for gemma2, none for gemma3)"},
    {"seed", "S", "random seed (default 1)"},
    {"help", "", "this text"},
};

int run(const std::vector<std::string>& words) {
  using saycan::cli::UsageError;
  const saycan::cli::Args args(words, kOptions);
  if (args.flag("help")) {
    std::cout
        << "usage: make_random_gguf --arch llama|qwen2|qwen3|phi3|gemma2|gemma3 --type TYPE --out FILE [options]\n"
        << saycan::cli::options_help(kOptions)
        << "Rows of --embd and --ff must be whole blocks: multiples of 32, or of 256 for the K-quants.\n";
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  saycan::lm::test::RandomModelSpec spec;
  spec.architecture = args.value_or("arch", "");
  if (!saycan::lm::test::is_random_model_architecture(spec.architecture)) {
    throw UsageError("--arch must be llama, qwen2, qwen3, phi3, gemma2 or gemma3");
  }
  using saycan::lm::GgmlType;
  const std::string type = args.value_or("type", "");
  constexpr GgmlType kTypes[] = {GgmlType::F32,  GgmlType::Q8_0, GgmlType::Q4_0,   GgmlType::Q4_1,
                                 GgmlType::Q5_0, GgmlType::Q5_1, GgmlType::IQ4_NL, GgmlType::Q2_K,
                                 GgmlType::Q3_K, GgmlType::Q4_K, GgmlType::Q5_K,   GgmlType::Q6_K};
  const auto* chosen = std::find_if(std::begin(kTypes), std::end(kTypes),
                                    [&](GgmlType t) { return saycan::lm::ggml_type_name(t) == type; });
  if (chosen == std::end(kTypes)) throw UsageError("--type '" + type + "' is not one of the matrix types (see --help)");
  spec.type = *chosen;
  const std::optional<std::string> out = args.value("out");
  if (!out) throw UsageError("--out FILE is required");
  constexpr long long kMax = 1 << 20;
  spec.n_vocab = static_cast<std::size_t>(args.integer_or("vocab-size", 256, 1, kMax));
  spec.n_embd = static_cast<std::size_t>(args.integer_or("embd", 64, 2, kMax));
  spec.n_layer = static_cast<std::size_t>(args.integer_or("layers", 2, 1, 1024));
  spec.n_head = static_cast<std::size_t>(args.integer_or("heads", 4, 1, 1024));
  spec.n_head_kv = static_cast<std::size_t>(args.integer_or("kv-heads", 2, 1, 1024));
  spec.n_ff = static_cast<std::size_t>(args.integer_or("ff", 96, 1, kMax));
  spec.n_ctx = static_cast<std::size_t>(args.integer_or("ctx", 1024, 1, kMax));
  spec.rope_freq_base = static_cast<float>(args.number_or("rope-base", 10000.0, 1.0, 1e9));
  spec.rope_scaling_factor = static_cast<float>(args.number_or("rope-scale", 0.0, 0.0, 1e6));
  spec.tied_output = !args.flag("untied");
  spec.qkv_bias = args.flag("qkv-bias");
  spec.longrope_original_ctx = static_cast<std::size_t>(args.integer_or("longrope", 0, 0, kMax));
  spec.sliding_window = static_cast<std::size_t>(args.integer_or("window", 4096, 0, kMax));
  spec.attn_softcap = static_cast<float>(args.number_or("attn-softcap", 50.0, 1e-3, 1e6));
  if (args.value("final-softcap"))
    spec.final_softcap = static_cast<float>(args.number_or("final-softcap", 30.0, 1e-3, 1e6));
  spec.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, (1ll << 62)));
  if (spec.n_embd % spec.n_head != 0 || (spec.n_embd / spec.n_head) % 2 != 0) {
    throw UsageError("--heads must divide --embd into heads of an even size");
  }
  if (spec.n_head % spec.n_head_kv != 0) throw UsageError("--kv-heads must divide --heads");
  if (const std::size_t block = saycan::lm::ggml_type_traits(spec.type).block_size;
      spec.n_embd % block != 0 || spec.n_ff % block != 0) {
    throw UsageError(type + " needs --embd and --ff to be multiples of " + std::to_string(block));
  }

  std::optional<saycan::lm::GgufFile> vocab;
  if (const auto path = args.value("vocab")) {
    vocab.emplace(saycan::lm::GgufFile::open(*path));
    spec.vocabulary = &*vocab;
  }
  const saycan::lm::test::RandomModel model = saycan::lm::test::make_random_model(spec);
  std::ofstream file(*out, std::ios::binary);
  file.write(reinterpret_cast<const char*>(model.bytes.data()), static_cast<std::streamsize>(model.bytes.size()));
  if (!file.flush()) throw std::runtime_error("cannot write " + *out);
  std::size_t parameters = 0;
  for (const auto& [name, values] : model.weights) parameters += values.size();
  std::cout << "wrote " << *out << ": " << spec.architecture << " " << type << ", " << parameters << " parameters, "
            << model.spec.n_vocab << " tokens" << (vocab ? " with the tokenizer of the vocabulary file" : "") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const saycan::cli::UsageError& e) {
    std::cerr << "make_random_gguf: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "make_random_gguf: " << e.what() << "\n";
    return 1;
  }
}
