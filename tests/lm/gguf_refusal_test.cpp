// Hostile and broken files: each is refused with a GgufError saying what and where, and
// none causes an out-of-bounds read (run under the asan preset to prove the latter).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gguf_writer.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"

namespace saycan::lm {
namespace {

using test::ByteSink;
using test::GgufWriter;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void parse(const std::vector<std::uint8_t>& bytes) { (void)GgufFile::from_bytes(test::as_span(bytes), "bad.gguf"); }

std::string refusal(const std::vector<std::uint8_t>& bytes) {
  try {
    parse(bytes);
  } catch (const GgufError& e) {
    return e.what();
  }
  ADD_FAILURE() << "file was accepted";
  return {};
}

ByteSink header(std::uint64_t tensors, std::uint64_t kvs, std::uint32_t version = 3) {
  ByteSink s;
  s.bytes = {'G', 'G', 'U', 'F'};
  s.put<std::uint32_t>(version);
  s.put<std::uint64_t>(tensors);
  s.put<std::uint64_t>(kvs);
  return s;
}

GgufWriter small_complete_file() {
  GgufWriter w;
  w.add_string("general.architecture", "llama");
  w.add<std::uint32_t>("n", 3);
  w.add_string_array("tokens", {"<s>", "a", "bc"});
  w.add_nested_string_array("nested", {{"q"}, {"r", "s"}});
  w.add_array<float>("scores", {0.f, -1.f, -2.f});
  w.add_tensor("w", {32, 2}, GgmlType::Q8_0, std::vector<std::uint8_t>(68, 1));
  w.add_tensor("v", {3}, GgmlType::F32, std::vector<std::uint8_t>(12, 0));
  return w;
}

TEST(GgufRefusal, BadMagic) {
  auto bytes = small_complete_file().bytes();
  bytes[0] = 'G';
  bytes[3] = 'X';
  EXPECT_THAT(refusal(bytes), HasSubstr("bad.gguf: header at byte 0: not a GGUF file: magic is \"GGUX\""));
}

TEST(GgufRefusal, UnknownVersions) {
  for (std::uint32_t version : {0u, 1u, 4u, 0xffffffffu}) {
    const auto bytes = header(0, 0, version).bytes;
    EXPECT_THAT(refusal(bytes),
                HasSubstr("unsupported GGUF version " + std::to_string(version) + " (supported: 2, 3)"));
  }
  EXPECT_THAT(refusal(header(0, 0, 0x03000000u).bytes), HasSubstr("big-endian"));
}

TEST(GgufRefusal, EveryTruncationIsRefused) {
  const auto whole = small_complete_file().bytes();
  ASSERT_NO_THROW(parse(whole));
  // The last tensor's data ends before the final padding; cutting only padding is legal.
  const GgufFile complete = GgufFile::from_bytes(test::as_span(whole), "whole.gguf");
  const GgufTensor& last = complete.tensors().back();
  const std::size_t needed = complete.data_offset() + last.offset + last.n_bytes;
  for (std::size_t n = 0; n < whole.size(); ++n) {
    const std::vector<std::uint8_t> prefix(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(n));
    if (n >= needed) {
      EXPECT_NO_THROW(parse(prefix)) << "prefix " << n;
    } else {
      EXPECT_THROW(parse(prefix), GgufError) << "prefix of " << n << " bytes";
    }
  }
}

TEST(GgufRefusal, TruncationMessageSaysWhereAndWhat) {
  const auto whole = small_complete_file().bytes();
  const std::vector<std::uint8_t> prefix(whole.begin(), whole.begin() + 20);
  EXPECT_THAT(refusal(prefix), HasSubstr("header at byte 16: metadata count needs 8 bytes but only 4 remain"));
}

TEST(GgufRefusal, StringLengthBeyondTheEnd) {
  ByteSink s = header(0, 1);
  s.put<std::uint64_t>(1000);  // key length
  s.bytes.insert(s.bytes.end(), 20, 'a');
  EXPECT_THAT(refusal(s.bytes),
              HasSubstr("metadata entry #0 at byte 24: key has length 1000 but only 20 bytes remain"));

  GgufWriter w;
  w.add_raw("general.name", static_cast<std::uint32_t>(GgufValueType::String),
            {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f});
  EXPECT_THAT(refusal(w.bytes()), HasSubstr("metadata key 'general.name'"));
  EXPECT_THAT(refusal(w.bytes()), HasSubstr("string value has length 9223372036854775807"));
}

TEST(GgufRefusal, TensorDataBeyondTheEnd) {
  GgufWriter w;
  w.add_tensor("big", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 0), 1u << 20);
  EXPECT_THAT(refusal(w.bytes()), HasSubstr("tensor 'big' at byte 24: data [1048576, +16) extends past the end"));

