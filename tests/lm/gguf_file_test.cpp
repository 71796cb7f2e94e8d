// Files the writer builds, read back: every metadata type, v2 and v3, alignment, tensor infos.
#include "lm/gguf_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gguf_writer.hpp"
#include "lm/gguf_error.hpp"

namespace saycan::lm {
namespace {

using test::GgufWriter;
using ::testing::HasSubstr;

// Every scalar type at an edge of its range, a string, arrays of each kind.
GgufWriter writer_with_every_type(std::uint32_t version) {
  GgufWriter w(version);
  w.add<std::uint8_t>("t.u8", 255);
  w.add<std::int8_t>("t.i8", -128);
  w.add<std::uint16_t>("t.u16", 65535);
  w.add<std::int16_t>("t.i16", -32768);
  w.add<std::uint32_t>("t.u32", 4000000000u);
  w.add<std::int32_t>("t.i32", -2000000000);
  w.add<float>("t.f32", 1.5f);
  w.add<bool>("t.bool", true);
  w.add<std::uint64_t>("t.u64", 18000000000000000000ull);
  w.add<std::int64_t>("t.i64", -9000000000000000000ll);
  w.add<double>("t.f64", -0.125);
  w.add_string("t.string", "héllo\nworld");
  w.add_string("t.empty", "");
  w.add_array<std::int32_t>("t.i32s", {1, -2, 3});
  w.add_array<float>("t.f32s", {0.5f, -1.0f});
  w.add_array<bool>("t.bools", {true, false, true});
  w.add_array<std::uint8_t>("t.u8s", {});
  w.add_string_array("t.strings", {"a", "", "ccc"});
  w.add_nested_string_array("t.nested", {{"x", "y"}, {}, {"z"}});
  return w;
}

class EveryVersion : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(EveryVersion, ReadsEveryMetadataType) {
  const auto bytes = writer_with_every_type(GetParam()).bytes();
  const GgufFile f = GgufFile::from_bytes(test::as_span(bytes), "every.gguf");
  EXPECT_EQ(f.version(), GetParam());
  EXPECT_EQ(f.metadata().size(), 19u);
  EXPECT_EQ(f.metadata().front().key, "t.u8");
  EXPECT_EQ(f.get<std::uint8_t>("t.u8"), 255);
  EXPECT_EQ(f.get<std::int8_t>("t.i8"), -128);
  EXPECT_EQ(f.get<std::uint16_t>("t.u16"), 65535);
  EXPECT_EQ(f.get<std::int16_t>("t.i16"), -32768);
  EXPECT_EQ(f.get<std::uint32_t>("t.u32"), 4000000000u);
  EXPECT_EQ(f.get<std::int32_t>("t.i32"), -2000000000);
  EXPECT_EQ(f.get<float>("t.f32"), 1.5f);
  EXPECT_TRUE(f.get<bool>("t.bool"));
  EXPECT_EQ(f.get<std::uint64_t>("t.u64"), 18000000000000000000ull);
  EXPECT_EQ(f.get<std::int64_t>("t.i64"), -9000000000000000000ll);
  EXPECT_EQ(f.get<double>("t.f64"), -0.125);
  EXPECT_EQ(f.get<std::string_view>("t.string"), "héllo\nworld");
  EXPECT_EQ(f.get<std::string_view>("t.empty"), "");
  EXPECT_EQ(f.get_array<std::int32_t>("t.i32s"), (std::vector<std::int32_t>{1, -2, 3}));
  EXPECT_EQ(f.get_array<float>("t.f32s"), (std::vector<float>{0.5f, -1.0f}));
  EXPECT_EQ(f.get_array<bool>("t.bools"), (std::vector<bool>{true, false, true}));
  EXPECT_TRUE(f.get_array<std::uint8_t>("t.u8s").empty());
  EXPECT_EQ(f.get_array<std::string_view>("t.strings"), (std::vector<std::string_view>{"a", "", "ccc"}));
  const GgufArray& nested = f.get_raw_array("t.nested");
  ASSERT_EQ(nested.element_type, GgufValueType::Array);
  ASSERT_EQ(nested.arrays.size(), 3u);
  EXPECT_EQ(nested.arrays[0].strings, (std::vector<std::string_view>{"x", "y"}));
  EXPECT_TRUE(nested.arrays[1].strings.empty());
  EXPECT_EQ(nested.arrays[2].strings, (std::vector<std::string_view>{"z"}));
  EXPECT_EQ(f.value("t.nested").description(), "an array of arrays of strings");
  EXPECT_TRUE(f.tensors().empty());
}

INSTANTIATE_TEST_SUITE_P(Gguf, EveryVersion, ::testing::Values(2u, 3u));

TEST(GgufFile, TypeMismatchNamesKeyExpectedAndFound) {
  GgufWriter w;
  w.add<std::uint32_t>("tokenizer.ggml.tokens", 7);
  w.add_array<std::int32_t>("ids", {1});
  const auto bytes = w.bytes();
  const GgufFile f = GgufFile::from_bytes(test::as_span(bytes), "m.gguf");
  try {
    f.get_array<std::string_view>("tokenizer.ggml.tokens");
    FAIL() << "no error";
  } catch (const GgufError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tokenizer.ggml.tokens: expected an array of strings, found uint32"));
    EXPECT_THAT(e.what(), HasSubstr("m.gguf"));
  }
  EXPECT_THAT([&] { f.get<std::string_view>("ids"); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("ids: expected string, found an array of int32")));
  EXPECT_THAT([&] { f.get_array<std::uint32_t>("ids"); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("expected an array of uint32, found an array of int32")));
  EXPECT_THAT([&] { f.get<std::int32_t>("tokenizer.ggml.tokens"); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("expected int32, found uint32")));
}

TEST(GgufFile, MissingKey) {
  const auto bytes = GgufWriter().bytes();
  const GgufFile f = GgufFile::from_bytes(test::as_span(bytes), "m.gguf");
  EXPECT_FALSE(f.has("general.name"));
  EXPECT_EQ(f.find("general.name"), nullptr);
  EXPECT_EQ(f.get_optional<std::string_view>("general.name"), std::nullopt);
  EXPECT_THAT([&] { f.get<std::string_view>("general.name"); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("m.gguf: general.name: missing metadata key")));
}

TEST(GgufFile, GetIntegerAcceptsAnyWidth) {
  GgufWriter w;
  w.add<std::uint32_t>("a", 7);
  w.add<std::int8_t>("b", -3);
  w.add<std::uint64_t>("c", std::numeric_limits<std::uint64_t>::max());
  w.add<float>("d", 1.0f);
  const auto bytes = w.bytes();
  const GgufFile f = GgufFile::from_bytes(test::as_span(bytes), "m.gguf");
  EXPECT_EQ(f.get_integer("a"), 7);
  EXPECT_EQ(f.get_integer("b"), -3);
  EXPECT_THAT([&] { f.get_integer("c"); }, ::testing::ThrowsMessage<GgufError>(HasSubstr("does not fit int64")));
  EXPECT_THAT([&] { f.get_integer("d"); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("d: expected an integer, found float32")));
}

TEST(GgufFile, TensorInfosAndDataSpansWithDefaultAlignment) {
  GgufWriter w(2);
  std::vector<std::uint8_t> a(4 * 6, 0x11);  // f32 3×2
  std::vector<std::uint8_t> b(2 * 5, 0x22);  // f16 5
  w.add_tensor("a", {3, 2}, GgmlType::F32, a);
  w.add_tensor("b", {5}, GgmlType::F16, b);
  const auto bytes = w.bytes();
  const GgufFile f = GgufFile::from_bytes(test::as_span(bytes), "t.gguf");
  EXPECT_EQ(f.alignment(), 32u);
  EXPECT_EQ(f.data_offset() % 32, 0u);
  ASSERT_EQ(f.tensors().size(), 2u);
  const GgufTensor& ta = f.tensor("a");
  EXPECT_EQ(ta.n_dims, 2u);
  EXPECT_EQ(ta.dims, (std::array<std::uint64_t, 4>{3, 2, 1, 1}));
  EXPECT_EQ(ta.type, GgmlType::F32);
  EXPECT_EQ(ta.n_elements, 6u);
  EXPECT_EQ(ta.n_bytes, 24u);
  EXPECT_EQ(ta.offset, 0u);
  EXPECT_EQ(ta.n_rows(), 2u);
  EXPECT_EQ(ta.row_length(), 3u);
  EXPECT_EQ(ta.data.data(), test::as_span(bytes).data() + f.data_offset());
  const GgufTensor* tb = f.find_tensor("b");
  ASSERT_NE(tb, nullptr);
  EXPECT_EQ(tb->offset, 32u);
  EXPECT_EQ(tb->n_bytes, 10u);
  EXPECT_EQ(std::to_integer<int>(tb->data[0]), 0x22);
  EXPECT_EQ(f.find_tensor("c"), nullptr);
  EXPECT_THAT([&] { f.tensor("c"); }, ::testing::ThrowsMessage<GgufError>(HasSubstr("tensor 'c' not found")));
}

TEST(GgufFile, CustomAlignment) {
  GgufWriter w;
  w.set_alignment(64);
  w.add_tensor("a", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 1));
  w.add_tensor("b", {4}, GgmlType::F32, std::vector<std::uint8_t>(16, 2));
  const auto bytes = w.bytes();
  const GgufFile f = GgufFile::from_bytes(test::as_span(bytes), "t.gguf");
  EXPECT_EQ(f.alignment(), 64u);
  EXPECT_EQ(f.data_offset() % 64, 0u);
  EXPECT_EQ(f.tensor("b").offset, 64u);
  EXPECT_EQ(std::to_integer<int>(f.tensor("b").data[0]), 2);
}

TEST(GgufFile, OpensMappedFileFromDisk) {
  test::TempDir dir;
  const auto path = dir.write("disk.gguf", writer_with_every_type(3).bytes());
  GgufFile f = GgufFile::open(path);
  GgufFile moved = std::move(f);  // views into the map survive a move
  EXPECT_EQ(moved.get<std::string_view>("t.string"), "héllo\nworld");
  EXPECT_EQ(moved.source(), path.string());
}

}  // namespace
}  // namespace saycan::lm

namespace saycan::lm {
namespace {

// The fuzzer's seed corpus must stay valid files, or fuzzing starts from refusals only.
TEST(GgufFile, FuzzSeedsAreValidFilesWithEveryDequantisableType) {
  for (const char* name : {"seed_v2.gguf", "seed_v3.gguf"}) {
    const GgufFile f = GgufFile::open(std::filesystem::path(SAYCAN_LM_FUZZ_CORPUS_DIR) / name);
    EXPECT_EQ(f.get<std::string_view>("general.architecture"), "llama");
    for (const GgmlType type : {GgmlType::F32, GgmlType::BF16, GgmlType::Q8_0, GgmlType::Q4_0, GgmlType::Q4_K}) {
      bool found = false;
      for (const GgufTensor& t : f.tensors()) found = found || t.type == type;
      EXPECT_TRUE(found) << name << " lacks a " << ggml_type_name(type) << " tensor";
    }
  }
}

}  // namespace
}  // namespace saycan::lm
