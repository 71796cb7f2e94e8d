// The tokenizers on small vocabularies the tests write themselves: BOS, continuations,
// special tokens, byte fallback, invalid UTF-8, decoding, and the refusal of metadata we
// cannot tokenize with. (tokenizer_vectors_test.cpp holds them against llama.cpp.)
#include "lm/tokenizer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "gguf_writer.hpp"
#include "lm/byte_level.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "lm/pre_tokenizer.hpp"
#include "lm/utf8.hpp"

namespace saycan::lm {
namespace {

using test::GgufWriter;
using ::testing::AllOf;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

constexpr std::int32_t kNormal = 1, kUnknown = 2, kControl = 3, kUserDefined = 4, kByte = 6;

// A GGUF file kept in memory for as long as the tokenizer reads it.
struct VocabFile {
  std::vector<std::uint8_t> bytes;
  GgufFile file;

  explicit VocabFile(const GgufWriter& writer)
      : bytes(writer.bytes()), file(GgufFile::from_bytes(test::as_span(bytes), "vocab.gguf")) {}
  Tokenizer tokenizer() const { return Tokenizer::from_gguf(file); }
};

// SentencePiece: <unk> <s> </s>, the 256 byte tokens, then pieces whose scores make
// "▁ab" one token (▁a merges first, then ▁a + b).
struct Spm {
  static constexpr Token kBos = 1, kEos = 2, kSpace = 259, kA = 260, kB = 261, kSpaceA = 262, kAB = 263, kSpaceAB = 264,
                         kUser = 265;
  static Token byte(unsigned b) { return static_cast<Token>(3 + b); }

  static GgufWriter writer(bool add_bos = true) {
    std::vector<std::string> tokens = {"<unk>", "<s>", "</s>"};
    std::vector<float> scores = {0, 0, 0};
    std::vector<std::int32_t> types = {kUnknown, kControl, kControl};
    static constexpr char kHex[] = "0123456789ABCDEF";
    for (unsigned b = 0; b < 256; ++b) {
      tokens.push_back(std::string("<0x") + kHex[b >> 4] + kHex[b & 15] + ">");
      scores.push_back(0);
      types.push_back(kByte);
    }
    for (const auto& [text, score] : std::vector<std::pair<std::string, float>>{
             {"▁", -1}, {"a", -2}, {"b", -2}, {"▁a", -3}, {"ab", -4}, {"▁ab", -1}}) {
      tokens.push_back(text);
      scores.push_back(score);
      types.push_back(kNormal);
    }
    tokens.push_back("<user>");
    scores.push_back(0);
    types.push_back(kUserDefined);
    GgufWriter w;
    w.add_string("general.architecture", "llama");
    w.add_string("tokenizer.ggml.model", "llama");
    w.add_string_array("tokenizer.ggml.tokens", tokens);
    w.add_array<float>("tokenizer.ggml.scores", scores);
    w.add_array<std::int32_t>("tokenizer.ggml.token_type", types);
    w.add<bool>("tokenizer.ggml.add_bos_token", add_bos);
    return w;
  }
};

// Byte-level BPE: the 256 byte characters (id = byte), then merges that build "Ġpick".
struct Bpe {
  static constexpr Token kSpaceP = 256, kIC = 257, kSpacePic = 258, kSpacePick = 259, kEndOfText = 260, kUser = 261;
  static Token byte(char c) { return static_cast<unsigned char>(c); }

