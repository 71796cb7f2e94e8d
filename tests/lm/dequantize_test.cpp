// Dequantisation checked exactly against blocks quantised here by hand, with scales chosen
// so every expected value is exact in float.
#include "lm/dequantize.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "lm/half_float.hpp"
#include "gguf_writer.hpp"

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

// Q4_0: fp16 scale, then byte j holds element j (low nibble) and j+16 (high nibble).
std::vector<std::uint8_t> q4_0_block(float d, const std::vector<std::uint8_t>& nibbles) {
  ByteSink s;
  s.put<std::uint16_t>(float_to_fp16(d));
  for (int j = 0; j < 16; ++j) s.put<std::uint8_t>(static_cast<std::uint8_t>(nibbles[j] | (nibbles[j + 16] << 4)));
  return s.bytes;
}

// Q4_K: d, dmin, 8 six-bit (scale, min) pairs packed in 12 bytes, 256 nibbles where chunk c
// of 64 elements takes the low then the high nibbles of bytes 32c..32c+31.
std::vector<std::uint8_t> q4_k_block(float d, float dmin, const std::array<std::uint8_t, 8>& sc,
                                     const std::array<std::uint8_t, 8>& mn, const std::vector<std::uint8_t>& q) {
  ByteSink s;
  s.put<std::uint16_t>(float_to_fp16(d));
  s.put<std::uint16_t>(float_to_fp16(dmin));
  std::array<std::uint8_t, 12> packed{};
  for (int j = 0; j < 4; ++j) {
    packed[j] = sc[j];
    packed[j + 4] = mn[j];
  }
  for (int j = 4; j < 8; ++j) {
    packed[j + 4] = static_cast<std::uint8_t>((sc[j] & 0x0f) | ((mn[j] & 0x0f) << 4));
    packed[j - 4] = static_cast<std::uint8_t>(packed[j - 4] | ((sc[j] >> 4) << 6));
    packed[j] = static_cast<std::uint8_t>(packed[j] | ((mn[j] >> 4) << 6));
  }
  for (std::uint8_t b : packed) s.put<std::uint8_t>(b);
  for (int c = 0; c < 4; ++c) {
    for (int l = 0; l < 32; ++l) {
      s.put<std::uint8_t>(static_cast<std::uint8_t>(q[64 * c + l] | (q[64 * c + 32 + l] << 4)));
    }
  }
  return s.bytes;
}

template <class T> std::vector<T> pattern(std::size_t n, int modulo, int shift) {
  std::vector<T> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<T>(static_cast<int>((i * 7 + 3) % modulo) + shift);
  return v;
}

struct QuantisedFile {
  std::vector<std::uint8_t> bytes;
  std::vector<float> f32, f16, bf16, q8_0, q4_0, q4_k;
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

  std::vector<std::uint8_t> q4;
  for (int b = 0; b < 2; ++b) {
    const float d = b == 0 ? 2.0f : -0.25f;
    const auto nib = pattern<std::uint8_t>(32, 16, 0);
    for (std::uint8_t n : nib) out.q4_0.push_back(d * static_cast<float>(n - 8));
    const auto block = q4_0_block(d, nib);
    q4.insert(q4.end(), block.begin(), block.end());
  }
  w.add_tensor("q4_0", {32, 2}, GgmlType::Q4_0, q4);

  std::vector<std::uint8_t> q4k;
  for (int b = 0; b < 2; ++b) {
    const float d = b == 0 ? 0.5f : 0.0625f;
    const float dmin = b == 0 ? 0.25f : 1.0f;
    // Values above 15 exercise the high bits split across bytes.
    const std::array<std::uint8_t, 8> sc{1, 63, 7, 16, 33, 48, 15, static_cast<std::uint8_t>(b + 60)};
    const std::array<std::uint8_t, 8> mn{0, 5, 62, 17, 31, 63, 32, static_cast<std::uint8_t>(b)};
    const auto q = pattern<std::uint8_t>(256, 16, 0);
    for (int i = 0; i < 256; ++i) {
      const int sub = i / 32;
      out.q4_k.push_back(d * static_cast<float>(sc[sub]) * static_cast<float>(q[i]) -
                         dmin * static_cast<float>(mn[sub]));
    }
    const auto block = q4_k_block(d, dmin, sc, mn, q);
    q4k.insert(q4k.end(), block.begin(), block.end());
  }
  w.add_tensor("q4_K", {256, 2}, GgmlType::Q4_K, q4k);

  w.add_tensor("q6_K", {256}, GgmlType::Q6_K, std::vector<std::uint8_t>(210, 0));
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
  const std::vector<std::pair<std::string, const std::vector<float>*>> cases{
      {"f32", &q.f32}, {"f16", &q.f16}, {"bf16", &q.bf16}, {"q8_0", &q.q8_0}, {"q4_0", &q.q4_0}, {"q4_K", &q.q4_k}};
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
  const std::array<std::uint8_t, 8> all63{63, 63, 63, 63, 63, 63, 63, 63};
  const auto top = q4_k_block(1.0f, 1.0f, all63, all63, std::vector<std::uint8_t>(256, 15));
  std::vector<float> out(256);
  dequantize(GgmlType::Q4_K, std::as_bytes(std::span(top)), out);
  for (float x : out) EXPECT_EQ(x, 63.0f * 15.0f - 63.0f);
  const auto bottom = q4_k_block(1.0f, 1.0f, all63, all63, std::vector<std::uint8_t>(256, 0));
  dequantize(GgmlType::Q4_K, std::as_bytes(std::span(bottom)), out);
  for (float x : out) EXPECT_EQ(x, -63.0f);
}

TEST(Dequantize, UnsupportedTypeListsSupportedOnes) {
  const QuantisedFile q = build_file();
  const GgufFile f = GgufFile::from_bytes(test::as_span(q.bytes), "q.gguf");
  const GgufTensor& t = f.tensor("q6_K");
  EXPECT_FALSE(can_dequantize(t.type));
  EXPECT_THAT([&] { dequantize(t); },
              ::testing::ThrowsMessage<GgufError>(HasSubstr(
                  "tensor 'q6_K': cannot dequantise tensor type q6_K (supported: f32, f16, bf16, q8_0, q4_0, q4_K)")));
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
