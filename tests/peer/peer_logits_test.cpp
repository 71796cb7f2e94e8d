// Our logits against llama.cpp's (the llama_peer program) for the same tokens, on random-weight
// models of the Llama, Qwen2, Phi-3, Gemma 2 and Gemma 3 layouts with real vocabularies from ../shared, and on the
// shipped model when it is there: f32 to a relative 1e-4 of the largest logit with the same
// argmax everywhere, q8_0 (where llama.cpp also quantises the activations) with a mean KL
// divergence under 1e-3. Built only with SAYCAN_PEER_DIR; CTest label `peer`.
#include "base/child_process.hpp"
#include "distributions.hpp"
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

namespace saycan::lm {
namespace {

const std::filesystem::path kVocabDir = std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab";
const std::filesystem::path kShippedModel = std::filesystem::path(SAYCAN_MODELS_DIR) / "saycan-lm.gguf";
// A planner step's text: both tokenizers give it a few dozen tokens, spread over the RoPE
// positions, with enough repeats ("the kettle chips") for attention to matter.
constexpr const char* kText =
    "Human: bring me a snack\nRobot: 1. find a kettle chips, 2. pick up the kettle chips, 3. go to the user, 4.";

// Logits as llama.cpp computes them: tokens.size() rows of n_vocab.
std::vector<std::vector<float>> peer_logits(const std::filesystem::path& model, std::span<const Token> tokens) {
  std::vector<std::string> argv = {SAYCAN_LLAMA_PEER, "logits", model.string()};
  for (const Token t : tokens) argv.push_back(std::to_string(t));
  const auto out = nlohmann::json::parse(base::run_program(argv));
  return out.at("logits").get<std::vector<std::vector<float>>>();
}

// exact_f32: every position to 1e-4 of its largest logit. half_precision_gelu: for f32 models
// whose GELU ggml computes at half precision (gemma), where a float rounding that differs
// between the engines moves an activation across a half-precision rounding boundary now and
// then: that position by up to some 2e-4 of the largest logit (measured: 2.1e-4), the later ones
// by less; so the median position to 5e-5 (measured 1.3e-6 to 1.4e-5, against 2e-4 for an exact
// GELU) and every one to 1e-3.
enum class Criterion { exact_f32, half_precision_gelu, kl };

// Runs both on `text` and checks them against each other by `criterion`.
void expect_logits_agree(const std::filesystem::path& model_file, Criterion criterion) {
  const auto model = LanguageModel::load(model_file);
  const auto tokens = model.tokenizer().encode(kText, true);
  ASSERT_GE(tokens.size(), 16u);
  Session session(model, {.n_ctx = 0, .threads = 2});
  const auto ours = session.logits_all(tokens);
  const auto peer = peer_logits(model_file, tokens);
  const std::size_t n_vocab = model.config().n_vocab;
  ASSERT_EQ(peer.size(), tokens.size());
  ASSERT_EQ(ours.size(), tokens.size() * n_vocab);

  const float position_tolerance = criterion == Criterion::half_precision_gelu ? 1e-3f : 1e-4f;
  double worst_relative = 0.0, kl_sum = 0.0, kl_max = 0.0;
  std::vector<double> relative;  // each position's largest difference over its largest logit
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    ASSERT_EQ(peer[i].size(), n_vocab) << "position " << i;
    const std::span<const float> row(ours.data() + i * n_vocab, n_vocab);
    if (criterion != Criterion::kl) {
      float largest = 0.0f, diff = 0.0f;
      for (std::size_t v = 0; v < n_vocab; ++v) {
        largest = std::max(largest, std::abs(peer[i][v]));
        diff = std::max(diff, std::abs(peer[i][v] - row[v]));
      }
      relative.push_back(static_cast<double>(diff / largest));
      worst_relative = std::max(worst_relative, relative.back());
      EXPECT_LE(diff, position_tolerance * largest) << "position " << i << " (token " << tokens[i] << ")";
      const auto argmax = [](std::span<const float> r) { return std::max_element(r.begin(), r.end()) - r.begin(); };
      EXPECT_EQ(argmax(row), argmax(peer[i])) << "position " << i;
    } else {
      const double kl = test::kl_divergence(peer[i], row);
      kl_sum += kl;
      kl_max = std::max(kl_max, kl);
    }
  }
  if (criterion != Criterion::kl) {
    std::nth_element(relative.begin(), relative.begin() + static_cast<std::ptrdiff_t>(relative.size() / 2),
                     relative.end());
    const double median = relative[relative.size() / 2];
    std::cout << "  " << tokens.size() << " positions; largest difference " << worst_relative
              << " of the largest logit, median " << median << "\n";
    if (criterion == Criterion::half_precision_gelu) {
      EXPECT_LE(median, 5e-5);
    }
  } else {
    const double mean = kl_sum / static_cast<double>(tokens.size());
    std::cout << "  " << tokens.size() << " positions; KL divergence mean " << mean << ", largest " << kl_max << "\n";
    EXPECT_LT(mean, 1e-3);
  }
}

struct RandomCase {
  const char* name;
  const char* architecture;
  const char* vocabulary;  // ggml-vocab-<this>.gguf
  GgmlType type;
  // What the case adds to the random model of that layout, if anything.
  void (*adjust)(test::RandomModelSpec&) = nullptr;
};

// Llama 3's extras: its own output matrix, frequency factors and linear RoPE scaling.
void llama3_extras(test::RandomModelSpec& spec) {
  spec.tied_output = false;
  spec.rope_freqs = true;
  spec.rope_scaling_factor = 2.0f;
  spec.rope_freq_base = 500000.0f;
}
// Phi-3's LongRoPE, both ways: the short factors for llama.cpp's context of the prompt's
// length and ours of 1024, within an original 4096; the long ones past an original 16.
void phi3_longrope_short(test::RandomModelSpec& spec) {
  spec.longrope_original_ctx = 4096;
  spec.longrope_attn_factor = 1.19f;
}
void phi3_longrope_long(test::RandomModelSpec& spec) {
  spec.longrope_original_ctx = 16;
  spec.longrope_attn_factor = 1.19f;
  spec.tied_output = false;
}
// Gemma 2 with a window the prompt outgrows and soft caps low enough to bite; three layers,
// so that two of them slide.
void gemma2_window_caps(test::RandomModelSpec& spec) {
  spec.sliding_window = 8;
  spec.attn_softcap = 2.0f;
  spec.final_softcap = 1.5f;
  spec.n_layer = 3;
}
// Gemma 3 as its 4B and larger models are: a window on five layers of six, rotating at base
// 10000, the sixth at a million with linear scaling by 8; the window one the prompt outgrows.
void gemma3_window(test::RandomModelSpec& spec) {
  spec.n_layer = 6;
  spec.sliding_window = 8;
  spec.rope_freq_base = 1000000.0f;
  spec.rope_scaling_factor = 8.0f;
  spec.tied_output = false;
}

// Test names and failure messages show the case by its name.
void PrintTo(const RandomCase& c, std::ostream* os) { *os << c.name; }

class PeerLogits : public ::testing::TestWithParam<RandomCase> {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
      GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                   << " (../shared beside the checkout), which is absent here";
    }
  }
};

