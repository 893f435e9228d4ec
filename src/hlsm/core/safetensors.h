#pragma once
// The safetensors file format (Hugging Face's): an 8-byte little-endian header length N, N
// bytes of JSON naming each tensor's dtype, shape and byte range, then the tensors' bytes,
// little-endian, row-major and contiguous. Used for BERT weights and the project's own
// checkpoints; no LibTorch here (a later layer turns a SafeTensor into a torch tensor).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hlsm {

// The element types this reader supports, in the reference implementation's order (the
// writer lays tensors out by this order, widest first, so every tensor is aligned).
enum class DType { kBool, kU8, kI8, kI16, kF16, kBF16, kI32, kF32, kF64, kI64 };

// The header's name for `dtype` ("F32", "BF16", ...), and its size in bytes.
std::string_view dtype_name(DType dtype);
std::size_t dtype_size(DType dtype);

// A tensor's description and a view of its bytes: `data` points into the buffer of the
// SafeTensorsFile it came from (valid while that file, or a copy of it, lives), or, for
// the writer, into the caller's own buffer. Not necessarily aligned: read it by memcpy.
struct SafeTensor {
  std::string name;
  DType dtype = DType::kF32;
  std::vector<std::int64_t> shape;
  const std::uint8_t* data = nullptr;
  std::size_t size_bytes = 0;

  // The product of the shape (1 for a scalar).
  std::int64_t element_count() const;
};

// A view of `values` as a tensor for the writer; the dtype follows from T (float: F32,
// double: F64, int64_t: I64, int32_t: I32, int16_t: I16, int8_t: I8, uint8_t: U8).
template <typename T>
SafeTensor tensor_view(std::string name, std::vector<std::int64_t> shape,
                       const std::vector<T>& values);

// A safetensors file read whole into memory and checked against the format.
class SafeTensorsFile {
 public:
  // Reads and checks `path`; throws DataError naming the file and the bad field.
  static SafeTensorsFile load(const std::filesystem::path& path);
  // Checks a file's bytes held in memory; `file` names it in errors.
  static SafeTensorsFile parse(std::string bytes, const std::string& file);

  // The tensor called `name`; throws DataError naming the file and the tensor if absent.
  const SafeTensor& at(const std::string& name) const;
  bool contains(const std::string& name) const;
  // Every tensor's name, sorted.
  std::vector<std::string> names() const;
  // The "__metadata__" object (empty when the header has none).
  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  // The path (or name) the file was read from, for error messages.
  const std::string& file() const { return file_; }

 private:
  SafeTensorsFile() = default;

  std::string file_;
  std::shared_ptr<const std::string> bytes_;  // the whole file; tensors point into it
  std::map<std::string, SafeTensor> tensors_;
  std::map<std::string, std::string> metadata_;
};

// The tensor's values as floats: F32 copied, F16 and BF16 widened exactly. Throws
// DataError naming `file` and the tensor for any other dtype.
std::vector<float> tensor_floats(const SafeTensor& tensor, const std::string& file);
// The tensor's values as int64: from I64, I32, I16, I8, U8 or BOOL (0/1); else throws.
std::vector<std::int64_t> tensor_int64s(const SafeTensor& tensor, const std::string& file);

// Throws DataError naming `file`, the tensor, and both shapes unless the tensor's shape
// is `shape`: the check a checkpoint's reader makes before using a weight.
void expect_shape(const SafeTensor& tensor, const std::vector<std::int64_t>& shape,
                  const std::string& file);

// The exact widening of an IEEE half (F16) and a bfloat16 (BF16) to float.
float f16_to_float(std::uint16_t bits);
float bf16_to_float(std::uint16_t bits);

// The bytes of a safetensors file holding `tensors` and `metadata`: the header lists the
// metadata, then the tensors in the order of their bytes (by dtype, widest first, then by
// name), padded with spaces so that the data starts at a multiple of 8. Throws DataError
// naming `file` and the tensor for a duplicate or reserved name, a negative dimension or
// a size that does not match the shape.
std::string serialize_safetensors(const std::vector<SafeTensor>& tensors,
                                  const std::map<std::string, std::string>& metadata,
                                  const std::string& file = "");
// Writes serialize_safetensors' bytes to `path` atomically (write_file_atomically).
void write_safetensors(const std::filesystem::path& path, const std::vector<SafeTensor>& tensors,
                       const std::map<std::string, std::string>& metadata = {});

// The dtype of element type T, for tensor_view.
template <typename T>
constexpr DType dtype_of();
template <>
constexpr DType dtype_of<float>() {
  return DType::kF32;
}
template <>
constexpr DType dtype_of<double>() {
  return DType::kF64;
}
template <>
constexpr DType dtype_of<std::int64_t>() {
  return DType::kI64;
}
template <>
constexpr DType dtype_of<std::int32_t>() {
  return DType::kI32;
}
template <>
constexpr DType dtype_of<std::int16_t>() {
  return DType::kI16;
}
template <>
constexpr DType dtype_of<std::int8_t>() {
  return DType::kI8;
}
template <>
constexpr DType dtype_of<std::uint8_t>() {
  return DType::kU8;
}

template <typename T>
SafeTensor tensor_view(std::string name, std::vector<std::int64_t> shape,
                       const std::vector<T>& values) {
  SafeTensor tensor;
  tensor.name = std::move(name);
  tensor.dtype = dtype_of<T>();
  tensor.shape = std::move(shape);
  tensor.data = reinterpret_cast<const std::uint8_t*>(values.data());
  tensor.size_bytes = values.size() * sizeof(T);
  return tensor;
}

}  // namespace hlsm
