#include "lm/gguf_file.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <system_error>

#include "lm/gguf_error.hpp"
#include "lm/gguf_reader.hpp"

namespace saycan::lm {

static_assert(std::endian::native == std::endian::little, "the reader views GGUF's little-endian data in place");

namespace {

constexpr std::uint64_t kMinStringBytes = 8;  // its length field
constexpr std::uint64_t kMinArrayBytes = 12;  // element type + count
// key (length field) + value type + the smallest value.
constexpr std::uint64_t kMinEntryBytes = kMinStringBytes + 4 + 1;
// name (length field) + n_dims + one dim + type + offset.
constexpr std::uint64_t kMinTensorInfoBytes = kMinStringBytes + 4 + 8 + 4 + 8;

std::uint64_t min_value_bytes(GgufValueType type) {
  if (type == GgufValueType::String) return kMinStringBytes;
  if (type == GgufValueType::Array) return kMinArrayBytes;
  return gguf_scalar_size(type);
}

std::string printable(std::span<const std::byte> bytes) {
  std::string text;
  for (std::byte b : bytes) {
    const auto c = std::to_integer<unsigned char>(b);
    if (c >= 0x20 && c < 0x7f) {
      text += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      text += "\\x";
      text += kHex[c >> 4];
      text += kHex[c & 15];
    }
  }
  return text;
}

class Parser {
 public:
  Parser(GgufReader& reader, const GgufLimits& limits) : reader_(reader), limits_(limits) {}

  GgufValueType read_type(const char* what) {
    const std::uint64_t at = reader_.offset();
    const auto id = reader_.u32(what);
    if (!is_gguf_value_type(id)) reader_.fail_at(at, "unknown value type id " + std::to_string(id));
    return static_cast<GgufValueType>(id);
  }

  GgufValue read_value(GgufValueType type) {
    switch (type) {
      case GgufValueType::String: return GgufValue::string(reader_.read_string("string value"));
      case GgufValueType::Array: return GgufValue::array(read_array(0));
      default: return GgufValue::scalar(type, reader_.take(gguf_scalar_size(type), "value"));
    }
  }

 private:
  GgufArray read_array(std::uint32_t depth) {
    if (depth >= limits_.max_array_depth) {
      reader_.fail("arrays nested deeper than " + std::to_string(limits_.max_array_depth));
    }
    GgufArray array;
    array.element_type = read_type("array element type");
    const std::uint64_t at = reader_.offset();
    array.size = reader_.u64("array length");
    // Bounding the count by the bytes left bounds every allocation below by the file size.
    const std::uint64_t min_bytes = min_value_bytes(array.element_type);
    if (array.size > limits_.max_array_elements || array.size > reader_.remaining() / min_bytes) {
      reader_.fail_at(at, "array of " + std::to_string(array.size) + " " +
                              std::string(gguf_value_type_name(array.element_type)) + " elements cannot fit in the " +
                              std::to_string(reader_.remaining()) + " bytes left (limit " +
                              std::to_string(limits_.max_array_elements) + " elements)");
    }
    switch (array.element_type) {
      case GgufValueType::String:
        array.strings.reserve(array.size);
        for (std::uint64_t i = 0; i < array.size; ++i) array.strings.push_back(reader_.read_string("string element"));
        break;
      case GgufValueType::Array:
        array.arrays.reserve(array.size);
        for (std::uint64_t i = 0; i < array.size; ++i) array.arrays.push_back(read_array(depth + 1));
        break;
      default: array.scalars = reader_.take(array.size * min_bytes, "array elements");
    }
    return array;
  }

