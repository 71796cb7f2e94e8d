#include "affordance/model_file.hpp"

#include "affordance/layout_compare.hpp"
#include "base/byte_reader.hpp"
#include "sim/binary_io.hpp"

#include <cmath>
#include <vector>

namespace saycan::affordance {

using base::ByteReader;
using base::TruncatedRead;
using sim::ByteWriter;
using sim::fnv1a64;
using sim::read_file_after_magic;
using sim::write_file_atomically;

namespace {

// Far beyond any model this project trains, small enough that a garbled size is caught
// before it means anything.
constexpr std::uint32_t kMaxLayers = 64;
constexpr std::uint32_t kMaxLayerSize = 1u << 20;

const char* stream_name(bool state) { return state ? "state stream" : "goal stream"; }

void write_stream(ByteWriter& w, const Mlp& mlp) {
  for (const auto& layer : mlp.layers()) {
    for (Eigen::Index o = 0; o < layer.weight.rows(); ++o)
      for (Eigen::Index i = 0; i < layer.weight.cols(); ++i) w.f32(layer.weight(o, i));
    for (Eigen::Index o = 0; o < layer.bias.size(); ++o) w.f32(layer.bias(o));
  }
}

// A field that is present but impossible; parse() adds the path.
struct Invalid {
  std::string reason;
};

std::vector<int> read_sizes(ByteReader& r, bool state) {
  const std::string what = std::string("the layer sizes of the ") + stream_name(state);
  const std::uint32_t n = r.u32("the layer count of the " + std::string(stream_name(state)));
  if (n < 2 || n > kMaxLayers)
    throw Invalid{"the " + std::string(stream_name(state)) + " has " + std::to_string(n) +
                  " layer sizes (expected 2 to " + std::to_string(kMaxLayers) + ")"};
  r.need(4 * static_cast<std::size_t>(n), what);
  std::vector<int> sizes;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t s = r.u32(what);
    if (s < 1 || s > kMaxLayerSize)
      throw Invalid{"layer size " + std::to_string(i) + " of the " + stream_name(state) + " is " + std::to_string(s) +
                    " (expected 1 to " + std::to_string(kMaxLayerSize) + ")"};
    sizes.push_back(static_cast<int>(s));
  }
  return sizes;
}

std::vector<DenseLayer> read_layers(ByteReader& r, const std::vector<int>& sizes, bool state) {
  std::vector<DenseLayer> layers;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    const std::string where = " of layer " + std::to_string(l + 1) + " of the " + stream_name(state);
    // Sizes are at most 2^20, so the product fits in 64 bits; checked before allocating.
    r.need(4 * (static_cast<std::size_t>(in) * static_cast<std::size_t>(out) + static_cast<std::size_t>(out)),
           "the weights" + where);
    DenseLayer layer{Eigen::MatrixXf(out, in), Eigen::VectorXf(out)};
    std::vector<float> row(static_cast<std::size_t>(in));
    for (int o = 0; o < out; ++o) {
      r.f32s(row.data(), row.size(), "the weights" + where);
      for (int i = 0; i < in; ++i) layer.weight(o, i) = row[static_cast<std::size_t>(i)];
    }
    r.f32s(layer.bias.data(), static_cast<std::size_t>(out), "the biases" + where);
    layers.push_back(std::move(layer));
  }
  return layers;
}

// Weights are numbered as stored: row by row, from 0.
std::string first_non_finite(const std::vector<DenseLayer>& layers, bool state) {
  auto kind = [](float v) { return std::isnan(v) ? "NaN" : "infinite"; };
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const auto& w = layers[l].weight;
    const std::string where = " of layer " + std::to_string(l + 1) + " of the " + stream_name(state) + " is ";
    for (Eigen::Index o = 0; o < w.rows(); ++o)
      for (Eigen::Index i = 0; i < w.cols(); ++i)
        if (!std::isfinite(w(o, i))) return "weight " + std::to_string(o * w.cols() + i) + where + kind(w(o, i));
    for (Eigen::Index o = 0; o < layers[l].bias.size(); ++o)
      if (!std::isfinite(layers[l].bias(o))) return "bias " + std::to_string(o) + where + kind(layers[l].bias(o));
  }
  return {};
}

