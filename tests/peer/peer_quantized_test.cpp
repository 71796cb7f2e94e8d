// The quantized files people download, made by llama.cpp's own llama-quantize from a
// random-weight model of ours, run by both engines: each preset's next-token distributions
// and the planner's candidate scores must agree with llama.cpp's.
//
// The tolerances: llama.cpp multiplies quantized weights by activations it quantizes too (q8_K
// for the k-quants, q8_0 or q8_1 for the others) and keeps its KV cache in f16; we multiply by
// f32 activations and keep f32. On these models that alone gives a mean KL divergence of 1.5e-4
// to 3.2e-4 per position, whatever the weights' type, so the bound is 1e-3. It must also be
// under a quarter of what the quantization itself moves the distributions (llama.cpp on the
// quantized file against us on the f32 one: 1.6e-3 for q6_K, 0.018 for Q4_K_M, 0.24 for Q2_K),
// so that weights read wrong cannot pass. A candidate's summed log-probability may differ by
// 1 % of itself (0.4 % at most measured). Built only with SAYCAN_PEER_DIR; CTest label `peer`.
#include "base/child_process.hpp"
#include "bench/lm_benchmark.hpp"
#include "distributions.hpp"
#include "lm/gguf_file.hpp"
#include "lm/language_model.hpp"
#include "lm/random_model.hpp"
#include "lm/session.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

namespace saycan::lm {
namespace {

const std::filesystem::path kVocabDir = std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab";
constexpr const char* kText =
    "Human: bring me a snack\nRobot: 1. find a kettle chips, 2. pick up the kettle chips, 3. go to the user, 4.";

struct QuantizedCase {
  const char* preset;        // llama-quantize's name
  const char* architecture;  // of the random model
  const char* vocabulary;    // ggml-vocab-<this>.gguf
};

void PrintTo(const QuantizedCase& c, std::ostream* os) { *os << c.architecture << " " << c.preset; }

class PeerQuantized : public ::testing::TestWithParam<QuantizedCase> {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
      GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                   << " (../shared beside the checkout), which is absent here";
    }
    if (!std::filesystem::exists(SAYCAN_LLAMA_QUANTIZE))
      GTEST_SKIP() << SAYCAN_LLAMA_QUANTIZE << " is not built (scripts/peer-llama)";
  }
};

