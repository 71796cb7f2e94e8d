// The .uvfa model file: a round trip gives the same model bit for bit, and every kind of bad
// file is refused with a message that says which kind, made by damaging a good file byte-wise.
#include "affordance/model_file.hpp"

#include "affordance_test_util.hpp"
#include "sim/binary_io.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace {

using namespace saycan::affordance;
using affordance_test::error_message;
using affordance_test::read_bytes;
using affordance_test::write_bytes;
using saycan::sim::fnv1a64;
using saycan::test::TempDir;

const std::string kLayout = R"({"state": {"robot": {"dim": 5}, "objects": {"count": 15, "dim": 12}},
                                "goal": {"family": 6, "category": 4, "mass": 1}})";

UvfaModel test_model() {
  UvfaModel m(UvfaShape{.state_dim = 7, .goal_dim = 4, .state_hidden = {6, 5}, .goal_hidden = {3}, .embedding = 4}, 21);
  for (auto* mlp : {&m.state_stream(), &m.goal_stream()})
    for (auto& l : mlp->layers()) l.bias.setRandom();
  m.bias() = 0.125f;
  return m;
}

// Byte offsets in a file of test_model() saved with kLayout and `metadata`.
struct Offsets {
  std::size_t metadata_size;
  std::size_t state_sizes() const { return 8 + 4 + 4 + kLayout.size() + 4 + metadata_size; }  // the count
  std::size_t goal_sizes() const { return state_sizes() + 4 + 4 * 4; }                        // 4 state sizes
  std::size_t weights() const { return goal_sizes() + 4 + 3 * 4 + 4 + 4; }                    // 3 goal sizes, k, b
};

void fix_checksum(std::vector<std::uint8_t>& bytes) {
  const std::uint64_t h = fnv1a64(std::span(bytes).first(bytes.size() - 8));
  for (int i = 0; i < 8; ++i)
    bytes[bytes.size() - 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h >> (8 * i));
}

void put_f32(std::vector<std::uint8_t>& bytes, std::size_t at, float v) {
  const auto u = std::bit_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(u >> (8 * i));
}

void put_u32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}

class ModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    save_model(path_, model_, kLayout, "{\"seed\": 21}");
    bytes_ = read_bytes(path_);
  }
  std::string refusal(const std::vector<std::uint8_t>& bytes) {
    write_bytes(bad_, bytes);
    return error_message<ModelFileError>([&] { load_model(bad_, kLayout); });
  }

  TempDir dir_;
  std::filesystem::path path_ = dir_ / "model.uvfa";
  std::filesystem::path bad_ = dir_ / "bad.uvfa";
  UvfaModel model_ = test_model();
  std::vector<std::uint8_t> bytes_;
  Offsets at_{std::string("{\"seed\": 21}").size()};
};

TEST_F(ModelFileTest, RoundTripGivesIdenticalOutputs) {
  const ModelFile f = load_model(path_, kLayout);
  EXPECT_EQ(f.layout, kLayout);
  EXPECT_EQ(f.metadata, "{\"seed\": 21}");
  EXPECT_EQ(f.model.state_stream().sizes(), (std::vector<int>{7, 6, 5, 4}));
  EXPECT_EQ(f.model.goal_stream().sizes(), (std::vector<int>{4, 3, 4}));
  EXPECT_EQ(f.model.bias(), 0.125f);
  const Eigen::MatrixXf s = Eigen::MatrixXf::Random(9, 7), g = Eigen::MatrixXf::Random(9, 4);
  EXPECT_EQ(f.model.predict(s, g), model_.predict(s, g));  // exactly: the weights are the same bits
  const Eigen::VectorXf one = s.row(0).transpose();
  EXPECT_EQ(f.model.embed_state(one.data()), model_.embed_state(one.data()));
  // The size is what the format says: header, weights, checksum.
  EXPECT_EQ(bytes_.size(), at_.weights() + 4 * (7 * 6 + 6 + 6 * 5 + 5 + 5 * 4 + 4 + 4 * 3 + 3 + 3 * 4 + 4) + 8);
  EXPECT_EQ(std::string(bytes_.begin(), bytes_.begin() + 8), "SAYCANUV");
}

