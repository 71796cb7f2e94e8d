// Dequantisation of every type checked exactly against blocks packed here from chosen parts
// (block_packing.hpp), with scales chosen so every expected value is exact in float.
#include "lm/dequantize.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <map>
#include <stdexcept>

#include "block_packing.hpp"
#include "gguf_writer.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "lm/half_float.hpp"

namespace saycan::lm {
namespace {

using test::ByteSink;
using test::GgufWriter;
using ::testing::HasSubstr;

TEST(HalfFloat, RoundTripsAndEdgeCases) {
  EXPECT_EQ(fp16_to_float(0x3c00), 1.0f);
  EXPECT_EQ(fp16_to_float(0xc000), -2.0f);
  EXPECT_EQ(fp16_to_float(0x0001), 0x1p-24f);  // smallest subnormal
  EXPECT_EQ(fp16_to_float(0x7bff), 65504.0f);
  EXPECT_TRUE(std::isinf(fp16_to_float(0x7c00)));
  EXPECT_TRUE(std::isnan(fp16_to_float(0x7e00)));
  EXPECT_TRUE(std::signbit(fp16_to_float(0x8000)));
  for (std::uint32_t h = 0; h < 0x10000; ++h) {
    const float f = fp16_to_float(static_cast<std::uint16_t>(h));
    if (std::isnan(f)) continue;
    EXPECT_EQ(float_to_fp16(f), h) << h;
  }
  EXPECT_EQ(float_to_fp16(1.0f + 0x1p-11f), 0x3c00);  // a tie rounds to even
  EXPECT_EQ(float_to_fp16(1e6f), 0x7c00);
  EXPECT_EQ(bf16_to_float(0x3f80), 1.0f);
  EXPECT_EQ(float_to_bf16(-3.0f), 0xc040);
  EXPECT_EQ(float_to_bf16(1.0f + 0x1p-8f), 0x3f80);  // tie to even
}

std::vector<std::uint8_t> f32_bytes(const std::vector<float>& v) {
  ByteSink s;
  for (float x : v) s.put<float>(x);
  return s.bytes;
}

// Q8_0: fp16 scale, 32 int8.
std::vector<std::uint8_t> q8_0_block(float d, const std::vector<std::int8_t>& q) {
  ByteSink s;
  s.put<std::uint16_t>(float_to_fp16(d));
  for (std::int8_t x : q) s.put<std::int8_t>(x);
  return s.bytes;
}

template <class T> std::vector<T> pattern(std::size_t n, int modulo, int shift) {
  std::vector<T> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<T>(static_cast<int>((i * 7 + 3) % modulo) + shift);
  return v;
}

constexpr std::array kQuantisedTypes{GgmlType::Q4_0, GgmlType::Q4_1, GgmlType::Q5_0, GgmlType::Q5_1, GgmlType::IQ4_NL,
                                     GgmlType::Q2_K, GgmlType::Q3_K, GgmlType::Q4_K, GgmlType::Q5_K, GgmlType::Q6_K};

// Block b of a test tensor of `type`; its weights appended to `values`. The scales are powers
// of two and the levels small integers, so d·scale·q − dmin·min is exact in float.
std::vector<std::uint8_t> pack_block(GgmlType type, int b, std::vector<float>& values) {
  const float d = b % 2 == 0 ? 0.5f : -0.0625f * static_cast<float>(b);
  const float dmin = b % 2 == 0 ? 0.25f : 2.0f;
  const auto levels = [&](int modulo, int shift) { return pattern<int>(256, modulo, shift + b); };
  // Each level of the range at least once per block, shifted so the block's edges vary too.
  const auto wrap = [&](int modulo, int low) {
    std::vector<int> q = levels(modulo, 0);
    for (int& x : q) x = (x % modulo) + low;
    return q;
  };
  std::array<int, 16> s16{};
  std::array<int, 16> m16{};
  std::array<int, 8> s8{};
  std::array<int, 8> m8{};
  switch (type) {
    case GgmlType::Q4_0: return test::pack_q4_q5(false, false, d, 0.0f, wrap(16, 0), values);
    case GgmlType::Q4_1: return test::pack_q4_q5(true, false, d, -dmin * 3.0f, wrap(16, 0), values);
    case GgmlType::Q5_0: return test::pack_q4_q5(false, true, d, 0.0f, wrap(32, 0), values);
    case GgmlType::Q5_1: return test::pack_q4_q5(true, true, d, dmin, wrap(32, 0), values);
    case GgmlType::IQ4_NL: return test::pack_iq4_nl(d, wrap(16, 0), values);
    case GgmlType::Q2_K:
      for (int i = 0; i < 16; ++i) {
        s16[static_cast<std::size_t>(i)] = (i * 5 + b) % 16;
        m16[static_cast<std::size_t>(i)] = (i * 3 + 7 * b) % 16;
      }
      return test::pack_q2_k(d, dmin, s16, m16, wrap(4, 0), values);
    case GgmlType::Q3_K:
      for (int i = 0; i < 16; ++i) s16[static_cast<std::size_t>(i)] = (i * 13 + 11 * b) % 64 - 32;
      return test::pack_q3_k(d, s16, wrap(8, -4), values);
    case GgmlType::Q4_K:
    case GgmlType::Q5_K:
      // Values above 15 exercise the high bits split across bytes.
      s8 = {1, 63, 7, 16, 33, 48, 15, 60 + b};
      m8 = {0, 5, 62, 17, 31, 63, 32, b};
      return test::pack_q4_q5_k(type == GgmlType::Q5_K, d, dmin, s8, m8, wrap(type == GgmlType::Q5_K ? 32 : 16, 0),
                                values);
    case GgmlType::Q6_K:
      for (int i = 0; i < 16; ++i) s16[static_cast<std::size_t>(i)] = (i * 37 + 19 * b) % 256 - 128;
      return test::pack_q6_k(d, s16, wrap(64, -32), values);
    default: throw std::logic_error("no test block for this type");
  }
}

struct QuantisedFile {
  std::vector<std::uint8_t> bytes;
  std::vector<float> f32, f16, bf16, q8_0;
  std::map<GgmlType, std::vector<float>> quantised;
};

// Two rows of each type, so row access is tested at a non-zero offset.
QuantisedFile build_file() {
  QuantisedFile out;
  GgufWriter w;

  out.f32 = {1.0f, -2.5f, 3.25f, 1e-30f, -0.0f, 7.0f};
  w.add_tensor("f32", {3, 2}, GgmlType::F32, f32_bytes(out.f32));

  out.f16 = {0.5f, -65504.0f, 0x1p-24f, 3.0f};
  ByteSink f16;
  for (float x : out.f16) f16.put<std::uint16_t>(float_to_fp16(x));
  w.add_tensor("f16", {2, 2}, GgmlType::F16, f16.bytes);

  out.bf16 = {1.0f, -3.0f, 1.5f, 256.0f};
  ByteSink bf16;
  for (float x : out.bf16) bf16.put<std::uint16_t>(float_to_bf16(x));
  w.add_tensor("bf16", {2, 2}, GgmlType::BF16, bf16.bytes);

  std::vector<std::uint8_t> q8;
  for (int b = 0; b < 4; ++b) {  // 2 rows × 2 blocks
    const float d = b == 0 ? 0.5f : 0.125f * static_cast<float>(b);
    const auto q = pattern<std::int8_t>(32, 255, -127 + b);
    for (std::int8_t x : q) out.q8_0.push_back(d * static_cast<float>(x));
    const auto block = q8_0_block(d, q);
    q8.insert(q8.end(), block.begin(), block.end());
  }
  w.add_tensor("q8_0", {64, 2}, GgmlType::Q8_0, q8);

  // Every quantised type: two rows of whole blocks, the parts varied per block and chosen so
  // that each weight is exact in float.
  for (const GgmlType type : kQuantisedTypes) {
    const bool k_quant = ggml_type_traits(type).block_size == 256;
    std::vector<std::uint8_t> data;
    std::vector<float>& values = out.quantised[type];
    for (int b = 0; b < (k_quant ? 2 : 4); ++b) {
      const auto block = pack_block(type, b, values);
      EXPECT_EQ(block.size(), ggml_type_traits(type).bytes_per_block) << ggml_type_name(type);
      data.insert(data.end(), block.begin(), block.end());
    }
    w.add_tensor(std::string(ggml_type_name(type)), {k_quant ? 256u : 64u, 2}, type, data);
  }

  w.add_tensor("iq2_xxs", {256}, GgmlType::IQ2_XXS, std::vector<std::uint8_t>(66, 0));
  out.bytes = w.bytes();
  return out;
}

void expect_exact(const std::vector<float>& got, const std::vector<float>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(got[i]), std::bit_cast<std::uint32_t>(want[i]))
        << what << "[" << i << "] = " << got[i] << ", want " << want[i];
  }
}

