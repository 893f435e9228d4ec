#include "hlsm/core/safetensors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

namespace hlsm {

// Tensors are read and written by memcpy of the host's bytes; the format is little-endian.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "safetensors I/O assumes little-endian");

namespace {

using Json = nlohmann::json;

constexpr std::size_t kLengthBytes = 8;
constexpr std::size_t kAlignment = 8;
// The reference implementation's limit on the header, which guards against a huge length.
constexpr std::uint64_t kMaxHeaderBytes = 100'000'000;
constexpr std::string_view kMetadataKey = "__metadata__";

struct DTypeInfo {
  DType dtype;
  std::string_view name;
  std::size_t size;
};

constexpr DTypeInfo kDTypes[] = {
    {DType::kBool, "BOOL", 1}, {DType::kU8, "U8", 1},   {DType::kI8, "I8", 1},
    {DType::kI16, "I16", 2},   {DType::kF16, "F16", 2}, {DType::kBF16, "BF16", 2},
    {DType::kI32, "I32", 4},   {DType::kF32, "F32", 4}, {DType::kF64, "F64", 8},
    {DType::kI64, "I64", 8},
};

const DTypeInfo& info(DType dtype) {
  for (const DTypeInfo& entry : kDTypes) {
    if (entry.dtype == dtype) {
      return entry;
    }
  }
  throw Error("safetensors: invalid DType value");
}

std::optional<DType> parse_dtype(std::string_view name) {
  for (const DTypeInfo& entry : kDTypes) {
    if (entry.name == name) {
      return entry.dtype;
    }
  }
  return std::nullopt;
}

std::string supported_dtypes() {
  std::string list;
  for (const DTypeInfo& entry : kDTypes) {
    list += (list.empty() ? "" : ", ") + std::string(entry.name);
  }
  return list;
}

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    text += (i == 0 ? "" : ", ") + std::to_string(shape[i]);
  }
  return text + "]";
}

// product(shape) * element_size, or nullopt if it overflows 64 bits.
std::optional<std::uint64_t> byte_count(const std::vector<std::int64_t>& shape,
                                        std::size_t element_size) {
  std::uint64_t total = element_size;
  for (const std::int64_t dim : shape) {
    if (__builtin_mul_overflow(total, static_cast<std::uint64_t>(dim), &total)) {
      return std::nullopt;
    }
  }
  return total;
}

// A non-negative JSON integer, or nullopt for anything else (a negative number, a
// fraction, a string).
std::optional<std::uint64_t> unsigned_integer(const Json& value) {
  if (value.is_number_unsigned()) {
    return value.get<std::uint64_t>();
  }
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(value.get<std::int64_t>());
  }
  return std::nullopt;
}

// One tensor's header entry, checked on its own; `begin`/`end` relative to the buffer.
struct Entry {
  SafeTensor tensor;
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
};

const Json& member(const Json& entry, const std::string& name, const char* key,
                   const std::string& file) {
  const auto it = entry.find(key);
  if (it == entry.end()) {
    throw DataError(file, name + "." + key, "missing from the tensor's header entry");
  }
  return *it;
}

std::vector<std::int64_t> parse_shape(const Json& value, const std::string& field,
                                      const std::string& file) {
  if (!value.is_array()) {
    throw DataError(file, field, "not an array of dimensions: " + value.dump());
  }
  std::vector<std::int64_t> shape;
  for (const Json& dim : value) {
    if (!dim.is_number_integer()) {
      throw DataError(file, field, "dimension " + dim.dump() + " is not an integer");
    }
    if (!dim.is_number_unsigned()) {
      throw DataError(file, field, "dimension " + dim.dump() + " is negative");
    }
    if (dim.get<std::uint64_t>() > std::uint64_t{INT64_MAX}) {
      throw DataError(file, field, "dimension " + dim.dump() + " is too large");
    }
    shape.push_back(dim.get<std::int64_t>());
  }
  return shape;
}