ModelFile parse(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  auto fail = [&](const std::string& reason) { return ModelFileError(path, reason); };
  ByteReader r(bytes);
  try {
    // A short file whose bytes are not the magic's start is another kind of file, not a cut one.
    const std::size_t have = std::min(bytes.size(), kModelFileMagic.size());
    if (std::string_view(reinterpret_cast<const char*>(bytes.data()), have) != kModelFileMagic.substr(0, have))
      throw fail("not a saycan affordance model (no \"SAYCANUV\" at the start)");
    r.raw(kModelFileMagic.size(), "the magic bytes");
    const std::uint32_t version = r.u32("the format version");
    if (version != kModelFileVersion)
      throw fail("saved by format version " + std::to_string(version) + "; this build reads version " +
                 std::to_string(kModelFileVersion));
    ModelFile f;
    f.layout = r.string("the feature layout");
    f.metadata = r.string("the metadata");
    const auto state_sizes = read_sizes(r, true);
    const auto goal_sizes = read_sizes(r, false);
    const std::uint32_t k = r.u32("the embedding size");
    if (static_cast<std::uint32_t>(state_sizes.back()) != k || static_cast<std::uint32_t>(goal_sizes.back()) != k)
      throw fail("the streams end in " + std::to_string(state_sizes.back()) + " (state) and " +
                 std::to_string(goal_sizes.back()) + " (goal) units, the embedding size is " + std::to_string(k));
    const float bias = r.f32("the bias");
    auto state_layers = read_layers(r, state_sizes, true);
    auto goal_layers = read_layers(r, goal_sizes, false);
    const std::uint64_t computed = fnv1a64(r.consumed());
    const std::uint64_t stored = r.u64("the checksum");
    if (stored != computed) throw fail("checksum mismatch (the file is damaged)");
    if (r.remaining() != 0)
      throw fail(std::to_string(r.remaining()) + " unexpected bytes after the checksum at byte " +
                 std::to_string(r.offset()));
    if (!std::isfinite(bias)) throw fail(std::string("the bias is ") + (std::isnan(bias) ? "NaN" : "infinite"));
    for (bool state : {true, false}) {
      const std::string bad = first_non_finite(state ? state_layers : goal_layers, state);
      if (!bad.empty()) throw fail(bad);
    }
    f.model = UvfaModel(Mlp(std::move(state_layers)), Mlp(std::move(goal_layers)), bias);
    return f;
  } catch (const TruncatedRead& t) {
    throw fail("truncated at byte " + std::to_string(t.end) + " while reading " + t.what);
  } catch (const Invalid& e) {
    throw fail(e.reason);
  }
}

}  // namespace

void save_model(const std::filesystem::path& path, const UvfaModel& model, std::string_view layout,
                std::string_view metadata) {
  const Mlp& phi = model.state_stream();
  const Mlp& psi = model.goal_stream();
  if (phi.layers().empty() || psi.layers().empty()) throw ModelFileError(path, "cannot save an empty model");
  ByteWriter w;
  w.raw(kModelFileMagic);
  w.u32(kModelFileVersion);
  w.string(layout);
  w.string(metadata);
  for (const Mlp* mlp : {&phi, &psi}) {
    w.u32(static_cast<std::uint32_t>(mlp->sizes().size()));
    for (int s : mlp->sizes()) w.u32(static_cast<std::uint32_t>(s));
  }
  w.u32(static_cast<std::uint32_t>(model.embedding_size()));
  w.f32(model.bias());
  write_stream(w, phi);
  write_stream(w, psi);
  w.checksum();
  try {
    write_file_atomically(path, w.bytes());
  } catch (const std::runtime_error& e) {
    throw ModelFileError(path, e.what());
  }
}

ModelFile read_model_file(const std::filesystem::path& path) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_file_after_magic(path, kModelFileMagic, kMaxModelFileBytes, "an affordance model");
  } catch (const std::runtime_error& e) {
    throw ModelFileError(path, e.what());
  }
  return parse(path, bytes);
}

ModelFile load_model(const std::filesystem::path& path, std::string_view expected_layout) {
  ModelFile f = read_model_file(path);
  const std::string difference = describe_layout_difference(f.layout, expected_layout);
  if (!difference.empty())
    throw ModelFileError(path, "feature layout mismatch (the model was trained on other features): " + difference);
  return f;
}

}  // namespace saycan::affordance
