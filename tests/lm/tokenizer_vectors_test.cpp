// The tokenizers against llama.cpp's own test vectors: for each vocab file in ../shared, every
// input of X.gguf.inp must give exactly the ids on its line of X.gguf.out (llama.cpp's
// test-tokenizer-0 tokenizes without BOS and without parsing special tokens).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lm/gguf_file.hpp"
#include "lm/tokenizer.hpp"

namespace saycan::lm {
namespace {

const std::filesystem::path kVocabDir = std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab";

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

struct Vector {
  std::string input;
  std::vector<Token> expected;
};

// The format of ../shared/peer/README.md.
std::vector<Vector> read_vectors(const std::filesystem::path& gguf) {
  const std::string inputs = read_file(gguf.string() + ".inp");
  const std::string outputs = read_file(gguf.string() + ".out");
  const std::string separator = "\n__ggml_vocab_test__\n";
  std::vector<Vector> vectors;
  for (std::size_t at = 0; at < inputs.size();) {
    const std::size_t next = inputs.find(separator, at);
    vectors.push_back({inputs.substr(at, next == std::string::npos ? std::string::npos : next - at), {}});
    if (next == std::string::npos) break;
    at = next + separator.size();
  }
  std::istringstream lines(outputs);
  std::size_t i = 0;
  for (std::string line; std::getline(lines, line); ++i) {
    if (i >= vectors.size()) throw std::runtime_error(gguf.string() + ".out has more lines than inputs");
    std::istringstream ids(line);
    for (Token id; ids >> id;) vectors[i].expected.push_back(id);
  }
  if (i != vectors.size()) throw std::runtime_error(gguf.string() + ".out has fewer lines than inputs");
  return vectors;
}

std::string ids_text(const std::vector<Token>& ids) {
  std::string text;
  for (const Token id : ids) {
    if (!text.empty()) text += ' ';
    text += std::to_string(id);
  }
  return text;
}

std::filesystem::path vocab_path(std::string_view name) {
  return kVocabDir / ("ggml-vocab-" + std::string(name) + ".gguf");
}

class SharedVocab : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
      GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                   << " (../shared beside the checkout), which is absent here";
    }
  }
};

class TokenizerVectors : public SharedVocab, public ::testing::WithParamInterface<const char*> {};

TEST_P(TokenizerVectors, MatchLlamaCpp) {
  const auto path = vocab_path(GetParam());
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing from the shared folder";
  const GgufFile file = GgufFile::open(path);
  const Tokenizer tokenizer = Tokenizer::from_gguf(file);
  const std::vector<Vector> vectors = read_vectors(path);
  ASSERT_GT(vectors.size(), 10u);
  std::size_t matching = 0;
  for (const Vector& v : vectors) {
    const std::vector<Token> got = tokenizer.encode(v.input);
    if (got == v.expected) {
      ++matching;
    } else {
      ADD_FAILURE() << "input '" << v.input << "'\n  llama.cpp: " << ids_text(v.expected)
                    << "\n  ours:      " << ids_text(got);
    }
  }
  std::cout << "[ vectors  ] " << GetParam() << ": " << matching << " of " << vectors.size() << " match\n";
  EXPECT_EQ(matching, vectors.size());
}

INSTANTIATE_TEST_SUITE_P(Gguf, TokenizerVectors, ::testing::Values("llama-spm", "phi-3", "gpt-2", "llama-bpe", "qwen2"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// Without GPT-2's clean-up of spaces before punctuation, decoding gives every input back.
TEST_F(SharedVocab, DecodeGivesTheInputsBack) {
  for (const char* name : {"llama-spm", "phi-3", "qwen2"}) {
    const GgufFile file = GgufFile::open(vocab_path(name));
    const Tokenizer tokenizer = Tokenizer::from_gguf(file);
    for (const Vector& v : read_vectors(vocab_path(name))) {
      EXPECT_EQ(tokenizer.decode(tokenizer.encode(v.input)), v.input) << name;
    }
  }
}

// What the planner relies on: a skill after the prompt is the same tokens as on its own,
// less SentencePiece's leading space.
TEST_F(SharedVocab, ContinuationsAreTheWordsWithTheirSpaces) {
  const GgufFile spm_file = GgufFile::open(vocab_path("llama-spm"));
  const Tokenizer spm = Tokenizer::from_gguf(spm_file);
  const std::vector<Token> skill = spm.encode_continuation(" pick up the apple");
  EXPECT_EQ(skill, spm.encode("pick up the apple"));
  ASSERT_FALSE(skill.empty());
  EXPECT_EQ(spm.vocabulary().text(skill.front()), "▁pick");
  EXPECT_EQ(spm.encode("Robot:", true).front(), 1);

  const GgufFile qwen_file = GgufFile::open(vocab_path("qwen2"));
  const Tokenizer qwen = Tokenizer::from_gguf(qwen_file);
  EXPECT_EQ(qwen.encode_continuation(" pick up the apple"), qwen.encode(" pick up the apple"));
  EXPECT_FALSE(qwen.adds_bos()) << "Qwen2 prompts start without BOS, as in llama.cpp";
  EXPECT_EQ(qwen.vocabulary().text(qwen.encode_continuation(" pick").front()), "Ġpick");
}

TEST_F(SharedVocab, ChatTokensOnlyWhenParsingSpecialTokens) {
  const GgufFile file = GgufFile::open(vocab_path("qwen2"));
  const Tokenizer qwen = Tokenizer::from_gguf(file);
  const std::vector<Token> parsed = qwen.encode("<|im_start|>user\nhi<|im_end|>", false, true);
  ASSERT_EQ(parsed.size(), 5u);
  EXPECT_EQ(parsed.front(), 151644);
  EXPECT_EQ(parsed.back(), 151645);
  const std::vector<Token> plain = qwen.encode("<|im_start|>user\nhi<|im_end|>");
  EXPECT_GT(plain.size(), 5u);
  EXPECT_EQ(qwen.decode(plain), "<|im_start|>user\nhi<|im_end|>");
}

}  // namespace
}  // namespace saycan::lm