Entry parse_entry(const std::string& name, const Json& entry, const std::string& file) {
  if (!entry.is_object()) {
    throw DataError(file, name, "the header entry is not an object: " + entry.dump());
  }
  Entry out;
  out.tensor.name = name;
  const Json& dtype = member(entry, name, "dtype", file);
  const auto parsed = dtype.is_string() ? parse_dtype(dtype.get<std::string>()) : std::nullopt;
  if (!parsed) {
    throw DataError(
        file, name + ".dtype",
        "unsupported dtype " + dtype.dump() + " (supported: " + supported_dtypes() + ")");
  }
  out.tensor.dtype = *parsed;
  out.tensor.shape = parse_shape(member(entry, name, "shape", file), name + ".shape", file);

  const std::string offsets_field = name + ".data_offsets";
  const Json& offsets = member(entry, name, "data_offsets", file);
  const auto begin =
      offsets.is_array() && offsets.size() == 2 ? unsigned_integer(offsets[0]) : std::nullopt;
  const auto end = begin ? unsigned_integer(offsets[1]) : std::nullopt;
  if (!begin || !end || *end < *begin) {
    throw DataError(file, offsets_field,
                    "not [begin, end] with 0 <= begin <= end: " + offsets.dump());
  }
  out.begin = *begin;
  out.end = *end;
  const auto expected = byte_count(out.tensor.shape, dtype_size(out.tensor.dtype));
  if (!expected || *expected != out.end - out.begin) {
    throw DataError(file, offsets_field,
                    "the range holds " + std::to_string(out.end - out.begin) + " bytes but shape " +
                        shape_text(out.tensor.shape) + " of " +
                        std::string(dtype_name(out.tensor.dtype)) + " needs " +
                        (expected ? std::to_string(*expected) : std::string("more than 2^64")));
  }
  return out;
}

std::map<std::string, std::string> parse_metadata(const Json& value, const std::string& file) {
  const std::string field(kMetadataKey);
  if (!value.is_object()) {
    throw DataError(file, field, "not an object of strings: " + value.dump());
  }
  std::map<std::string, std::string> metadata;
  for (const auto& [key, text] : value.items()) {
    if (!text.is_string()) {
      throw DataError(file, std::string(field).append(".").append(key),
                      "not a string: " + text.dump());
    }
    metadata.emplace(key, text.get<std::string>());
  }
  return metadata;
}

// The spec's layout rule: sorted by offset, the tensors tile the buffer exactly, from 0 to
// its last byte, with no overlap and no hole; and the file holds the whole buffer.
void check_layout(std::vector<const Entry*> entries, std::uint64_t buffer_size,
                  const std::string& file) {
  std::sort(entries.begin(), entries.end(), [](const Entry* a, const Entry* b) {
    return a->begin != b->begin ? a->begin < b->begin : a->end < b->end;
  });
  std::uint64_t covered = 0;
  const Entry* previous = nullptr;
  for (const Entry* entry : entries) {
    const std::string field = entry->tensor.name + ".data_offsets";
    if (entry->begin < covered) {
      throw DataError(file, field,
                      "bytes [" + std::to_string(entry->begin) + ", " + std::to_string(entry->end) +
                          ") overlap tensor '" + previous->tensor.name + "'");
    }
    if (entry->begin > covered) {
      throw DataError(file, field,
                      "bytes [" + std::to_string(covered) + ", " + std::to_string(entry->begin) +
                          ") before this tensor belong to no tensor (a hole in the buffer)");
    }
    covered = entry->end;
    previous = entry;
  }
  if (covered > buffer_size) {
    throw DataError(file, previous->tensor.name + ".data_offsets",
                    "the tensor ends at byte " + std::to_string(covered) + " of the data but the " +
                        "file holds only " + std::to_string(buffer_size) +
                        " data bytes: the file is truncated");
  }
  if (covered < buffer_size) {
    throw DataError(file, "data",
                    "the last " + std::to_string(buffer_size - covered) +
                        " bytes of the data belong to no tensor (the tensors cover " +
                        std::to_string(covered) + " of " + std::to_string(buffer_size) + ")");
  }
}

// The header's length from the first 8 bytes, checked against the file's size.
std::uint64_t header_length(const std::string& bytes, const std::string& file) {
  if (bytes.size() < kLengthBytes) {
    throw DataError(file, "header length",
                    "the file has " + std::to_string(bytes.size()) +
                        " bytes, fewer than the 8 of the header length: not a safetensors file");
  }
  std::uint64_t length = 0;
  std::memcpy(&length, bytes.data(), kLengthBytes);
  if (length > bytes.size() - kLengthBytes) {
    throw DataError(file, "header length",
                    std::to_string(length) + " bytes of header run past the end of the file (" +
                        std::to_string(bytes.size()) + " bytes): truncated or not safetensors");
  }
  if (length > kMaxHeaderBytes) {
    throw DataError(file, "header length",
                    std::to_string(length) + " bytes exceeds the limit of 100 MB");
  }
  return length;
}

Json parse_header(std::string_view text, const std::string& file) {
  Json header;
  try {
    header = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    throw DataError(file, "header", std::string("malformed JSON: ") + e.what());
  }
  if (!header.is_object()) {
    throw DataError(file, "header", "not a JSON object: " + header.dump().substr(0, 80));
  }
  return header;
}

}  // namespace

std::string_view dtype_name(DType dtype) {
  return info(dtype).name;
}

std::size_t dtype_size(DType dtype) {
  return info(dtype).size;
}

std::int64_t SafeTensor::element_count() const {
  std::int64_t count = 1;
  for (const std::int64_t dim : shape) {
    count *= dim;
  }
  return count;
}

