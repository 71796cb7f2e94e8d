// Our logits against llama.cpp's (the llama_peer program) for the same tokens, on random-weight
// models of the Llama and Qwen2 layouts with real vocabularies from ../shared, and on the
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

enum class Criterion { exact_f32, kl };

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

  double worst_relative = 0.0, kl_sum = 0.0, kl_max = 0.0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    ASSERT_EQ(peer[i].size(), n_vocab) << "position " << i;
    const std::span<const float> row(ours.data() + i * n_vocab, n_vocab);
    if (criterion == Criterion::exact_f32) {
      float largest = 0.0f, diff = 0.0f;
      for (std::size_t v = 0; v < n_vocab; ++v) {
        largest = std::max(largest, std::abs(peer[i][v]));
        diff = std::max(diff, std::abs(peer[i][v] - row[v]));
      }
      worst_relative = std::max(worst_relative, static_cast<double>(diff / largest));
      EXPECT_LE(diff, 1e-4f * largest) << "position " << i << " (token " << tokens[i] << ")";
      const auto argmax = [](std::span<const float> r) { return std::max_element(r.begin(), r.end()) - r.begin(); };
      EXPECT_EQ(argmax(row), argmax(peer[i])) << "position " << i;
    } else {
      const double kl = test::kl_divergence(peer[i], row);
      kl_sum += kl;
      kl_max = std::max(kl_max, kl);
    }
  }
  if (criterion == Criterion::exact_f32) {
    std::cout << "  " << tokens.size() << " positions; largest difference " << worst_relative
              << " of the largest logit\n";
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
  // Llama 3's extras: its own output matrix, frequency factors and linear RoPE scaling.
  bool llama3_extras = false;
};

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
  if (c.llama3_extras) {
    spec.tied_output = false;
    spec.rope_freqs = true;
    spec.rope_scaling_factor = 2.0f;
    spec.rope_freq_base = 500000.0f;
  }
  const auto model = test::make_random_model(spec);
  const saycan::test::TempDir dir;
  const auto file = dir / "random.gguf";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(model.bytes.data()), static_cast<std::streamsize>(model.bytes.size()));
  expect_logits_agree(file, c.type == GgmlType::F32 ? Criterion::exact_f32 : Criterion::kl);
}

INSTANTIATE_TEST_SUITE_P(RandomWeights, PeerLogits,
                         ::testing::Values(RandomCase{"llama_spm_f32", "llama", "llama-spm", GgmlType::F32},
                                           RandomCase{"llama_spm_q8_0", "llama", "llama-spm", GgmlType::Q8_0},
                                           RandomCase{"llama3_f32", "llama", "llama-bpe", GgmlType::F32, true},
                                           RandomCase{"qwen2_f32", "qwen2", "qwen2", GgmlType::F32},
                                           RandomCase{"qwen2_q8_0", "qwen2", "qwen2", GgmlType::Q8_0}),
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