TEST(Dequantize, EveryTypeExactlyWholeAndByRow) {
  const QuantisedFile q = build_file();
  const GgufFile f = GgufFile::from_bytes(test::as_span(q.bytes), "q.gguf");
  std::vector<std::pair<std::string, const std::vector<float>*>> cases{
      {"f32", &q.f32}, {"f16", &q.f16}, {"bf16", &q.bf16}, {"q8_0", &q.q8_0}};
  for (const auto& [type, values] : q.quantised) cases.emplace_back(std::string(ggml_type_name(type)), &values);
  EXPECT_EQ(cases.size(), dequantizable_types().size());
  for (const auto& [name, want] : cases) {
    const GgufTensor& t = f.tensor(name);
    EXPECT_EQ(ggml_type_name(t.type), name);
    expect_exact(dequantize(t), *want, name);
    ASSERT_EQ(t.n_rows(), 2u);
    const std::vector<float> second(want->begin() + static_cast<std::ptrdiff_t>(t.row_length()), want->end());
    expect_exact(dequantize_row(t, 1), second, name + " row 1");
  }
}

TEST(Dequantize, Q4_KMinimumAndScaleExtremes) {
  // All nibbles 15, scale 63, min 63: the largest and smallest reachable values.
  const std::array<int, 8> all63{63, 63, 63, 63, 63, 63, 63, 63};
  std::vector<float> values;
  const auto top = test::pack_q4_q5_k(false, 1.0f, 1.0f, all63, all63, std::vector<int>(256, 15), values);
  std::vector<float> out(256);
  dequantize(GgmlType::Q4_K, std::as_bytes(std::span(top)), out);
  for (float x : out) EXPECT_EQ(x, 63.0f * 15.0f - 63.0f);
  const auto bottom = test::pack_q4_q5_k(false, 1.0f, 1.0f, all63, all63, std::vector<int>(256, 0), values);
  dequantize(GgmlType::Q4_K, std::as_bytes(std::span(bottom)), out);
  for (float x : out) EXPECT_EQ(x, -63.0f);
}