SafeTensorsFile SafeTensorsFile::load(const std::filesystem::path& path) {
  return parse(read_file(path), path.string());
}

SafeTensorsFile SafeTensorsFile::parse(std::string bytes, const std::string& file) {
  const std::uint64_t length = header_length(bytes, file);
  const Json header = parse_header(std::string_view(bytes).substr(kLengthBytes, length), file);

  SafeTensorsFile out;
  out.file_ = file;
  std::vector<Entry> entries;
  for (const auto& [name, value] : header.items()) {
    if (name == kMetadataKey) {
      out.metadata_ = parse_metadata(value, file);
    } else {
      entries.push_back(parse_entry(name, value, file));
    }
  }
  std::vector<const Entry*> order;
  order.reserve(entries.size());
  for (const Entry& entry : entries) {
    order.push_back(&entry);
  }
  const std::size_t data_start = kLengthBytes + length;
  check_layout(std::move(order), bytes.size() - data_start, file);

  // The tensors point into the buffer only once it has its final home.
  out.bytes_ = std::make_shared<const std::string>(std::move(bytes));
  const auto* data = reinterpret_cast<const std::uint8_t*>(out.bytes_->data()) + data_start;
  for (Entry& entry : entries) {
    entry.tensor.data = data + entry.begin;
    entry.tensor.size_bytes = entry.end - entry.begin;
    const std::string name = entry.tensor.name;
    out.tensors_.emplace(name, std::move(entry.tensor));
  }
  return out;
}

const SafeTensor& SafeTensorsFile::at(const std::string& name) const {
  const auto it = tensors_.find(name);
  if (it == tensors_.end()) {
    throw DataError(
        file_, name,
        "no such tensor (the file holds " + std::to_string(tensors_.size()) + " tensors)");
  }
  return it->second;
}

bool SafeTensorsFile::contains(const std::string& name) const {
  return tensors_.count(name) != 0;
}

std::vector<std::string> SafeTensorsFile::names() const {
  std::vector<std::string> names;
  names.reserve(tensors_.size());
  for (const auto& [name, tensor] : tensors_) {
    names.push_back(name);
  }
  return names;  // std::map keeps them sorted
}

float f16_to_float(std::uint16_t bits) {
  const bool negative = (bits & 0x8000U) != 0;
  const std::uint32_t exponent = (bits >> 10) & 0x1FU;
  const std::uint32_t mantissa = bits & 0x3FFU;
  float magnitude = 0.0F;
  if (exponent == 0) {
    magnitude = std::ldexp(static_cast<float>(mantissa), -24);  // zero or subnormal: exact
  } else if (exponent == 0x1F) {
    magnitude = mantissa == 0 ? std::numeric_limits<float>::infinity()
                              : std::numeric_limits<float>::quiet_NaN();
  } else {
    // A normal half: rebias the exponent (15 to 127) and widen the mantissa (10 to 23 bits).
    const std::uint32_t out = ((exponent + 112U) << 23) | (mantissa << 13);
    std::memcpy(&magnitude, &out, sizeof(out));
  }
  return negative ? -magnitude : magnitude;
}

float bf16_to_float(std::uint16_t bits) {
  // A bfloat16 is the top half of a float.
  const std::uint32_t out = static_cast<std::uint32_t>(bits) << 16;
  float value = 0.0F;
  std::memcpy(&value, &out, sizeof(out));
  return value;
}

std::vector<float> tensor_floats(const SafeTensor& tensor, const std::string& file) {
  const std::size_t count = tensor.size_bytes / dtype_size(tensor.dtype);
  std::vector<float> values(count);
  if (tensor.dtype == DType::kF32) {
    if (count != 0) {
      std::memcpy(values.data(), tensor.data, tensor.size_bytes);
    }
    return values;
  }
  if (tensor.dtype != DType::kF16 && tensor.dtype != DType::kBF16) {
    throw DataError(file, tensor.name,
                    "dtype " + std::string(dtype_name(tensor.dtype)) +
                        " cannot be read as float (F32, F16 or BF16 can)");
  }
  const bool half = tensor.dtype == DType::kF16;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint16_t bits = 0;
    std::memcpy(&bits, tensor.data + 2 * i, sizeof(bits));
    values[i] = half ? f16_to_float(bits) : bf16_to_float(bits);
  }
  return values;
}

namespace {

template <typename T>
void widen(const SafeTensor& tensor, std::vector<std::int64_t>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    T value{};
    std::memcpy(&value, tensor.data + sizeof(T) * i, sizeof(T));
    values[i] =
        static_cast<std::int64_t>(value);  // NOLINT(bugprone-signed-char-misuse): I8 is signed
  }
}

}  // namespace