  // Offset near 2^64: offset + size must not wrap around.
  GgufWriter wrap;
  wrap.add_tensor("wrap", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 0), 0xffffffffffffffe0ull);
  EXPECT_THAT(refusal(wrap.bytes()), HasSubstr("tensor 'wrap'"));

  // Dims claim more data than the file holds.
  GgufWriter large;
  large.add_tensor("large", {1024, 1024}, GgmlType::F32, std::vector<std::uint8_t>(64, 0));
  EXPECT_THAT(refusal(large.bytes()), HasSubstr("tensor 'large' at byte 24: data [0, +4194304) extends past"));
}

TEST(GgufRefusal, MisalignedTensorOffset) {
  GgufWriter w;
  w.add_tensor("a", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 0), 4);
  EXPECT_THAT(refusal(w.bytes()),
              HasSubstr("tensor 'a' at byte 24: data offset 4 is not a multiple of the alignment 32"));
}

TEST(GgufRefusal, HugeCounts) {
  EXPECT_THAT(refusal(header(0, 1ull << 60).bytes),
              HasSubstr("header at byte 16: metadata count 1152921504606846976 is more than the file can hold"));
  EXPECT_THAT(refusal(header(1ull << 62, 0).bytes),
              HasSubstr("header at byte 8: tensor count 4611686018427387904 is more than the file can hold"));
  // Limits hold even when the file is large enough.
  GgufLimits tight;
  tight.max_metadata = 1;
  const auto two_keys = [] {
    GgufWriter w;
    w.add<std::uint8_t>("a", 1);
    w.add<std::uint8_t>("b", 2);
    return w.bytes();
  }();
  EXPECT_THROW((void)GgufFile::from_bytes(test::as_span(two_keys), "x", tight), GgufError);

  ByteSink array_count;
  array_count.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::String));
  array_count.put<std::uint64_t>(1ull << 40);
  GgufWriter w;
  w.add_raw("tokenizer.ggml.tokens", static_cast<std::uint32_t>(GgufValueType::Array), array_count.bytes);
  EXPECT_THAT(
      refusal(w.bytes()),
      HasSubstr("metadata key 'tokenizer.ggml.tokens' at byte 61: array of 1099511627776 string elements cannot fit"));
}

TEST(GgufRefusal, UnknownValueAndTensorTypes) {
  GgufWriter w;
  w.add_raw("k", 13, {0});
  EXPECT_THAT(refusal(w.bytes()), HasSubstr("metadata key 'k' at byte 33: unknown value type id 13"));

  ByteSink array;
  array.put<std::uint32_t>(99);
  array.put<std::uint64_t>(0);
  GgufWriter wa;
  wa.add_raw("k", static_cast<std::uint32_t>(GgufValueType::Array), array.bytes);
  EXPECT_THAT(refusal(wa.bytes()), HasSubstr("unknown value type id 99"));

  GgufWriter wt;
  wt.add_tensor_raw_type("t", {4}, 4, std::vector<std::uint8_t>(16, 0));  // id 4 was Q4_2, retired
  EXPECT_THAT(refusal(wt.bytes()), HasSubstr("tensor 't' at byte 45: unknown tensor type id 4"));
}

TEST(GgufRefusal, BadTensorShapes) {
  GgufWriter five;
  five.add_tensor("t", {1, 1, 1, 1, 1}, GgmlType::F32, std::vector<std::uint8_t>(4, 0));
  EXPECT_THAT(refusal(five.bytes()), HasSubstr("tensor 't' at byte 33: 5 dimensions (at most 4)"));

  GgufWriter overflow;
  overflow.add_tensor("t", {1ull << 32, 1ull << 32}, GgmlType::F32, {});
  EXPECT_THAT(refusal(overflow.bytes()), HasSubstr("element count overflows"));

  GgufWriter partial_block;
  partial_block.add_tensor("t", {48}, GgmlType::Q8_0, std::vector<std::uint8_t>(68, 0));
  EXPECT_THAT(refusal(partial_block.bytes()), HasSubstr("row length 48 is not a multiple of q8_0's block size 32"));
}