TEST(Dequantize, UnsupportedTypeListsSupportedOnes) {
  const QuantisedFile q = build_file();
  const GgufFile f = GgufFile::from_bytes(test::as_span(q.bytes), "q.gguf");
  const GgufTensor& t = f.tensor("iq2_xxs");
  EXPECT_FALSE(can_dequantize(t.type));
  EXPECT_THAT([&] { dequantize(t); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr(
                  "tensor 'iq2_xxs': cannot dequantise tensor type iq2_xxs (supported: f32, f16, bf16, q8_0, q4_0, "
                  "q4_1, q5_0, q5_1, iq4_nl, q2_K, q3_K, q4_K, q5_K, q6_K)")));
  EXPECT_THROW(dequantize_row(t, 0), GgufError);
}

TEST(Dequantize, RowAndBufferChecks) {
  const QuantisedFile q = build_file();
  const GgufFile f = GgufFile::from_bytes(test::as_span(q.bytes), "q.gguf");
  const GgufTensor& t = f.tensor("q8_0");
  EXPECT_THAT([&] { dequantize_row(t, 2); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("tensor 'q8_0': row 2 out of range (2 rows)")));
  std::vector<float> wrong(10);
  EXPECT_THAT([&] { dequantize_row(t, 0, wrong); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr("row buffer holds 10 floats, a row has 64")));
  std::vector<float> out(32);
  EXPECT_THROW(dequantize(GgmlType::Q8_0, t.data.first(33), out), GgufError);
  std::vector<float> partial(16);
  EXPECT_THROW(dequantize(GgmlType::Q8_0, t.data.first(34), partial), GgufError);
}

}  // namespace
}  // namespace saycan::lm
