// The forward pass against the plain Hugging Face-style reference, on random models of both
// architectures, every matrix type, tied and separate outputs, MHA, GQA and MQA, with and
// without RoPE scaling; and the refusals of models the engine cannot run.
#include "lm/transformer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "lm/gguf_error.hpp"
#include "lm/lm_error.hpp"
#include "lm/session.hpp"
#include "lm/weight_packing.hpp"
#include "random_model.hpp"
#include "reference_transformer.hpp"

namespace saycan::lm {
namespace {

using test::as_span;
using test::make_random_model;
using test::RandomModel;
using test::RandomModelSpec;
using ::testing::HasSubstr;

Transformer load(const RandomModel& model) {
  return Transformer::from_gguf(GgufFile::from_bytes(as_span(model.bytes), "random.gguf"));
}

std::vector<Token> some_tokens(std::size_t n, std::size_t n_vocab, std::uint64_t seed) {
  std::vector<Token> tokens;
  for (std::size_t i = 0; i < n; ++i)
    tokens.push_back(static_cast<Token>((seed * 7919 + i * i * 31 + i * 17) % n_vocab));
  return tokens;
}

// The logits' tolerance, relative to a position's largest, when the matrices are multiplied in
// integers. The reference quantises the activations as the engine does, but computes them in
// double: where its value and the engine's float one fall on either side of a rounding
// boundary of the 8-bit grid (a relative change of 1e-6 makes most of these models fail 1e-4),
// that activation differs by a step of its block, and a position's logits by up to 2% of the
// largest (1.7% measured). A weight read wrong moves them by far more.
constexpr double kIntegerProductTolerance = 5e-2;

double tolerance_for(GgmlType type, double otherwise) {
  return integer_format(type) ? kIntegerProductTolerance : otherwise;
}

// Every position's logits agree with the reference to `tolerance` of that position's largest
// logit, with the same argmax where the tolerance is tight enough to hold it.
void expect_matches_reference(const RandomModel& model, const std::vector<Token>& tokens, std::size_t threads = 0,
                              double tolerance = 1e-4) {
  tolerance = tolerance_for(model.spec.type, tolerance);
  const Transformer net = load(model);
  Session session(net, {.n_ctx = 0, .threads = threads});
  const std::vector<float> ours = session.logits_all(tokens);
  const auto expected = test::ReferenceTransformer(model).logits(tokens);
  const std::size_t n_vocab = net.config().n_vocab;
  ASSERT_EQ(ours.size(), tokens.size() * n_vocab);
  for (std::size_t t = 0; t < tokens.size(); ++t) {
    double largest = 0.0, worst = 0.0;
    std::size_t ours_argmax = 0, ref_argmax = 0;
    for (std::size_t v = 0; v < n_vocab; ++v) {
      largest = std::max(largest, std::fabs(expected[t][v]));
      worst = std::max(worst, std::fabs(ours[t * n_vocab + v] - expected[t][v]));
      if (ours[t * n_vocab + v] > ours[t * n_vocab + ours_argmax]) ours_argmax = v;
      if (expected[t][v] > expected[t][ref_argmax]) ref_argmax = v;
    }
    EXPECT_LE(worst, tolerance * largest) << "position " << t;
    if (tolerance < kIntegerProductTolerance) {
      EXPECT_EQ(ours_argmax, ref_argmax) << "position " << t;
    }
  }
}

struct Variant {
  const char* name;
  RandomModelSpec spec;
};
void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

RandomModelSpec spec_of(const char* arch, GgmlType type, bool tied, std::size_t n_head_kv) {
  RandomModelSpec s;
  s.architecture = arch;
  s.type = type;
  s.tied_output = tied;
  s.n_head_kv = n_head_kv;
  return s;
}

std::vector<Variant> variants() {
  std::vector<Variant> v{
      {"llama_f32_tied_gqa", spec_of("llama", GgmlType::F32, true, 2)},
      {"llama_f32_untied_mha", spec_of("llama", GgmlType::F32, false, 4)},
      {"llama_q8_0_untied_gqa", spec_of("llama", GgmlType::Q8_0, false, 2)},
      {"llama_q8_0_tied_mqa", spec_of("llama", GgmlType::Q8_0, true, 1)},
      {"qwen2_f32_untied_gqa", spec_of("qwen2", GgmlType::F32, false, 2)},
      {"qwen2_f32_tied_mha", spec_of("qwen2", GgmlType::F32, true, 4)},
      {"qwen2_q8_0_tied_gqa", spec_of("qwen2", GgmlType::Q8_0, true, 2)},
      {"qwen2_q8_0_untied_mqa", spec_of("qwen2", GgmlType::Q8_0, false, 1)},
  };
  // Llama with what some checkpoints add: Q/K/V biases, linear RoPE scaling, another base and
  // Llama 3's frequency factors; three layers, 8 heads of 16.
  RandomModelSpec extras = spec_of("llama", GgmlType::F32, false, 2);
  extras.qkv_bias = true;
  extras.rope_scaling_factor = 4.0f;
  extras.rope_freq_base = 500000.0f;
  extras.rope_freqs = true;
  extras.n_layer = 3;
  extras.n_embd = 128;
  extras.n_head = 8;
  extras.n_ff = 160;
  v.push_back({"llama_bias_rope_scaling_freqs", extras});
  RandomModelSpec qwen_scaled = spec_of("qwen2", GgmlType::Q8_0, true, 2);
  qwen_scaled.rope_scaling_factor = 2.0f;
  qwen_scaled.rope_freq_base = 1000000.0f;
  v.push_back({"qwen2_rope_scaling", qwen_scaled});
  // Qwen3: no biases, each query and key head normalised before RoPE.
  v.push_back({"qwen3_f32_untied_gqa", spec_of("qwen3", GgmlType::F32, false, 2)});
  v.push_back({"qwen3_q8_0_tied_mqa", spec_of("qwen3", GgmlType::Q8_0, true, 1)});
  // Phi-3: fused QKV and gate-up; with LongRoPE, the short factors when the context is within
  // the original one, the long ones past it.
  v.push_back({"phi3_f32_untied_gqa", spec_of("phi3", GgmlType::F32, false, 2)});
  RandomModelSpec phi3_short = spec_of("phi3", GgmlType::Q8_0, true, 4);
  phi3_short.longrope_original_ctx = 4096;
  phi3_short.longrope_attn_factor = 1.19f;
  v.push_back({"phi3_q8_0_longrope_short", phi3_short});
  RandomModelSpec phi3_long = phi3_short;
  phi3_long.type = GgmlType::F32;
  phi3_long.longrope_original_ctx = 256;
  v.push_back({"phi3_f32_longrope_long", phi3_long});
  // Gemma 2: scaled embedding, post-norms, GeGLU, soft caps low enough to bite, and a window
  // the 40 tokens outgrow on layers 0 and 2.
  RandomModelSpec gemma2 = spec_of("gemma2", GgmlType::F32, true, 2);
  gemma2.attn_softcap = 2.0f;
  gemma2.final_softcap = 1.5f;
  gemma2.sliding_window = 8;
  gemma2.n_layer = 3;
  v.push_back({"gemma2_f32_softcap_window", gemma2});
  v.push_back({"gemma2_q8_0_mqa", spec_of("gemma2", GgmlType::Q8_0, true, 1)});
  // Gemma 3: Gemma 2 without the attention's soft cap, with Q/K norms and a window on layers
  // 0 to 4 of 6 that rotate at their own base, layer 5 at the scaled global one.
  v.push_back({"gemma3_f32_untied_window",
               {.architecture = "gemma3",
                .n_layer = 6,
                .rope_freq_base = 1000000.0f,
                .rope_scaling_factor = 8.0f,
                .tied_output = false,
                .sliding_window = 8}});
  RandomModelSpec gemma3_capped = spec_of("gemma3", GgmlType::Q8_0, true, 1);
  gemma3_capped.sliding_window = 0;
  gemma3_capped.final_softcap = 2.0f;
  v.push_back({"gemma3_q8_0_tied_capped", gemma3_capped});
  // Every other type the engine dequantises, on rows of 256 so the K-quants fit, the two
  // architectures taking turns.
  const std::pair<const char*, GgmlType> quantised[] = {
      {"llama_q4_0", GgmlType::Q4_0}, {"qwen2_q4_1", GgmlType::Q4_1},     {"llama_q5_0", GgmlType::Q5_0},
      {"qwen2_q5_1", GgmlType::Q5_1}, {"llama_iq4_nl", GgmlType::IQ4_NL}, {"qwen2_q2_K", GgmlType::Q2_K},
      {"llama_q3_K", GgmlType::Q3_K}, {"qwen2_q4_K", GgmlType::Q4_K},     {"llama_q5_K", GgmlType::Q5_K},
      {"qwen2_q6_K", GgmlType::Q6_K}};
  for (const auto& [name, type] : quantised) {
    RandomModelSpec spec = spec_of(name[0] == 'l' ? "llama" : "qwen2", type, name[0] == 'q', 2);
    spec.n_embd = 256;
    spec.n_ff = 256;
    v.push_back({name, spec});
  }
  return v;
}

class ForwardPassVariant : public ::testing::TestWithParam<Variant> {};

TEST_P(ForwardPassVariant, LogitsMatchTheReference) {
  RandomModelSpec spec = GetParam().spec;
  spec.seed = 11;
  const RandomModel model = make_random_model(spec);
  // Gemma's GELU, as ggml computes it, rounds its input and its result to half precision. Where
  // our float input and the reference's double one fall on either side of a rounding boundary,
  // that activation differs by a half-precision step, and a position's logits by up to 3.3e-4
  // of the largest on these models (1e-6 elsewhere); an exact GELU would be up to 9.6e-4 off.
  const bool gelu_at_half_precision = spec.architecture.starts_with("gemma");
  expect_matches_reference(model, some_tokens(40, spec.n_vocab, 3), 0, gelu_at_half_precision ? 5e-4 : 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Transformer, ForwardPassVariant, ::testing::ValuesIn(variants()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Transformer, OneThreadAgreesWithTwo) {
  const RandomModel model = make_random_model(spec_of("qwen2", GgmlType::Q8_0, false, 2));
  expect_matches_reference(model, some_tokens(30, model.spec.n_vocab, 5), 1);
  expect_matches_reference(model, some_tokens(30, model.spec.n_vocab, 5), 2);
}

// Over 512 tokens the batch is processed in chunks; the later chunk attends to the earlier.
TEST(Transformer, LongBatchInChunksMatchesTheReference) {
  RandomModelSpec spec = spec_of("llama", GgmlType::F32, true, 2);
  spec.n_layer = 1;
  const RandomModel model = make_random_model(spec);
  expect_matches_reference(model, some_tokens(600, spec.n_vocab, 9));
}

TEST(Transformer, ReadsTheHyperparameters) {
  RandomModelSpec spec = spec_of("qwen2", GgmlType::Q8_0, false, 2);
  spec.n_layer = 3;
  spec.rope_scaling_factor = 8.0f;
  const RandomModel model = make_random_model(spec);
  const Transformer net = load(model);
  const ModelConfig& c = net.config();
  EXPECT_EQ(c.architecture, Architecture::qwen2);
  EXPECT_EQ(c.rope_layout, RopeLayout::neox);
  EXPECT_EQ(c.n_vocab, 256u);
  EXPECT_EQ(c.n_ctx, 1024u);
  EXPECT_EQ(c.n_embd, 64u);
  EXPECT_EQ(c.n_layer, 3u);
  EXPECT_EQ(c.n_head, 4u);
  EXPECT_EQ(c.n_head_kv, 2u);
  EXPECT_EQ(c.head_dim, 16u);
  EXPECT_EQ(c.n_ff, 96u);
  EXPECT_FLOAT_EQ(c.rms_norm_eps, 1e-5f);
  EXPECT_FLOAT_EQ(c.rope_freq_base, 10000.0f);
  EXPECT_FLOAT_EQ(c.rope_freq_scale, 0.125f);
  EXPECT_FALSE(net.weights().output_tied);
  EXPECT_EQ(net.weights().layers[0].q.weight.type(), GgmlType::Q8_0);
  EXPECT_EQ(net.weights().layers[0].q.bias.size(), 64u);
  EXPECT_EQ(load(make_random_model(spec_of("llama", GgmlType::F32, true, 2))).config().rope_layout, RopeLayout::normal);
}

TEST(Transformer, ReadsGemmaAndPhi3Hyperparameters) {
  RandomModelSpec gemma2 = spec_of("gemma2", GgmlType::F32, true, 2);
  gemma2.n_layer = 3;
  gemma2.sliding_window = 64;
  const ModelConfig g = load(make_random_model(gemma2)).config();
  EXPECT_EQ(g.architecture, Architecture::gemma2);
  EXPECT_EQ(g.gate_activation, GateActivation::gelu_tanh);
  EXPECT_FLOAT_EQ(g.embedding_scale, 8.0f);
  EXPECT_FLOAT_EQ(g.attention_scale, 0.25f);
  EXPECT_FLOAT_EQ(g.attn_softcap, 50.0f);
  EXPECT_FLOAT_EQ(g.final_softcap, 30.0f);
  EXPECT_EQ(g.sliding_window, 64u);
  EXPECT_TRUE(g.is_sliding(0));
  EXPECT_FALSE(g.is_sliding(1));
  EXPECT_TRUE(g.is_sliding(2));

  RandomModelSpec gemma3 = spec_of("gemma3", GgmlType::F32, true, 2);
  gemma3.n_layer = 7;
  const ModelConfig g3 = load(make_random_model(gemma3)).config();
  EXPECT_FLOAT_EQ(g3.attn_softcap, 0.0f);
  EXPECT_FLOAT_EQ(g3.final_softcap, 0.0f);
  EXPECT_TRUE(g3.is_sliding(4));
  EXPECT_FALSE(g3.is_sliding(5));
  EXPECT_TRUE(g3.is_sliding(6));
  gemma3.sliding_window = 0;
  EXPECT_FALSE(load(make_random_model(gemma3)).config().is_sliding(0));

  RandomModelSpec phi3 = spec_of("phi3", GgmlType::F32, false, 2);
  phi3.longrope_original_ctx = 256;
  const Transformer net = load(make_random_model(phi3));
  EXPECT_EQ(net.config().gate_activation, GateActivation::silu);
  EXPECT_EQ(net.config().n_ctx_orig, 256u);
  EXPECT_EQ(net.weights().layers[0].q.weight.rows(), 64u);
  EXPECT_EQ(net.weights().layers[0].k.weight.rows(), 32u);
  EXPECT_EQ(net.weights().layers[0].up.weight.rows(), 96u);
  // A session of the original context or less uses the short factors, a longer one the long.
  EXPECT_EQ(&net.weights().rope_factors(net.config(), 256), &net.weights().rope_factors_short);
  EXPECT_EQ(&net.weights().rope_factors(net.config(), 257), &net.weights().rope_factors_long);
}

// --- refusals ---

using KeyEdit = std::function<bool(test::GgufWriter&, const GgufFile::Entry&)>;
using TensorEdit = std::function<bool(test::GgufWriter&, const GgufTensor&)>;

// The model's file rewritten entry by entry; an edit returns true when it has written (or
// dropped) the entry itself.
std::vector<std::uint8_t> rewritten(const RandomModel& model, const KeyEdit& key_edit, const TensorEdit& tensor_edit) {
  const GgufFile original = GgufFile::from_bytes(as_span(model.bytes), "random.gguf");
  test::GgufWriter w;
  for (const GgufFile::Entry& e : original.metadata()) {
    if (!key_edit(w, e)) w.add_value(e.key, e.value);
  }
  for (const GgufTensor& t : original.tensors()) {
    if (tensor_edit(w, t)) continue;
    const auto* p = reinterpret_cast<const std::uint8_t*>(t.data.data());
    w.add_tensor(std::string(t.name), std::vector<std::uint64_t>(t.dims.begin(), t.dims.begin() + t.n_dims), t.type,
                 std::vector<std::uint8_t>(p, p + t.n_bytes));
  }
  return w.bytes();
}

// What loading the random model's file, rewritten, throws, or "loaded".
std::string load_error(const KeyEdit& key_edit, const TensorEdit& tensor_edit, const RandomModelSpec& spec = {}) {
  const std::vector<std::uint8_t> bytes = rewritten(make_random_model(spec), key_edit, tensor_edit);
  try {
    Transformer::from_gguf(GgufFile::from_bytes(as_span(bytes), "edited.gguf"));
  } catch (const LmError& e) {
    return e.what();
  } catch (const GgufError& e) {
    return std::string("GgufError: ") + e.what();
  }
  return "loaded";
}

const KeyEdit kKeepKeys = [](test::GgufWriter&, const GgufFile::Entry&) { return false; };
const TensorEdit kKeepTensors = [](test::GgufWriter&, const GgufTensor&) { return false; };

// Replaces metadata `key` by a value `put` writes (or drops it when `put` writes nothing).
KeyEdit replace_key(std::string key, std::function<void(test::GgufWriter&)> put) {
  return [key = std::move(key), put = std::move(put)](test::GgufWriter& w, const GgufFile::Entry& e) {
    if (e.key != key) return false;
    put(w);
    return true;
  };
}

TensorEdit replace_tensor(std::string name, std::function<void(test::GgufWriter&)> put) {
  return [name = std::move(name), put = std::move(put)](test::GgufWriter& w, const GgufTensor& t) {
    if (t.name != name) return false;
    put(w);
    return true;
  };
}

TEST(TransformerRefuses, TheUnmodifiedFileLoads) { EXPECT_EQ(load_error(kKeepKeys, kKeepTensors), "loaded"); }

// Keys of other namespaces, such as the provenance tools/lm/export_gguf.py records
// (saycan.generator_digest, saycan.corpus_digest), are kept readable and change nothing.
TEST(Transformer, MetadataItDoesNotKnowChangesNothing) {
  const RandomModel model = make_random_model(spec_of("llama", GgmlType::F32, false, 2));
  const KeyEdit add_keys = [](test::GgufWriter& w, const GgufFile::Entry& e) {
    if (e.key != "general.name") return false;
    w.add_string("saycan.generator_digest", std::string(64, 'a'));
    w.add_value(e.key, e.value);
    w.add_string("saycan.corpus_digest", std::string(64, 'b'));
    w.add_array<std::int32_t>("another.tool.list", {1, 2, 3});
    return true;
  };
  const std::vector<std::uint8_t> bytes = rewritten(model, add_keys, kKeepTensors);
  GgufFile file = GgufFile::from_bytes(as_span(bytes), "with-provenance.gguf");
  EXPECT_EQ(file.get<std::string_view>("saycan.generator_digest"), std::string(64, 'a'));
  const Transformer with_keys = Transformer::from_gguf(std::move(file));
  const Transformer without = load(model);
  const std::vector<Token> tokens = some_tokens(20, model.spec.n_vocab, 4);
  EXPECT_EQ(Session(with_keys).logits_all(tokens), Session(without).logits_all(tokens));
}

TEST(TransformerRefuses, AnUnsupportedArchitectureListingTheSupported) {
  const std::string error = load_error(
      replace_key("general.architecture", [](test::GgufWriter& w) { w.add_string("general.architecture", "gemma"); }),
      kKeepTensors);
  EXPECT_EQ(error,
            "edited.gguf: general.architecture: 'gemma' is not supported (supported: llama, qwen2, qwen3, phi3, "
            "gemma2, gemma3)");
}

TEST(TransformerRefuses, AMissingTensor) {
  const std::string error = load_error(kKeepKeys, replace_tensor("blk.1.ffn_up.weight", [](test::GgufWriter&) {}));
  EXPECT_EQ(error, "edited.gguf: tensor 'blk.1.ffn_up.weight' not found");
}

TEST(TransformerRefuses, AQwen3WithoutItsHeadNorms) {
  RandomModelSpec spec;
  spec.architecture = "qwen3";
  const std::string error =
      load_error(kKeepKeys, replace_tensor("blk.1.attn_k_norm.weight", [](test::GgufWriter&) {}), spec);
  EXPECT_EQ(error, "edited.gguf: tensor 'blk.1.attn_k_norm.weight' not found");
  const std::string shape = load_error(kKeepKeys,
                                       replace_tensor("blk.0.attn_q_norm.weight",
                                                      [](test::GgufWriter& w) {
                                                        w.add_tensor("blk.0.attn_q_norm.weight", {64}, GgmlType::F32,
                                                                     std::vector<std::uint8_t>(64 * 4));
                                                      }),
                                       spec);
  EXPECT_EQ(shape, "edited.gguf: tensor 'blk.0.attn_q_norm.weight' has shape [64], expected [16]");
}

TEST(TransformerRefuses, AMissingNorm) {
  const std::string error = load_error(kKeepKeys, replace_tensor("output_norm.weight", [](test::GgufWriter&) {}));
  EXPECT_EQ(error, "edited.gguf: tensor 'output_norm.weight' not found");
}

TEST(TransformerRefuses, ATensorOfTheWrongShape) {
  const std::string error =
      load_error(kKeepKeys, replace_tensor("blk.0.attn_q.weight", [](test::GgufWriter& w) {
                   w.add_tensor("blk.0.attn_q.weight", {64, 32}, GgmlType::F32, std::vector<std::uint8_t>(64 * 32 * 4));
                 }));
  EXPECT_EQ(error, "edited.gguf: tensor 'blk.0.attn_q.weight' has shape [64, 32], expected [64, 64]");
}

TEST(TransformerRefuses, ABiasOfTheWrongShape) {
  RandomModelSpec spec;
  spec.architecture = "qwen2";
  const std::string error = load_error(kKeepKeys,
                                       replace_tensor("blk.1.attn_k.bias",
                                                      [](test::GgufWriter& w) {
                                                        w.add_tensor("blk.1.attn_k.bias", {64}, GgmlType::F32,
                                                                     std::vector<std::uint8_t>(64 * 4));
                                                      }),
                                       spec);
  EXPECT_EQ(error, "edited.gguf: tensor 'blk.1.attn_k.bias' has shape [64], expected [32]");
}

TEST(TransformerRefuses, ATensorTypeItCannotDequantiseListingTheSupported) {
  const std::string matrix = load_error(
      kKeepKeys, replace_tensor("blk.0.ffn_gate.weight", [](test::GgufWriter& w) {
        w.add_tensor("blk.0.ffn_gate.weight", {64, 96}, GgmlType::F64, std::vector<std::uint8_t>(64 * 96 * 8));
      }));
  EXPECT_EQ(matrix,
            "edited.gguf: tensor 'blk.0.ffn_gate.weight': type f64 is not supported (supported: f32, f16, "
            "bf16, q8_0, q4_0, q4_1, q5_0, q5_1, iq4_nl, q2_K, q3_K, q4_K, q5_K, q6_K)");
  const std::string norm =
      load_error(kKeepKeys, replace_tensor("blk.0.ffn_norm.weight", [](test::GgufWriter& w) {
                   w.add_tensor("blk.0.ffn_norm.weight", {64}, GgmlType::I32, std::vector<std::uint8_t>(64 * 4));
                 }));
  EXPECT_EQ(norm, "edited.gguf: tensor 'blk.0.ffn_norm.weight' has type i32, a vector must be f32, f16 or bf16");
}

// A norm, bias or frequency factor quantised is not what any converter writes.
TEST(TransformerRefuses, AQuantisedVector) {
  RandomModelSpec spec;
  spec.architecture = "qwen2";
  const std::string bias = load_error(kKeepKeys,
                                      replace_tensor("blk.0.attn_q.bias",
                                                     [](test::GgufWriter& w) {
                                                       w.add_tensor("blk.0.attn_q.bias", {64}, GgmlType::Q8_0,
                                                                    std::vector<std::uint8_t>(2 * 34));
                                                     }),
                                      spec);
  EXPECT_EQ(bias, "edited.gguf: tensor 'blk.0.attn_q.bias' has type q8_0, a vector must be f32, f16 or bf16");
}

TEST(TransformerRefuses, FrequencyFactorsThatAreNotPositive) {
  RandomModelSpec spec;
  spec.rope_freqs = true;
  for (const float bad : {0.0f, -1.0f, std::numeric_limits<float>::infinity()}) {
    const std::string error = load_error(
        kKeepKeys,
        replace_tensor("rope_freqs.weight",
                       [&](test::GgufWriter& w) {
                         std::vector<float> factors(8, 1.0f);
                         factors[5] = bad;
                         const auto* p = reinterpret_cast<const std::uint8_t*>(factors.data());
                         w.add_tensor("rope_freqs.weight", {8}, GgmlType::F32, std::vector<std::uint8_t>(p, p + 32));
                       }),
        spec);
    EXPECT_THAT(error, HasSubstr("edited.gguf: tensor 'rope_freqs.weight' element 5 is "));
    EXPECT_THAT(error, HasSubstr("a frequency factor must be positive and finite"));
  }
}

// Counts a hostile header inflates are refused before anything is sized by them.
TEST(TransformerRefuses, LongRopeWithOnlyOneSetOfFactors) {
  RandomModelSpec spec;
  spec.architecture = "phi3";
  spec.longrope_original_ctx = 256;
  const std::string error = load_error(
      kKeepKeys, [](test::GgufWriter&, const GgufTensor& t) { return t.name == "rope_factors_short.weight"; }, spec);
  EXPECT_EQ(error,
            "edited.gguf: tensor 'rope_factors_short.weight' not found (LongRoPE needs both the long and the short "
            "factors)");
}

TEST(TransformerRefuses, CountsTheTensorsCannotBack) {
  const auto with_u32 = [](const std::string& key, std::uint32_t value) {
    return load_error(replace_key(key, [=](test::GgufWriter& w) { w.add<std::uint32_t>(key, value); }), kKeepTensors);
  };
  EXPECT_EQ(with_u32("llama.block_count", 5'000'000),
            "edited.gguf: llama.block_count: 5000000 blocks, but the file has tensors for 2 (blk.0 to blk.1)");
  EXPECT_EQ(with_u32("llama.block_count", 0xffffffffu),
            "edited.gguf: llama.block_count: 4294967295 is more than a 32-bit count can hold");
  EXPECT_EQ(with_u32("llama.attention.head_count", 0x40000000u),
            "edited.gguf: llama.attention.head_count: 1073741824 heads do not divide embedding_length 64");
  EXPECT_EQ(with_u32("llama.feed_forward_length", 0x7fffffffu),
            "edited.gguf: tensor 'blk.0.ffn_gate.weight' has shape [64, 96], expected [64, 2147483647]");
  EXPECT_EQ(with_u32("llama.context_length", 0x80000000u),
            "edited.gguf: llama.context_length: 2147483648 is more than a 32-bit count can hold");

  // A key length whose product with the head count would wrap 64 bits, were counts unbounded.
  const std::string key_length =
      load_error(replace_key("llama.attention.head_count",
                             [](test::GgufWriter& w) {
                               w.add<std::uint64_t>("llama.attention.head_count", 1ull << 62);
                               w.add<std::uint32_t>("llama.attention.key_length", 4);
                             }),
                 kKeepTensors);
  EXPECT_EQ(key_length,
            "edited.gguf: llama.attention.head_count: 4611686018427387904 is more than a 32-bit count can hold");

  // Block names with indices far past the tensor count back no blocks.
  const std::string far = load_error(
      replace_key("llama.block_count",
                  [](test::GgufWriter& w) { w.add<std::uint32_t>("llama.block_count", 4'000'000); }),
      replace_tensor("blk.1.ffn_up.weight", [](test::GgufWriter& w) {
        w.add_tensor("blk.3999999.ffn_up.weight", {64, 96}, GgmlType::F32, std::vector<std::uint8_t>(64 * 96 * 4));
      }));
  EXPECT_EQ(far, "edited.gguf: llama.block_count: 4000000 blocks, but the file has tensors for 2 (blk.0 to blk.1)");
}

TEST(TransformerRefuses, AMissingHyperparameter) {
  const std::string error = load_error(replace_key("llama.block_count", [](test::GgufWriter&) {}), kKeepTensors);
  EXPECT_EQ(error, "GgufError: edited.gguf: llama.block_count: missing metadata key");
}

TEST(TransformerRefuses, InconsistentHyperparameters) {
  const auto with_u32 = [](const std::string& key, std::uint32_t value) {
    return load_error(replace_key(key, [=](test::GgufWriter& w) { w.add<std::uint32_t>(key, value); }), kKeepTensors);
  };
  EXPECT_EQ(with_u32("llama.attention.head_count_kv", 3),
            "edited.gguf: llama.attention.head_count_kv: 3 does not divide the 4 query heads");
  EXPECT_EQ(with_u32("llama.attention.head_count", 6),
            "edited.gguf: llama.attention.head_count: 6 heads do not divide embedding_length 64");
  EXPECT_EQ(with_u32("llama.rope.dimension_count", 8),
            "edited.gguf: llama.rope.dimension_count: differs from the head size 16 (partial rotary embeddings "
            "are not supported)");
  EXPECT_EQ(with_u32("llama.block_count", 0), "edited.gguf: llama.block_count: must be positive, is 0");
  EXPECT_EQ(with_u32("llama.block_count", 3),
            "edited.gguf: llama.block_count: 3 blocks, but the file has tensors for 2 (blk.0 to blk.1)");
  EXPECT_EQ(with_u32("llama.vocab_size", 300),
            "edited.gguf: tensor 'token_embd.weight' has shape [64, 256], expected [64, 300]");
}

TEST(TransformerRefuses, AnUnsupportedRopeScaling) {
  const std::string error = load_error(
      replace_key("llama.rope.freq_base", [](test::GgufWriter& w) { w.add_string("llama.rope.scaling.type", "yarn"); }),
      kKeepTensors);
  EXPECT_EQ(error, "edited.gguf: llama.rope.scaling.type: yarn is not supported (supported: none, linear)");
}

TEST(TransformerRefuses, AWronglyTypedHyperparameter) {
  const std::string error = load_error(
      replace_key("llama.attention.layer_norm_rms_epsilon",
                  [](test::GgufWriter& w) { w.add_string("llama.attention.layer_norm_rms_epsilon", "small"); }),
      kKeepTensors);
  EXPECT_THAT(error, HasSubstr("llama.attention.layer_norm_rms_epsilon: expected float32, found string"));
}

}  // namespace
}  // namespace saycan::lm