TEST(GgufRefusal, OverlappingTensorData) {
  GgufWriter same;
  same.add_tensor("a", {8}, GgmlType::F32, std::vector<std::uint8_t>(32, 0));
  same.add_tensor("b", {8}, GgmlType::F32, std::vector<std::uint8_t>(32, 0), 0);
  EXPECT_THAT(refusal(same.bytes()), HasSubstr("tensor 'b' at byte 57: data [0, +32) overlaps tensor 'a' at [0, +32)"));

  // The later offset in the file overlaps the tail of the earlier, whatever order the infos have.
  GgufWriter tail;
  tail.add_tensor("late", {8}, GgmlType::F32, std::vector<std::uint8_t>(32, 0), 32);
  tail.add_tensor("early", {16}, GgmlType::F32, std::vector<std::uint8_t>(64, 0), 0);
  EXPECT_THAT(refusal(tail.bytes()),
              HasSubstr("tensor 'late' at byte 24: data [32, +32) overlaps tensor 'early' at [0, +64)"));

  // Adjacent data and empty tensors share no bytes.
  GgufWriter adjacent;
  adjacent.add_tensor("a", {8}, GgmlType::F32, std::vector<std::uint8_t>(32, 0));
  adjacent.add_tensor("b", {8}, GgmlType::F32, std::vector<std::uint8_t>(32, 0));
  adjacent.add_tensor("empty", {0}, GgmlType::F32, {}, 0);
  EXPECT_NO_THROW(parse(adjacent.bytes()));
}

TEST(GgufRefusal, DuplicatesAndBadAlignment) {
  GgufWriter keys;
  keys.add<std::uint8_t>("a", 1);
  keys.add<std::uint8_t>("a", 2);
  EXPECT_THAT(refusal(keys.bytes()), HasSubstr("metadata key 'a' at byte 38: duplicate key"));

  GgufWriter tensors;
  tensors.add_tensor("t", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 0));
  tensors.add_tensor("t", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 0));
  EXPECT_THAT(refusal(tensors.bytes()), HasSubstr("tensor 't' at byte 57: duplicate tensor name"));

  for (std::uint32_t alignment : {0u, 3u, 48u}) {
    GgufWriter w;
    w.add<std::uint32_t>("general.alignment", alignment);
    EXPECT_THAT(refusal(w.bytes()),
                HasSubstr("general.alignment: alignment " + std::to_string(alignment) + " is not a power of two"));
  }
  GgufWriter wrong_type;
  wrong_type.add<std::uint64_t>("general.alignment", 32);
  EXPECT_THAT(refusal(wrong_type.bytes()), HasSubstr("general.alignment: expected uint32, found uint64"));
}

TEST(GgufRefusal, NestingTooDeep) {
  ByteSink nested;
  for (int i = 0; i < 10; ++i) {
    nested.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::Array));
    nested.put<std::uint64_t>(1);
  }
  nested.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::Uint8));
  nested.put<std::uint64_t>(0);
  GgufWriter w;
  // Nested arrays carry no type of their own: each is just element type and count.
  w.add_raw("deep", static_cast<std::uint32_t>(GgufValueType::Array), nested.bytes);
  EXPECT_THAT(refusal(w.bytes()), HasSubstr("arrays nested deeper than 4"));
}

TEST(GgufRefusal, MissingEmptyAndDirectoryFiles) {
  test::TempDir dir;
  EXPECT_THAT([&] { GgufFile::open(dir.path() / "absent.gguf"); },
              ThrowsMessage<GgufError>(HasSubstr("absent.gguf: cannot open")));
  const auto empty = dir.write("empty.gguf", {});
  EXPECT_THAT(
      [&] { GgufFile::open(empty); },
      ThrowsMessage<GgufError>(HasSubstr("empty.gguf: header at byte 0: magic needs 4 bytes but only 0 remain")));
  EXPECT_THAT([&] { GgufFile::open(dir.path()); }, ThrowsMessage<GgufError>(HasSubstr("not a regular file")));
}

}  // namespace
}  // namespace saycan::lm