TEST_P(PeerQuantized, AgreesWithLlamaCpp) {
  const QuantizedCase& c = GetParam();
  const auto vocabulary = GgufFile::open(kVocabDir / (std::string("ggml-vocab-") + c.vocabulary + ".gguf"));
  test::RandomModelSpec spec;
  spec.architecture = c.architecture;
  spec.vocabulary = &vocabulary;
  // Rows of whole 256-value super-blocks, so that llama-quantize keeps every preset's types
  // instead of falling back where a row does not divide.
  spec.n_embd = 256;
  spec.n_ff = 512;
  spec.n_head = 4;
  spec.n_head_kv = 2;
  spec.tied_output = false;
  const auto random = test::make_random_model(spec);
  const saycan::test::TempDir dir;
  const auto f32_file = dir / "random-f32.gguf";
  const auto file = dir / (std::string("random-") + c.preset + ".gguf");
  std::ofstream(f32_file, std::ios::binary)
      .write(reinterpret_cast<const char*>(random.bytes.data()), static_cast<std::streamsize>(random.bytes.size()));
  base::run_program({SAYCAN_LLAMA_QUANTIZE, f32_file.string(), file.string(), c.preset, "2"});

  const auto model = LanguageModel::load(file);
  std::set<std::string> types;
  const auto quantized = GgufFile::open(file);
  for (const auto& t : quantized.tensors()) types.insert(std::string(ggml_type_name(t.type)));
  std::string type_list;
  for (const auto& t : types) type_list += (type_list.empty() ? "" : ", ") + t;

  // Next-token distributions at every position of a planner prompt.
  const auto tokens = model.tokenizer().encode(kText, true);
  Session session(model, {.n_ctx = 0, .threads = 2});
  const auto ours = session.logits_all(tokens);
  std::vector<std::string> argv = {SAYCAN_LLAMA_PEER, "logits", file.string()};
  for (const Token t : tokens) argv.push_back(std::to_string(t));
  const auto peer = nlohmann::json::parse(base::run_program(argv)).at("logits").get<std::vector<std::vector<float>>>();
  const std::size_t n_vocab = model.config().n_vocab;
  ASSERT_EQ(peer.size(), tokens.size());
  double kl_sum = 0.0, kl_max = 0.0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const double kl = test::kl_divergence(peer[i], std::span<const float>(ours.data() + i * n_vocab, n_vocab));
    kl_sum += kl;
    kl_max = std::max(kl_max, kl);
  }
  const double kl_mean = kl_sum / static_cast<double>(tokens.size());
  // What the quantization itself moves: llama.cpp's logits on the quantized file against ours
  // on the f32 one. Ours on the quantized file must be far nearer, or our weights are not the
  // file's.
  const auto f32_model = LanguageModel::load(f32_file);
  Session f32_session(f32_model, {.n_ctx = 0, .threads = 2});
  const auto unquantized = f32_session.logits_all(tokens);
  double quantization_kl = 0.0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    quantization_kl += test::kl_divergence(peer[i], std::span<const float>(unquantized.data() + i * n_vocab, n_vocab));
  }
  quantization_kl /= static_cast<double>(tokens.size());

  // The planner's candidates, summed log-probabilities after the prompt.
  const std::vector<std::string> skills = {"pick up the apple",     "pick up the coke can",
                                           "put down the apple",    "done",
                                           "find a jalapeno chips", "go to the close counter"};
  const auto input = bench::planner_step_input(model.tokenizer(), skills);
  session.set_prompt(input.prompt);
  const auto scores = session.score(input.candidates);
  bench::LmBenchmarkOptions options;
  options.repeats = 1;
  const auto peer_scores = bench::run_peer_benchmark(SAYCAN_LLAMA_PEER, file, input, options);
  double worst = 0.0;
  for (std::size_t k = 0; k < skills.size(); ++k) {
    worst = std::max(worst, std::abs(peer_scores.sum_logprob[k] - scores[k].sum_logprob) /
                                std::max(1.0, std::abs(scores[k].sum_logprob)));
  }
  std::cout << "  " << c.architecture << " " << c.preset << " (" << type_list << "): KL mean " << kl_mean
            << ", largest " << kl_max << "; candidate log-prob largest relative difference " << worst
            << "; the quantization itself KL " << quantization_kl << "\n";
  EXPECT_LT(kl_mean, 1e-3);
  // q8_0 moves the logits less than llama.cpp's f16 KV cache does: only the others tell.
  if (std::string(c.preset) != "Q8_0") {
    EXPECT_LT(kl_mean, 0.25 * quantization_kl);
  }
  EXPECT_LT(worst, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(
    Presets, PeerQuantized,
    ::testing::Values(QuantizedCase{"Q4_0", "llama", "llama-spm"}, QuantizedCase{"Q4_1", "llama", "llama-spm"},
                      QuantizedCase{"Q5_0", "llama", "llama-spm"}, QuantizedCase{"Q5_1", "llama", "llama-spm"},
                      QuantizedCase{"Q8_0", "llama", "llama-spm"}, QuantizedCase{"Q2_K", "llama", "llama-spm"},
                      QuantizedCase{"Q3_K_M", "llama", "llama-spm"}, QuantizedCase{"Q4_K_M", "llama", "llama-spm"},
                      QuantizedCase{"Q5_K_M", "llama", "llama-spm"}, QuantizedCase{"Q6_K", "llama", "llama-spm"},
                      QuantizedCase{"IQ4_NL", "llama", "llama-spm"}, QuantizedCase{"Q4_K_M", "qwen2", "qwen2"},
                      QuantizedCase{"Q6_K", "qwen2", "qwen2"}, QuantizedCase{"Q4_K_M", "qwen3", "qwen2"},
                      QuantizedCase{"Q8_0", "phi3", "phi-3"}, QuantizedCase{"Q4_K_M", "phi3", "phi-3"},
                      QuantizedCase{"Q8_0", "gemma2", "llama-spm"}, QuantizedCase{"Q4_K_M", "gemma2", "llama-spm"},
                      QuantizedCase{"Q4_K_M", "gemma3", "llama-spm"}),
    [](const ::testing::TestParamInfo<QuantizedCase>& info) {
      return std::string(info.param.architecture) + "_" + info.param.preset;
    });

}  // namespace
}  // namespace saycan::lm
