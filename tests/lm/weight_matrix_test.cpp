// Products with weights of every dequantisable type, a panel at a time on several threads,
// against the dequantised matrix multiplied the plain way: by the activations as they are for
// the float types, by the activations quantised as the integer products quantise them for the
// others (integer_kernel_test.cpp holds those to the f32 activations).
#include "lm/weight_matrix.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "lm/dequantize.hpp"
#include "lm/half_float.hpp"
#include "lm/lm_error.hpp"
#include "multiplied_activations.hpp"
#include "random_model.hpp"

namespace saycan::lm {
namespace {

using test::random_model_detail::Random;

// Bytes of a rows × cols tensor of `type` holding random weights of moderate size.
std::vector<std::uint8_t> random_bytes(GgmlType type, std::size_t rows, std::size_t cols, Random& random) {
  std::vector<float> values = random.values(rows * cols, 0.0f, 1.0f);
  std::vector<std::uint8_t> bytes;
  const auto put16 = [&](std::uint16_t v) {
    bytes.push_back(static_cast<std::uint8_t>(v & 0xff));
    bytes.push_back(static_cast<std::uint8_t>(v >> 8));
  };
  switch (type) {
    case GgmlType::F32: return test::random_model_detail::f32_bytes(values);
    case GgmlType::F16:
      for (float v : values) put16(float_to_fp16(v));
      return bytes;
    case GgmlType::BF16:
      for (float v : values) put16(float_to_bf16(v));
      return bytes;
    case GgmlType::Q8_0: return test::random_model_detail::q8_0_bytes(values);
    default: return test::quantise(type, values);
  }
}

GgufTensor tensor_over(const std::vector<std::uint8_t>& bytes, GgmlType type, std::size_t rows, std::size_t cols) {
  GgufTensor t;
  t.name = "w";
  t.n_dims = 2;
  t.dims = {cols, rows, 1, 1};
  t.type = type;
  t.n_elements = rows * cols;
  t.n_bytes = bytes.size();
  t.data = std::as_bytes(std::span(bytes));
  return t;
}

class WeightMatrixType : public ::testing::TestWithParam<GgmlType> {};

TEST_P(WeightMatrixType, ProductsEqualThePlainProductOfTheDequantisedMatrix) {
  const GgmlType type = GetParam();
  const std::size_t rows = 100, cols = 512;  // rows: several panels, the last one short
  Random random(3);
  const std::vector<std::uint8_t> bytes = random_bytes(type, rows, cols, random);
  const GgufTensor tensor = tensor_over(bytes, type, rows, cols);
  const std::vector<float> w = dequantize(tensor);
  for (std::size_t threads : {1u, 2u}) {
    ThreadPool pool(threads);
    const WeightMatrix m = WeightMatrix::view(tensor, "test.gguf");
    EXPECT_EQ(m.rows(), rows);
    EXPECT_EQ(m.cols(), cols);
    for (std::size_t n : {1u, 7u}) {
      const std::vector<float> input = random.values(n * cols, 0.0f, 1.0f);
      const std::vector<double> x = test::as_multiplied(type, input, n, cols);
      std::vector<float> y(n * rows);
      m.multiply(input.data(), n, y.data(), pool);
      for (std::size_t t = 0; t < n; ++t) {
        for (std::size_t r = 0; r < rows; ++r) {
          double expected = 0.0, magnitude = 0.0;
          for (std::size_t c = 0; c < cols; ++c) {
            expected += static_cast<double>(w[r * cols + c]) * x[t * cols + c];
            magnitude += std::fabs(static_cast<double>(w[r * cols + c]) * x[t * cols + c]);
          }
          // q4_1's and q5_1's mins meet q8_1's s, Σa rounded to half precision.
          const double slack = type == GgmlType::Q4_1 || type == GgmlType::Q5_1 ? 2e-3 : 1e-5;
          ASSERT_NEAR(y[t * rows + r], expected, slack * magnitude) << "row " << r << " token " << t;
        }
      }
    }
    std::vector<float> row(cols);
    m.row(42, row.data());
    EXPECT_THAT(row, ::testing::ElementsAreArray(dequantize_row(tensor, 42)));
  }
}

INSTANTIATE_TEST_SUITE_P(WeightMatrix, WeightMatrixType,
                         ::testing::ValuesIn(dequantizable_types().begin(), dequantizable_types().end()),
                         [](const auto& info) { return std::string(ggml_type_name(info.param)); });

TEST(WeightMatrix, RefusesRowsThatAreNotWholeBlocks) {
  const std::vector<std::uint8_t> bytes(34 * 3);
  GgufTensor t = tensor_over(bytes, GgmlType::Q8_0, 2, 48);
  try {
    WeightMatrix::view(t, "test.gguf");
    FAIL() << "accepted";
  } catch (const LmError& e) {
    EXPECT_STREQ(e.what(), "test.gguf: tensor 'w': rows of 48 weights are not whole q8_0 blocks of 32");
  }
}

}  // namespace
}  // namespace saycan::lm