std::vector<std::int64_t> tensor_int64s(const SafeTensor& tensor, const std::string& file) {
  std::vector<std::int64_t> values(tensor.size_bytes / dtype_size(tensor.dtype));
  switch (tensor.dtype) {
    case DType::kI64:
      widen<std::int64_t>(tensor, values);
      break;
    case DType::kI32:
      widen<std::int32_t>(tensor, values);
      break;
    case DType::kI16:
      widen<std::int16_t>(tensor, values);
      break;
    case DType::kI8:
      widen<std::int8_t>(tensor, values);
      break;
    case DType::kU8:
    case DType::kBool:
      widen<std::uint8_t>(tensor, values);
      break;
    default:
      throw DataError(file, tensor.name,
                      "dtype " + std::string(dtype_name(tensor.dtype)) +
                          " cannot be read as integers (I64, I32, I16, I8, U8 or BOOL can)");
  }
  return values;
}

void expect_shape(const SafeTensor& tensor, const std::vector<std::int64_t>& shape,
                  const std::string& file) {
  if (tensor.shape != shape) {
    throw DataError(file, tensor.name,
                    "shape " + shape_text(tensor.shape) + ", expected " + shape_text(shape));
  }
}

namespace {

// Checks one tensor handed to the writer; `seen` collects the names so far.
void check_for_writing(const SafeTensor& tensor, std::vector<std::string>& seen,
                       const std::string& file) {
  if (tensor.name == kMetadataKey) {
    throw DataError(file, tensor.name, "the name is reserved for the metadata");
  }
  if (std::find(seen.begin(), seen.end(), tensor.name) != seen.end()) {
    throw DataError(file, tensor.name, "two tensors have this name");
  }
  seen.push_back(tensor.name);
  for (const std::int64_t dim : tensor.shape) {
    if (dim < 0) {
      throw DataError(file, tensor.name + ".shape",
                      "negative dimension in " + shape_text(tensor.shape));
    }
  }
  const auto expected = byte_count(tensor.shape, dtype_size(tensor.dtype));
  if (!expected || *expected != tensor.size_bytes) {
    throw DataError(file, tensor.name,
                    std::to_string(tensor.size_bytes) + " bytes given but shape " +
                        shape_text(tensor.shape) + " of " + std::string(dtype_name(tensor.dtype)) +
                        " needs " +
                        (expected ? std::to_string(*expected) : std::string("more than 2^64")));
  }
  if (tensor.data == nullptr && tensor.size_bytes != 0) {
    throw DataError(file, tensor.name, "no data given");
  }
}

}  // namespace

std::string serialize_safetensors(const std::vector<SafeTensor>& tensors,
                                  const std::map<std::string, std::string>& metadata,
                                  const std::string& file) {
  std::vector<std::string> seen;
  for (const SafeTensor& tensor : tensors) {
    check_for_writing(tensor, seen, file);
  }
  // Widest dtype first, so that with the 8-aligned data start every tensor is aligned.
  std::vector<const SafeTensor*> order;
  order.reserve(tensors.size());
  for (const SafeTensor& tensor : tensors) {
    order.push_back(&tensor);
  }
  std::sort(order.begin(), order.end(), [](const SafeTensor* a, const SafeTensor* b) {
    return a->dtype != b->dtype ? a->dtype > b->dtype : a->name < b->name;
  });

  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!metadata.empty()) {
    header[std::string(kMetadataKey)] = metadata;
  }
  std::uint64_t offset = 0;
  for (const SafeTensor* tensor : order) {
    header[tensor->name] = {{"dtype", dtype_name(tensor->dtype)},
                            {"shape", tensor->shape},
                            {"data_offsets", {offset, offset + tensor->size_bytes}}};
    offset += tensor->size_bytes;
  }
  std::string text;
  try {
    text = header.dump();
  } catch (const nlohmann::ordered_json::type_error& e) {
    throw DataError(file, "header", std::string("a name is not valid UTF-8: ") + e.what());
  }
  text.append((kAlignment - text.size() % kAlignment) % kAlignment, ' ');

  std::string bytes(kLengthBytes, '\0');
  const std::uint64_t length = text.size();
  std::memcpy(bytes.data(), &length, kLengthBytes);
  bytes.reserve(kLengthBytes + text.size() + offset);
  bytes += text;
  for (const SafeTensor* tensor : order) {
    if (tensor->size_bytes != 0) {
      bytes.append(reinterpret_cast<const char*>(tensor->data), tensor->size_bytes);
    }
  }
  return bytes;
}

void write_safetensors(const std::filesystem::path& path, const std::vector<SafeTensor>& tensors,
                       const std::map<std::string, std::string>& metadata) {
  write_file_atomically(path, serialize_safetensors(tensors, metadata, path.string()));
}

}  // namespace hlsm