  GgufReader& reader_;
  const GgufLimits& limits_;
};

std::uint64_t checked_mul(std::uint64_t a, std::uint64_t b, const GgufReader& reader, std::uint64_t at,
                          const char* what) {
  std::uint64_t result = 0;
  if (__builtin_mul_overflow(a, b, &result)) reader.fail_at(at, std::string(what) + " overflows 64 bits");
  return result;
}

// Two tensors sharing bytes would alias weights that ggml's writers never alias; such a file
// was made by hand or damaged.
void refuse_overlaps(const std::vector<GgufTensor>& tensors, GgufReader& reader) {
  std::vector<const GgufTensor*> by_offset;
  by_offset.reserve(tensors.size());
  for (const GgufTensor& tensor : tensors) {
    if (tensor.n_bytes > 0) by_offset.push_back(&tensor);
  }
  std::sort(by_offset.begin(), by_offset.end(), [](const GgufTensor* a, const GgufTensor* b) {
    return a->offset != b->offset ? a->offset < b->offset : a->info_offset < b->info_offset;
  });
  for (std::size_t i = 1; i < by_offset.size(); ++i) {
    const GgufTensor& before = *by_offset[i - 1];
    const GgufTensor& tensor = *by_offset[i];
    if (tensor.offset < before.offset + before.n_bytes) {
      reader.set_context("tensor '" + std::string(tensor.name) + "'");
      reader.fail_at(tensor.info_offset, "data [" + std::to_string(tensor.offset) + ", +" +
                                             std::to_string(tensor.n_bytes) + ") overlaps tensor '" +
                                             std::string(before.name) + "' at [" + std::to_string(before.offset) +
                                             ", +" + std::to_string(before.n_bytes) + ")");
    }
  }
}

}  // namespace

GgufFile GgufFile::open(const std::filesystem::path& path, const GgufLimits& limits) {
  GgufFile file;
  file.source_ = path.string();
  try {
    file.mapping_.emplace(path);
  } catch (const std::system_error& error) {
    throw GgufError(error.what());
  }
  file.bytes_ = file.mapping_->bytes();
  file.parse(limits);
  return file;
}

GgufFile GgufFile::from_bytes(std::span<const std::byte> bytes, std::string source_name, const GgufLimits& limits) {
  GgufFile file;
  file.source_ = std::move(source_name);
  file.bytes_ = bytes;
  file.parse(limits);
  return file;
}

void GgufFile::parse(const GgufLimits& limits) {
  GgufReader reader(bytes_, source_);
  Parser parser(reader, limits);

  // --- header ---
  const auto magic = reader.take(4, "magic");
  if (std::memcmp(magic.data(), "GGUF", 4) != 0) {
    reader.fail_at(0, "not a GGUF file: magic is \"" + printable(magic) + "\", expected \"GGUF\"");
  }
  version_ = reader.u32("version");
  if (version_ != 2 && version_ != 3) {
    std::string message = "unsupported GGUF version " + std::to_string(version_) + " (supported: 2, 3)";
    if (version_ == 1) message += "; version 1 files must be converted with a newer llama.cpp";
    const std::uint32_t swapped = __builtin_bswap32(version_);
    if (swapped == 2 || swapped == 3) message += "; this looks like a big-endian file";
    reader.fail_at(4, message);
  }
  const std::uint64_t tensor_count_at = reader.offset();
  const auto tensor_count = reader.u64("tensor count");
  const std::uint64_t metadata_count_at = reader.offset();
  const auto metadata_count = reader.u64("metadata count");
  if (metadata_count > limits.max_metadata || metadata_count > reader.remaining() / kMinEntryBytes) {
    reader.fail_at(metadata_count_at, "metadata count " + std::to_string(metadata_count) +
                                          " is more than the file can hold (limit " +
                                          std::to_string(limits.max_metadata) + ")");
  }
  if (tensor_count > limits.max_tensors || tensor_count > reader.remaining() / kMinTensorInfoBytes) {
    reader.fail_at(tensor_count_at, "tensor count " + std::to_string(tensor_count) +
                                        " is more than the file can hold (limit " + std::to_string(limits.max_tensors) +
                                        ")");
  }

  // --- metadata ---
  metadata_.reserve(metadata_count);
  for (std::uint64_t i = 0; i < metadata_count; ++i) {
    reader.set_context("metadata entry #" + std::to_string(i));
    const std::uint64_t entry_at = reader.offset();
    const std::string_view key = reader.read_string("key");
    reader.set_context("metadata key '" + std::string(key) + "'");
    if (metadata_index_.contains(key)) reader.fail_at(entry_at, "duplicate key");
    const GgufValueType type = parser.read_type("value type");
    metadata_.push_back({key, parser.read_value(type)});
    metadata_index_.emplace(key, metadata_.size() - 1);
  }

  if (find("general.alignment") != nullptr) {
    alignment_ = get<std::uint32_t>("general.alignment");
    if (!std::has_single_bit(alignment_)) {
      fail_key("general.alignment", "alignment " + std::to_string(alignment_) + " is not a power of two");
    }
  }

  // --- tensor infos ---
  tensors_.reserve(tensor_count);
  for (std::uint64_t i = 0; i < tensor_count; ++i) {
    reader.set_context("tensor #" + std::to_string(i));
    GgufTensor tensor;
    tensor.info_offset = reader.offset();
    tensor.name = reader.read_string("name");
    reader.set_context("tensor '" + std::string(tensor.name) + "'");
    if (tensor_index_.contains(tensor.name)) reader.fail_at(tensor.info_offset, "duplicate tensor name");
    const std::uint64_t dims_at = reader.offset();
    tensor.n_dims = reader.u32("dimension count");
    if (tensor.n_dims > kGgufMaxDims) {
      reader.fail_at(dims_at,
                     std::to_string(tensor.n_dims) + " dimensions (at most " + std::to_string(kGgufMaxDims) + ")");
    }
    tensor.n_elements = 1;
    for (std::uint32_t d = 0; d < tensor.n_dims; ++d) {
      const std::uint64_t at = reader.offset();
      tensor.dims[d] = reader.u64("dimension");
      // ggml counts elements in int64.
      tensor.n_elements = checked_mul(tensor.n_elements, tensor.dims[d], reader, at, "element count");
      if (tensor.n_elements > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        reader.fail_at(at, "element count overflows int64");
      }
    }
    const std::uint64_t type_at = reader.offset();
    const auto type_id = reader.u32("type");
    const std::optional<GgmlType> type = ggml_type_from_id(type_id);
    if (!type) reader.fail_at(type_at, "unknown tensor type id " + std::to_string(type_id));
    tensor.type = *type;
    const GgmlTypeTraits& traits = ggml_type_traits(tensor.type);
    if (tensor.dims[0] % traits.block_size != 0) {
      reader.fail_at(dims_at, "row length " + std::to_string(tensor.dims[0]) + " is not a multiple of " +
                                  std::string(traits.name) + "'s block size " + std::to_string(traits.block_size));
    }
    tensor.n_bytes =
        checked_mul(tensor.n_elements / traits.block_size, traits.bytes_per_block, reader, dims_at, "byte size");
    tensor.offset = reader.u64("data offset");
    tensors_.push_back(tensor);
    tensor_index_.emplace(tensor.name, tensors_.size() - 1);
  }

  // --- data section ---
  // A file without tensors may end right after its infos, before the padding.
  const std::uint64_t infos_end = reader.offset();
  data_offset_ = infos_end + (alignment_ - infos_end % alignment_) % alignment_;
  const std::uint64_t data_size = data_offset_ < bytes_.size() ? bytes_.size() - data_offset_ : 0;
  for (GgufTensor& tensor : tensors_) {
    reader.set_context("tensor '" + std::string(tensor.name) + "'");
    if (tensor.offset % alignment_ != 0) {
      reader.fail_at(tensor.info_offset, "data offset " + std::to_string(tensor.offset) +
                                             " is not a multiple of the alignment " + std::to_string(alignment_));
    }
    if (tensor.offset > data_size || tensor.n_bytes > data_size - tensor.offset) {
      reader.fail_at(tensor.info_offset,
                     "data [" + std::to_string(tensor.offset) + ", +" + std::to_string(tensor.n_bytes) +
                         ") extends past the end of the data section (" + std::to_string(data_size) +
                         " bytes from byte " + std::to_string(data_offset_) + ")");
    }
    tensor.data = bytes_.subspan(data_offset_ + tensor.offset, tensor.n_bytes);
  }
  refuse_overlaps(tensors_, reader);
}

// --- metadata accessors ---

bool GgufFile::has(std::string_view key) const { return metadata_index_.contains(key); }

const GgufValue* GgufFile::find(std::string_view key) const {
  const auto it = metadata_index_.find(key);
  return it == metadata_index_.end() ? nullptr : &metadata_[it->second].value;
}

void GgufFile::fail_key(std::string_view key, const std::string& message) const {
  throw GgufError(source_ + ": " + std::string(key) + ": " + message);
}

const GgufValue& GgufFile::value(std::string_view key) const {
  const GgufValue* found = find(key);
  if (found == nullptr) fail_key(key, "missing metadata key");
  return *found;
}

template <class T> T GgufFile::get(std::string_view key) const {
  const GgufValue& found = value(key);
  try {
    return found.as<T>();
  } catch (const GgufError& error) {
    fail_key(key, error.what());
  }
}

template <class T> std::optional<T> GgufFile::get_optional(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return get<T>(key);
}

template <class T> std::vector<T> GgufFile::get_array(std::string_view key) const {
  const GgufValue& found = value(key);
  try {
    return found.as_array<T>();
  } catch (const GgufError& error) {
    fail_key(key, error.what());
  }
}

const GgufArray& GgufFile::get_raw_array(std::string_view key) const {
  const GgufValue& found = value(key);
  try {
    return found.array();
  } catch (const GgufError& error) {
    fail_key(key, error.what());
  }
}

std::int64_t GgufFile::get_integer(std::string_view key) const {
  const GgufValue& found = value(key);
  try {
    return found.as_integer();
  } catch (const GgufError& error) {
    fail_key(key, error.what());
  }
}

// --- tensors ---

const GgufTensor* GgufFile::find_tensor(std::string_view name) const {
  const auto it = tensor_index_.find(name);
  return it == tensor_index_.end() ? nullptr : &tensors_[it->second];
}

const GgufTensor& GgufFile::tensor(std::string_view name) const {
  const GgufTensor* found = find_tensor(name);
  if (found == nullptr) throw GgufError(source_ + ": tensor '" + std::string(name) + "' not found");
  return *found;
}

#define SAYCAN_GGUF_INSTANTIATE(T)                                             \
  template T GgufFile::get<T>(std::string_view) const;                         \
  template std::optional<T> GgufFile::get_optional<T>(std::string_view) const; \
  template std::vector<T> GgufFile::get_array<T>(std::string_view) const;
SAYCAN_GGUF_VALUE_TYPES(SAYCAN_GGUF_INSTANTIATE)
#undef SAYCAN_GGUF_INSTANTIATE

}  // namespace saycan::lm