TEST_P(PeerLogits, AgreeWithLlamaCpp) {
  const RandomCase& c = GetParam();
  const auto vocabulary = GgufFile::open(kVocabDir / (std::string("ggml-vocab-") + c.vocabulary + ".gguf"));
  test::RandomModelSpec spec;
  spec.architecture = c.architecture;
  spec.type = c.type;
  spec.vocabulary = &vocabulary;
  if (c.adjust != nullptr) c.adjust(spec);
  const auto model = test::make_random_model(spec);
  const saycan::test::TempDir dir;
  const auto file = dir / "random.gguf";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(model.bytes.data()), static_cast<std::streamsize>(model.bytes.size()));
  const bool gelu = std::string(c.architecture).starts_with("gemma");
  expect_logits_agree(file, c.type != GgmlType::F32 ? Criterion::kl
                            : gelu                  ? Criterion::half_precision_gelu
                                                    : Criterion::exact_f32);
}

INSTANTIATE_TEST_SUITE_P(
    RandomWeights, PeerLogits,
    ::testing::Values(RandomCase{"llama_spm_f32", "llama", "llama-spm", GgmlType::F32},
                      RandomCase{"llama_spm_q8_0", "llama", "llama-spm", GgmlType::Q8_0},
                      RandomCase{"llama3_f32", "llama", "llama-bpe", GgmlType::F32, llama3_extras},
                      RandomCase{"qwen2_f32", "qwen2", "qwen2", GgmlType::F32},
                      RandomCase{"qwen2_q8_0", "qwen2", "qwen2", GgmlType::Q8_0},
                      RandomCase{"phi3_f32", "phi3", "phi-3", GgmlType::F32},
                      RandomCase{"phi3_q8_0", "phi3", "phi-3", GgmlType::Q8_0},
                      RandomCase{"phi3_longrope_short_f32", "phi3", "phi-3", GgmlType::F32, phi3_longrope_short},
                      RandomCase{"phi3_longrope_long_f32", "phi3", "phi-3", GgmlType::F32, phi3_longrope_long},
                      RandomCase{"gemma2_f32", "gemma2", "llama-spm", GgmlType::F32},
                      RandomCase{"gemma2_q8_0", "gemma2", "llama-spm", GgmlType::Q8_0},
                      RandomCase{"gemma2_window_caps_f32", "gemma2", "llama-spm", GgmlType::F32, gemma2_window_caps},
                      RandomCase{"gemma3_f32", "gemma3", "llama-spm", GgmlType::F32},
                      RandomCase{"gemma3_window_f32", "gemma3", "llama-spm", GgmlType::F32, gemma3_window},
                      RandomCase{"gemma3_window_q8_0", "gemma3", "llama-spm", GgmlType::Q8_0, gemma3_window}),
    [](const ::testing::TestParamInfo<RandomCase>& info) { return std::string(info.param.name); });

TEST(PeerLogitsShipped, AgreeWithLlamaCpp) {
  if (!std::filesystem::exists(kShippedModel)) GTEST_SKIP() << kShippedModel << " is not there yet";
  const auto file = GgufFile::open(kShippedModel);
  const bool all_f32 = std::all_of(file.tensors().begin(), file.tensors().end(),
                                   [](const GgufTensor& t) { return t.type == GgmlType::F32; });
  expect_logits_agree(kShippedModel, all_f32 ? Criterion::exact_f32 : Criterion::kl);
}

}  // namespace
}  // namespace saycan::lm
