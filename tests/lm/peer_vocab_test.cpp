// The reader against real GGUF files: llama.cpp's tokenizer-only vocab files in ../shared.
#include <gtest/gtest.h>

#include <filesystem>

#include "lm/gguf_file.hpp"

namespace saycan::lm {
namespace {

const std::filesystem::path kVocabDir = std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab";

class PeerVocab : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
      GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                   << " (../shared beside the checkout), which is absent here";
    }
  }
};

TEST_P(PeerVocab, ReadsTokenizerMetadata) {
  const auto path = kVocabDir / (std::string("ggml-vocab-") + GetParam() + ".gguf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing from the shared folder";
  const GgufFile f = GgufFile::open(path);
  EXPECT_TRUE(f.version() == 2 || f.version() == 3);
  const std::string_view model = f.get<std::string_view>("tokenizer.ggml.model");
  const bool spm = std::string_view(GetParam()) == "llama-spm" || std::string_view(GetParam()) == "phi-3";
  EXPECT_EQ(model, spm ? "llama" : "gpt2");
  const auto tokens = f.get_array<std::string_view>("tokenizer.ggml.tokens");
  EXPECT_GT(tokens.size(), 1000u);
  const std::string arch(f.get<std::string_view>("general.architecture"));
  const std::string vocab_size_key = arch + ".vocab_size";
  if (f.has(vocab_size_key)) {
    EXPECT_EQ(static_cast<std::uint64_t>(f.get_integer(vocab_size_key)), tokens.size()) << vocab_size_key;
  }
  EXPECT_FALSE(f.get<std::string_view>("tokenizer.ggml.pre").empty());
  EXPECT_TRUE(f.tensors().empty());  // tokenizer-only files
  // Per-token arrays, when present, match the vocabulary.
  if (f.has("tokenizer.ggml.token_type")) {
    EXPECT_EQ(f.get_array<std::int32_t>("tokenizer.ggml.token_type").size(), tokens.size());
  }
  if (f.has("tokenizer.ggml.scores")) {
    EXPECT_EQ(f.get_array<float>("tokenizer.ggml.scores").size(), tokens.size());
  }
  if (!spm) {
    EXPECT_GT(f.get_array<std::string_view>("tokenizer.ggml.merges").size(), 1000u);
  }
  const std::int64_t bos = f.get_integer("tokenizer.ggml.bos_token_id");
  EXPECT_GE(bos, 0);
  EXPECT_LT(static_cast<std::uint64_t>(bos), tokens.size());
  if (std::string_view(GetParam()) == "llama-spm") {
    EXPECT_EQ(tokens.size(), 32000u);
    EXPECT_EQ(tokens[1], "<s>");
    EXPECT_EQ(bos, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Gguf, PeerVocab, ::testing::Values("llama-spm", "phi-3", "gpt-2", "llama-bpe", "qwen2"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace saycan::lm