  static GgufWriter writer(const std::string& pre = "gpt-2") {
    std::vector<std::string> tokens;
    std::vector<std::int32_t> types;
    for (unsigned b = 0; b < 256; ++b) {
      std::string text;
      append_utf8(text, byte_to_codepoint(static_cast<std::uint8_t>(b)));
      tokens.push_back(text);
      types.push_back(kNormal);
    }
    for (const char* text : {"Ġp", "ic", "Ġpic", "Ġpick"}) {
      tokens.push_back(text);
      types.push_back(kNormal);
    }
    tokens.push_back("<|endoftext|>");
    types.push_back(kControl);
    tokens.push_back("<|user|>");
    types.push_back(kUserDefined);
    GgufWriter w;
    w.add_string("general.architecture", "gpt2");
    w.add_string("tokenizer.ggml.model", "gpt2");
    w.add_string("tokenizer.ggml.pre", pre);
    w.add_string_array("tokenizer.ggml.tokens", tokens);
    w.add_array<std::int32_t>("tokenizer.ggml.token_type", types);
    w.add_string_array("tokenizer.ggml.merges", {"Ġ p", "i c", "Ġp ic", "Ġpic k"});
    w.add<std::uint32_t>("tokenizer.ggml.bos_token_id", kEndOfText);
    w.add<std::uint32_t>("tokenizer.ggml.eos_token_id", kEndOfText);
    return w;
  }
};

TEST(SpmTokenizer, MergesByScoreWithASpaceInFront) {
  const VocabFile f(Spm::writer());
  const Tokenizer t = f.tokenizer();
  EXPECT_EQ(t.size(), 266u);
  EXPECT_THAT(t.encode("ab"), ElementsAre(Spm::kSpaceAB));
  EXPECT_THAT(t.encode(" ab a"), ElementsAre(Spm::kSpace, Spm::kSpaceAB, Spm::kSpaceA));
  EXPECT_TRUE(t.encode("").empty());
}

TEST(SpmTokenizer, BosOnlyWhenAskedAndTheVocabularyAddsIt) {
  const VocabFile adds(Spm::writer(true));
  const Tokenizer t = adds.tokenizer();
  EXPECT_EQ(t.bos(), Spm::kBos);
  EXPECT_EQ(t.eos(), Spm::kEos);
  EXPECT_TRUE(t.adds_bos());
  EXPECT_THAT(t.encode("ab", true), ElementsAre(Spm::kBos, Spm::kSpaceAB));
  EXPECT_THAT(t.encode("", true), ElementsAre(Spm::kBos));
  const VocabFile does_not(Spm::writer(false));
  EXPECT_FALSE(does_not.tokenizer().adds_bos());
  EXPECT_THAT(does_not.tokenizer().encode("ab", true), ElementsAre(Spm::kSpaceAB));
}

TEST(SpmTokenizer, ContinuationHasNoAddedSpace) {
  const VocabFile f(Spm::writer());
  const Tokenizer t = f.tokenizer();
  EXPECT_THAT(t.encode_continuation(" ab"), ElementsAre(Spm::kSpaceAB));
  EXPECT_THAT(t.encode_continuation("ab"), ElementsAre(Spm::kAB));
  EXPECT_EQ(t.encode_continuation(" ab a"), (std::vector<Token>{Spm::kSpaceAB, Spm::kSpaceA}));
}

TEST(SpmTokenizer, SpellsWhatIsNoTokenInBytes) {
  const VocabFile f(Spm::writer());
  const Tokenizer t = f.tokenizer();
  EXPECT_THAT(t.encode("a\xff"), ElementsAre(Spm::kSpaceA, Spm::byte(0xFF)));                       // invalid UTF-8
  EXPECT_THAT(t.encode("a\xe2\x82"), ElementsAre(Spm::kSpaceA, Spm::byte(0xE2), Spm::byte(0x82)));  // cut short
  EXPECT_THAT(t.encode("\xc3\xa4"), ElementsAre(Spm::kSpace, Spm::byte(0xC3), Spm::byte(0xA4)));    // ä
}

TEST(SpmTokenizer, SpecialTokens) {
  const VocabFile f(Spm::writer());
  const Tokenizer t = f.tokenizer();
  // A control token in the text is that token only when parsing special tokens; the text
  // after it gets SentencePiece's leading space again.
  EXPECT_THAT(t.encode("<s>ab", false, true), ElementsAre(Spm::kBos, Spm::kSpaceAB));
  EXPECT_THAT(t.encode("<s>ab"), Not(Contains(Spm::kBos)));
  // A user-defined token always is.
  EXPECT_THAT(t.encode("ab<user>ab"), ElementsAre(Spm::kSpaceAB, Spm::kUser, Spm::kSpaceAB));
}

TEST(SpmTokenizer, DecodesBackToTheText) {
  const VocabFile f(Spm::writer());
  const Tokenizer t = f.tokenizer();
  for (const std::string text : {"ab", " ab a", "a\xff", "\xc3\xa4 b"}) {
    EXPECT_EQ(t.decode(t.encode(text)), text);
  }
  EXPECT_EQ(t.decode(t.encode("ab<user>ab")), "ab<user> ab") << "the space SentencePiece puts after a special token";
  EXPECT_EQ(t.decode(t.encode("ab", true)), " ab") << "llama.cpp keeps the space after BOS";
  EXPECT_EQ(t.decode(t.encode_continuation(" ab")), "ab");
  EXPECT_EQ(t.decode(std::vector<Token>{Spm::kBos, Spm::kEos}), "");
  EXPECT_THROW(t.decode(std::vector<Token>{266}), std::out_of_range);
  EXPECT_THROW(t.decode(std::vector<Token>{-1}), std::out_of_range);
}

TEST(BpeTokenizer, MergesByRankWithinWords) {
  const VocabFile f(Bpe::writer());
  const Tokenizer t = f.tokenizer();
  EXPECT_THAT(t.encode(" pick"), ElementsAre(Bpe::kSpacePick));
  EXPECT_THAT(t.encode(" pic pi"), ElementsAre(Bpe::kSpacePic, Bpe::kSpaceP, Bpe::byte('i')));
  EXPECT_THAT(t.encode("pick"), ElementsAre(Bpe::byte('p'), Bpe::kIC, Bpe::byte('k')));
  EXPECT_EQ(t.encode_continuation(" pick pick"), t.encode(" pick pick"));
}

TEST(BpeTokenizer, BosOnlyWhereTheVocabularyAddsIt) {
  const VocabFile gpt2(Bpe::writer("gpt-2"));
  EXPECT_EQ(gpt2.tokenizer().bos(), Bpe::kEndOfText);
  EXPECT_FALSE(gpt2.tokenizer().adds_bos());
  EXPECT_THAT(gpt2.tokenizer().encode(" pick", true), ElementsAre(Bpe::kSpacePick));
  // LLaMA 3's pre-tokenizer implies a BOS.
  const VocabFile llama3(Bpe::writer("llama-bpe"));
  EXPECT_TRUE(llama3.tokenizer().adds_bos());
  EXPECT_THAT(llama3.tokenizer().encode(" pick", true), ElementsAre(Bpe::kEndOfText, Bpe::kSpacePick));
}

TEST(BpeTokenizer, InvalidUtf8IsTheReplacementCharacter) {
  const VocabFile f(Bpe::writer());
  const Tokenizer t = f.tokenizer();
  // U+FFFD is EF BF BD; each byte is one character of the byte alphabet.
  EXPECT_THAT(t.encode("\xff"), ElementsAre(0xEF, 0xBF, 0xBD));
  EXPECT_THAT(t.encode("a\xc3"), ElementsAre('a', 0xEF, 0xBF, 0xBD));
  // Four bytes that would decode past U+10FFFF (where llama.cpp throws) are four invalid ones.
  EXPECT_EQ(t.encode("\xf7\xbf\xbf\xbf").size(), 12u);
  EXPECT_EQ(t.encode("\xf4\x90\x80\x80").size(), 12u);
  EXPECT_EQ(t.decode(t.encode("a\xff")), "a\xef\xbf\xbd");
}

TEST(BpeTokenizer, SpecialTokens) {
  const VocabFile f(Bpe::writer());
  const Tokenizer t = f.tokenizer();
  EXPECT_THAT(t.encode("<|endoftext|> pick", false, true), ElementsAre(Bpe::kEndOfText, Bpe::kSpacePick));
  EXPECT_THAT(t.encode("<|endoftext|>"), Not(Contains(Bpe::kEndOfText)));
  EXPECT_THAT(t.encode(" pick<|user|> pick"), ElementsAre(Bpe::kSpacePick, Bpe::kUser, Bpe::kSpacePick));
  // Control tokens print nothing; user-defined ones their text.
  EXPECT_EQ(t.decode(t.encode("<|endoftext|> pick<|user|>", false, true)), " pick<|user|>");
}

TEST(BpeTokenizer, DecodesBytesAndCleansSpacesLikeLlamaCpp) {
  const VocabFile gpt2(Bpe::writer("gpt-2"));
  const Tokenizer t = gpt2.tokenizer();
  EXPECT_EQ(t.decode(t.encode(" pick up the äpple\n\tnow")), " pick up the äpple\n\tnow");
  // GPT-2's decoder drops the space before punctuation; Qwen2's does not.
  EXPECT_EQ(t.decode(t.encode("Hi , there . It 's")), "Hi, there. It's");
  const VocabFile qwen2(Bpe::writer("qwen2"));
  EXPECT_EQ(qwen2.tokenizer().decode(qwen2.tokenizer().encode("Hi , there . It 's")), "Hi , there . It 's");
}

TEST(TokenizerMetadata, RefusesWhatItCannotTokenize) {
  GgufWriter bert;
  bert.add_string("tokenizer.ggml.model", "bert");
  bert.add_string_array("tokenizer.ggml.tokens", {"a"});
  EXPECT_THAT([&] { VocabFile(bert).tokenizer(); },
              ThrowsMessage<GgufError>(HasSubstr(
                  "vocab.gguf: tokenizer.ggml.model: tokenizer 'bert' is not supported (supported: llama, gpt2)")));
  EXPECT_THAT([&] { VocabFile(Bpe::writer("falcon")).tokenizer(); },
              ThrowsMessage<GgufError>(AllOf(HasSubstr("tokenizer.ggml.pre: pre-tokenizer 'falcon'"),
                                             HasSubstr("llama-bpe"), HasSubstr("qwen2"), HasSubstr("smollm"))));

  GgufWriter no_merges;
  no_merges.add_string("tokenizer.ggml.model", "gpt2");
  no_merges.add_string_array("tokenizer.ggml.tokens", {"a", "b"});
  EXPECT_THAT([&] { VocabFile(no_merges).tokenizer(); },
              ThrowsMessage<GgufError>(HasSubstr("tokenizer.ggml.merges: missing metadata key")));

  GgufWriter repeated;
  repeated.add_string("tokenizer.ggml.model", "llama");
  repeated.add_string_array("tokenizer.ggml.tokens", {"a", "b", "a"});
  EXPECT_THAT([&] { VocabFile(repeated).tokenizer(); },
              ThrowsMessage<GgufError>(HasSubstr("token 2 'a' repeats token 0")));

  GgufWriter short_scores;
  short_scores.add_string("tokenizer.ggml.model", "llama");
  short_scores.add_string_array("tokenizer.ggml.tokens", {"a", "b", "c"});
  short_scores.add_array<float>("tokenizer.ggml.scores", {0.0f});
  EXPECT_THAT([&] { VocabFile(short_scores).tokenizer(); },
              ThrowsMessage<GgufError>(HasSubstr("tokenizer.ggml.scores: 1 values for 3 tokens")));
}

TEST(TokenizerMetadata, SpecialIdsOutsideTheVocabularyAreIgnored) {
  GgufWriter w;
  w.add_string("tokenizer.ggml.model", "llama");
  w.add_string_array("tokenizer.ggml.tokens", {"<unk>", "<s>"});  // the default EOS, 2, is no token
  w.add<std::uint32_t>("tokenizer.ggml.bos_token_id", 7);         // keeps the default, 1
  const VocabFile f(w);
  EXPECT_EQ(f.tokenizer().bos(), 1);
  EXPECT_EQ(f.tokenizer().eos(), std::nullopt);
}

// Pre-tokenizer splits, as llama.cpp's (checked against it on random text).
std::vector<std::string> words(std::string_view text, PreTokenizer kind) { return pre_tokenize(text, kind); }

TEST(PreTokenizer, SplitsAsTheModelsRegexes) {
  EXPECT_THAT(words("I'm  here 123!!", PreTokenizer::gpt2), ElementsAre("I", "'m", " ", " here", " 123", "!!"));
  EXPECT_THAT(words("Hello World 12345\n\n  x", PreTokenizer::llama3),
              ElementsAre("Hello", " World", " ", "123", "45", "\n\n", " ", " x"));
  EXPECT_THAT(words("We'VE 3.14", PreTokenizer::llama3), ElementsAre("We", "'VE", " ", "3", ".", "14"));
  EXPECT_THAT(words("We'VE 3.14", PreTokenizer::qwen2), ElementsAre("We", "'VE", " ", "3", ".", "1", "4"));
  EXPECT_THAT(words("price: $1234+5", PreTokenizer::starcoder),
              ElementsAre("price", ":", " $", "1", "2", "3", "4", "+", "5"));
  EXPECT_THAT(words("I'm 12345", PreTokenizer::bpe_default), ElementsAre("I", "'", "m", " ", "123", "45"));
  EXPECT_THAT(words("x\xffy", PreTokenizer::qwen2), ElementsAre("x", "\xef\xbf\xbdy"));
}

TEST(PreTokenizer, PresetsByName) {
  EXPECT_EQ(bpe_preset("smollm")->pre_tokenizer, PreTokenizer::starcoder);
  EXPECT_EQ(bpe_preset("qwen2")->pre_tokenizer, PreTokenizer::qwen2);
  EXPECT_TRUE(bpe_preset("llama-bpe")->ignore_merges);
  EXPECT_EQ(bpe_preset("")->pre_tokenizer, PreTokenizer::bpe_default);
  EXPECT_FALSE(bpe_preset("falcon").has_value());
}

}  // namespace
}  // namespace saycan::lm