TEST_F(ModelFileTest, SaveLeavesNoTemporaryFilesAndReplacesAtomically) {
  save_model(path_, test_model(), kLayout);  // over the existing file
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_.path())) {
    ++files;
    EXPECT_EQ(e.path().filename(), "model.uvfa");
  }
  EXPECT_EQ(files, 1);
  // A save that cannot complete (the target is a non-empty directory) leaves it as it was
  // and cleans up its temporary file.
  const auto blocker = dir_ / "blocker.uvfa";
  std::filesystem::create_directories(blocker / "inside");
  const std::string m = error_message<ModelFileError>([&] { save_model(blocker, model_, kLayout); });
  EXPECT_NE(m.find(blocker.string()), std::string::npos) << m;
  EXPECT_TRUE(std::filesystem::is_directory(blocker / "inside"));
  files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_.path())) ++files;
  EXPECT_EQ(files, 2);
  EXPECT_THROW(save_model(dir_ / "no" / "such" / "dir.uvfa", model_, kLayout), ModelFileError);
}

TEST_F(ModelFileTest, TruncatedAtAnyByteIsRefusedSayingWhere) {
  for (std::size_t cut = 0; cut < bytes_.size(); ++cut) {
    const std::string m = refusal({bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(cut)});
    EXPECT_NE(m.find("truncated at byte " + std::to_string(cut) + " while reading "), std::string::npos)
        << "cut at " << cut << ": " << m;
    EXPECT_NE(m.find(bad_.string()), std::string::npos) << m;
  }
  // Spot checks of what was being read.
  EXPECT_NE(refusal({bytes_.begin(), bytes_.begin() + 10}).find("while reading the format version"), std::string::npos);
  EXPECT_NE(refusal({bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(at_.weights() + 10)})
                .find("while reading the weights of layer 1 of the state stream"),
            std::string::npos);
  EXPECT_NE(refusal({bytes_.begin(), bytes_.end() - 3}).find("while reading the checksum"), std::string::npos);
}

TEST_F(ModelFileTest, WrongMagicIsNotAModel) {
  auto bytes = bytes_;
  bytes[2] = 'X';
  EXPECT_NE(refusal(bytes).find("not a saycan affordance model"), std::string::npos);
  EXPECT_NE(refusal({'{', '"'}).find("not a saycan affordance model"), std::string::npos);  // short, and not ours
  const std::string text = "some text that is long enough to have a version";
  EXPECT_NE(refusal({text.begin(), text.end()}).find("not a saycan affordance model"), std::string::npos);
}

TEST_F(ModelFileTest, OtherVersionIsRefusedNamingBoth) {
  auto bytes = bytes_;
  put_u32(bytes, 8, 3);
  fix_checksum(bytes);
  EXPECT_NE(refusal(bytes).find("saved by format version 3; this build reads version 1"), std::string::npos);
}

TEST_F(ModelFileTest, ChecksumMismatchIsRefused) {
  auto bytes = bytes_;
  bytes[at_.weights() + 17] ^= 0x04;  // a weight's low mantissa bit: still a finite float
  EXPECT_NE(refusal(bytes).find("checksum mismatch"), std::string::npos);
  bytes = bytes_;
  bytes.back() ^= 0x80;  // the checksum itself
  EXPECT_NE(refusal(bytes).find("checksum mismatch"), std::string::npos);
  bytes = bytes_;
  bytes[20] ^= 0x01;  // inside the layout text
  EXPECT_NE(refusal(bytes).find("checksum mismatch"), std::string::npos);
}

TEST_F(ModelFileTest, NonFiniteWeightsAreRefusedNamingTheWeight) {
  // Weight 5 of the first state layer (out 6 × in 7, row by row: output 0, input 5), NaN, with
  // the checksum made right again so that the NaN check is what fires.
  auto bytes = bytes_;
  put_f32(bytes, at_.weights() + 4 * 5, std::numeric_limits<float>::quiet_NaN());
  fix_checksum(bytes);
  std::string m = refusal(bytes);
  EXPECT_NE(m.find("weight 5 of layer 1 of the state stream is NaN"), std::string::npos) << m;
  EXPECT_NE(m.find(bad_.string()), std::string::npos) << m;
  // Weight 3 of the second state layer (5 × 6), after the first layer's 42 weights and 6 biases.
  bytes = bytes_;
  put_f32(bytes, at_.weights() + 4 * (42 + 6 + 3), std::numeric_limits<float>::quiet_NaN());
  fix_checksum(bytes);
  m = refusal(bytes);
  EXPECT_NE(m.find("weight 3 of layer 2 of the state stream is NaN"), std::string::npos) << m;
  // The goal stream's first bias, infinite. State stream: 42+6 + 30+5 + 20+4 floats.
  bytes = bytes_;
  put_f32(bytes, at_.weights() + 4 * (107 + 12), std::numeric_limits<float>::infinity());
  fix_checksum(bytes);
  m = refusal(bytes);
  EXPECT_NE(m.find("bias 0 of layer 1 of the goal stream is infinite"), std::string::npos) << m;
  // The scalar b.
  bytes = bytes_;
  put_f32(bytes, at_.weights() - 4, -std::numeric_limits<float>::infinity());
  fix_checksum(bytes);
  EXPECT_NE(refusal(bytes).find("the bias is infinite"), std::string::npos);
}

