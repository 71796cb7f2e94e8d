// The integer products: the activations quantised as ggml quantises them, every kernel the
// CPU runs giving the portable kernel's bits, and each product equal to the product of the
// dequantised weights and the dequantised activations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "lm/activation_quantizer.hpp"
#include "lm/dequantize.hpp"
#include "lm/kernel_choice.hpp"
#include "lm/weight_packing.hpp"
#include "random_model.hpp"

namespace saycan::lm {
namespace {

using test::random_model_detail::Random;

constexpr GgmlType kIntegerTypes[] = {GgmlType::Q8_0, GgmlType::Q4_0,   GgmlType::Q4_1, GgmlType::Q5_0,
                                      GgmlType::Q5_1, GgmlType::IQ4_NL, GgmlType::Q2_K, GgmlType::Q3_K,
                                      GgmlType::Q4_K, GgmlType::Q5_K,   GgmlType::Q6_K};

constexpr std::size_t kCols = 512;  // two super-blocks of the K-quants, sixteen blocks of the others
constexpr std::size_t kTokens = 7;  // a tile of four, a pair and one left over

struct Case {
  std::vector<std::uint8_t> bytes;  // kGroupRows rows
  std::vector<float> weights;       // as the bytes dequantise
  std::vector<float> x;             // kTokens rows of activations
};

Case make_case(GgmlType type, std::uint64_t seed) {
  Random random(seed);
  Case c;
  std::vector<float> values = random.values(integer::kGroupRows * kCols, 0.0f, 1.0f);
  c.bytes = test::random_model_detail::matrix_bytes(type, values);
  c.weights.resize(values.size());
  dequantize(type, std::as_bytes(std::span(c.bytes)), c.weights);
  c.x = random.values(kTokens * kCols, 0.1f, 2.0f);
  return c;
}

std::vector<float> run(KernelIsa isa, GgmlType type, const Case& c, std::size_t rows) {
  const integer::Format format = *integer_format(type);
  QuantizedActivations activations;
  activations.quantize(format, c.x.data(), kTokens, kCols);
  ByteBuffer packed;
  const std::size_t row_bytes = c.bytes.size() / integer::kGroupRows;
  const integer::PackedGroup group =
      pack_group(type, format, reinterpret_cast<const std::byte*>(c.bytes.data()), row_bytes, rows, kCols, packed);
  std::vector<float> y(kTokens * rows, -1.0f);
  integer_kernel(isa)(format, group, activations.rows(), 0, kTokens, rows, y.data(), rows);
  return y;
}

class IntegerKernelType : public ::testing::TestWithParam<GgmlType> {};

TEST_P(IntegerKernelType, EveryKernelGivesThePortableKernelsBits) {
  const GgmlType type = GetParam();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Case c = make_case(type, seed);
    for (std::size_t rows : {integer::kGroupRows, std::size_t{5}, std::size_t{11}}) {
      const std::vector<float> scalar = run(KernelIsa::Scalar, type, c, rows);
      for (KernelIsa isa : {KernelIsa::Avx2, KernelIsa::Avx512}) {
        if (!cpu_runs(isa)) continue;
        const std::vector<float> vector = run(isa, type, c, rows);
        EXPECT_EQ(std::memcmp(vector.data(), scalar.data(), scalar.size() * sizeof(float)), 0)
            << kernel_isa_name(isa) << ", " << rows << " rows, seed " << seed;
      }
    }
  }
}

// Σ w·a over the dequantised weights and the dequantised activations, in double: the kernels
// differ only by float rounding (held to 1e-5 of Σ|w·a|), and for q4_1 and q5_1 by ggml's
// use of q8_1's s, da·Σa rounded to half precision (2⁻¹⁰ of it, times the block's largest
// weight). Against the activations before quantisation, each differs by at most 0.56 of its
// block's scale (half a step, and the step's own rounding to half precision), times Σ|w|.
TEST_P(IntegerKernelType, EqualsTheProductOfTheDequantisedOperands) {
  const GgmlType type = GetParam();
  const integer::Format format = *integer_format(type);
  const Case c = make_case(type, 7);
  const std::vector<float> y = run(KernelIsa::Scalar, type, c, integer::kGroupRows);
  QuantizedActivations activations;
  activations.quantize(format, c.x.data(), kTokens, kCols);
  const integer::QuantizedRows& q = activations.rows();
  for (std::size_t t = 0; t < kTokens; ++t) {
    for (std::size_t r = 0; r < integer::kGroupRows; ++r) {
      double expected = 0.0, magnitude = 0.0, min_slack = 0.0, exact = 0.0, step_slack = 0.0;
      for (std::size_t sb = 0; sb < q.super_blocks; ++sb) {
        const double da = q.d[t * q.super_blocks + sb];
        double block_max = 0.0, block_a = 0.0;
        for (std::size_t e = sb * format.super_block; e < (sb + 1) * format.super_block; ++e) {
          const double w = c.weights[r * kCols + e];
          const double a = da * q.q[t * kCols + e];
          expected += w * a;
          magnitude += std::fabs(w * a);
          exact += w * c.x[t * kCols + e];
          step_slack += 0.56 * std::fabs(da) * std::fabs(w);
          block_max = std::max(block_max, std::fabs(w));
          block_a += std::fabs(a);
        }
        if (format.correction == integer::Correction::BlockMin) min_slack += 0x1p-10 * block_max * block_a;
      }
      const double got = y[t * integer::kGroupRows + r];
      EXPECT_NEAR(got, expected, 1e-5 * magnitude + min_slack) << "row " << r << " token " << t;
      EXPECT_NEAR(got, exact, step_slack + 1e-5 * magnitude + min_slack) << "row " << r << " token " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(IntegerKernel, IntegerKernelType, ::testing::ValuesIn(kIntegerTypes),
                         [](const auto& info) { return std::string(ggml_type_name(info.param)); });

// Bytes no quantiser writes: q8_0's −128, which the AVX2 kernel's sign trick must hold too.
TEST(IntegerKernel, Q8_0OfEveryByteGivesThePortableKernelsBits) {
  Case c = make_case(GgmlType::Q8_0, 11);
  Random random(12);
  for (std::size_t i = 0; i < c.bytes.size(); ++i) {
    if (i % 34 >= 2) c.bytes[i] = static_cast<std::uint8_t>(static_cast<int>((random.uniform() + 1.0f) * 128.0f));
  }
  for (std::size_t i = 2; i < c.bytes.size(); i += 34) c.bytes[i] = 0x80;
  const std::vector<float> scalar = run(KernelIsa::Scalar, GgmlType::Q8_0, c, integer::kGroupRows);
  for (KernelIsa isa : {KernelIsa::Avx2, KernelIsa::Avx512}) {
    if (!cpu_runs(isa)) continue;
    const std::vector<float> vector = run(isa, GgmlType::Q8_0, c, integer::kGroupRows);
    EXPECT_EQ(std::memcmp(vector.data(), scalar.data(), scalar.size() * sizeof(float)), 0) << kernel_isa_name(isa);
  }
}

// ggml's x86 quantize_row_q8_0: scale max|x| / 127 in half precision, x · 127 / max|x| rounded
// to nearest even; q8_1 adds s = d·Σq in half precision; quantize_row_q8_K: scale max / −127
// of the element of largest magnitude, kept in float, and the sums of every 16.
TEST(IntegerKernel, ActivationsAreQuantisedAsGgmlQuantisesThem) {
  std::vector<float> x(256, 0.0f);
  x[0] = 127.0f;
  x[1] = 2.5f;
  x[2] = 3.5f;
  x[3] = -2.5f;
  x[40] = -0.5f;  // a block of largest magnitude 0.5: scale 0.5 / 127, −127
  QuantizedActivations q8_1;
  q8_1.quantize(*integer_format(GgmlType::Q4_1), x.data(), 1, 256);
  const integer::QuantizedRows& a = q8_1.rows();
  EXPECT_EQ(a.d[0], 1.0f);
  EXPECT_EQ(a.q[1], 2);
  EXPECT_EQ(a.q[2], 4);
  EXPECT_EQ(a.q[3], -2);
  EXPECT_EQ(a.b[0], 131);
  EXPECT_EQ(a.s[0], 131.0f);
  EXPECT_EQ(a.q[40], -127);
  EXPECT_EQ(a.d[1], fp16_to_float(float_to_fp16(0.5f / 127.0f)));
  EXPECT_EQ(a.d[2], 0.0f);
  EXPECT_EQ(a.q[64], 0);

  x[5] = -254.0f;  // the largest magnitude, negative: iscale −127 / −254 = 0.5
  QuantizedActivations q8_k;
  q8_k.quantize(*integer_format(GgmlType::Q6_K), x.data(), 1, 256);
  const integer::QuantizedRows& k = q8_k.rows();
  EXPECT_EQ(k.d[0], 2.0f);
  EXPECT_EQ(k.q[5], -127);
  EXPECT_EQ(k.q[0], 64);  // 63.5 to even
  EXPECT_EQ(k.q[1], 1);   // 1.25
  EXPECT_EQ(k.q[2], 2);   // 1.75
  EXPECT_EQ(k.bsums[0], 64 + 1 + 2 - 1 - 127);
}

}  // namespace
}  // namespace saycan::lm