TEST_F(ModelFileTest, LayoutMismatchIsRefusedNamingWhatDiffers) {
  const std::string expected = R"({"state": {"robot": {"dim": 5}, "objects": {"count": 15, "dim": 14}},
                                   "goal": {"family": 6, "category": 4, "shape": 3}})";
  const std::string m = error_message<ModelFileError>([&] { load_model(path_, expected); });
  EXPECT_NE(m.find("feature layout mismatch"), std::string::npos) << m;
  EXPECT_NE(m.find("at /state/objects/dim the file has 12, this build expects 14"), std::string::npos) << m;
  EXPECT_NE(m.find("the file has /goal/mass, this build does not"), std::string::npos) << m;
  EXPECT_NE(m.find("the file lacks /goal/shape"), std::string::npos) << m;
  EXPECT_NE(m.find(path_.string()), std::string::npos) << m;
  // Equal as JSON is equal: whitespace and key order do not matter.
  EXPECT_NO_THROW(load_model(path_, R"({"goal":{"mass":1,"category":4,"family":6},
      "state":{"objects":{"dim":12,"count":15},"robot":{"dim":5}}})"));
  // Not JSON: compared as text, the message shows where.
  save_model(path_, model_, "state:v1 goal:v1");
  const std::string t = error_message<ModelFileError>([&] { load_model(path_, "state:v1 goal:v2"); });
  EXPECT_NE(t.find("first differ at character 15"), std::string::npos) << t;
  // read_model_file does not check the layout and returns it.
  EXPECT_EQ(read_model_file(path_).layout, "state:v1 goal:v1");
}

TEST_F(ModelFileTest, ImpossibleSizesAreRefusedBeforeUse) {
  auto bytes = bytes_;
  put_u32(bytes, at_.state_sizes(), 1000);  // layer count
  EXPECT_NE(refusal(bytes).find("the state stream has 1000 layer sizes"), std::string::npos);
  bytes = bytes_;
  put_u32(bytes, at_.goal_sizes() + 4, 0x7FFFFFFF);  // the goal stream's input size
  EXPECT_NE(refusal(bytes).find("layer size 0 of the goal stream is 2147483647"), std::string::npos);
  bytes = bytes_;
  put_u32(bytes, at_.state_sizes() + 8, 1u << 20);  // a hidden size: 7 × 2^20 floats are not in the file
  EXPECT_NE(refusal(bytes).find("truncated at byte " + std::to_string(bytes.size()) +
                                " while reading the weights of layer 1"),
            std::string::npos);
  bytes = bytes_;
  put_u32(bytes, at_.weights() - 8, 5);  // embedding size
  fix_checksum(bytes);
  EXPECT_NE(refusal(bytes).find("the embedding size is 5"), std::string::npos);
  bytes = bytes_;
  put_u32(bytes, 12, 0xFFFFFFF0u);  // the layout's length
  EXPECT_NE(refusal(bytes).find("while reading the feature layout"), std::string::npos);
}

TEST_F(ModelFileTest, TrailingBytesAndMissingFilesAreRefused) {
  auto bytes = bytes_;
  bytes.push_back(0);
  // The checksum is read where the format puts it, so the extra byte is reported as such.
  EXPECT_NE(refusal(bytes).find("1 unexpected bytes after the checksum"), std::string::npos);
  const std::string m = error_message<ModelFileError>([&] { load_model(dir_ / "absent.uvfa", kLayout); });
  EXPECT_NE(m.find("absent.uvfa: cannot be opened"), std::string::npos) << m;
  EXPECT_THROW(load_model(dir_.path(), kLayout), ModelFileError);  // a directory
}

}  // namespace
