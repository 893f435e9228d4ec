#include "hlsm/core/safetensors.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

#include "test_support.h"

namespace {

using hlsm::bf16_to_float;
using hlsm::DataError;
using hlsm::DType;
using hlsm::f16_to_float;
using hlsm::SafeTensor;
using hlsm::SafeTensorsFile;
using hlsm::serialize_safetensors;
using hlsm::tensor_floats;
using hlsm::tensor_int64s;
using hlsm::tensor_view;
using hlsm::testing::TempDir;

constexpr const char* kBad = "bad.safetensors";

// A safetensors image built from its parts as the spec states them: the header's length
// as 8 little-endian bytes, the header text, then the data buffer.
std::string make_file(const std::string& header, const std::string& data) {
  std::string out;
  const std::uint64_t length = header.size();
  for (int b = 0; b < 8; ++b) {
    out += static_cast<char>((length >> (8 * b)) & 0xFF);
  }
  return out + header + data;
}

// A header holding one entry per (name, dtype, shape, offsets) JSON fragment.
std::string entry(const std::string& name, const std::string& dtype, const std::string& shape,
                  const std::string& offsets) {
  return "\"" + name + "\":{\"dtype\":\"" + dtype + "\",\"shape\":" + shape +
         ",\"data_offsets\":" + offsets + "}";
}

std::string bytes_of(const void* data, std::size_t size) {
  return std::string(static_cast<const char*>(data), size);
}

// A tensor of raw 16-bit patterns (F16 or BF16), which tensor_view cannot express.
SafeTensor halves(const std::string& name, DType dtype, const std::vector<std::uint16_t>& bits) {
  SafeTensor tensor;
  tensor.name = name;
  tensor.dtype = dtype;
  tensor.shape = {static_cast<std::int64_t>(bits.size())};
  tensor.data = reinterpret_cast<const std::uint8_t*>(bits.data());
  tensor.size_bytes = bits.size() * 2;
  return tensor;
}

// Parses `bytes` expecting a DataError naming kBad; returns it for its field and problem.
DataError parse_error(const std::string& bytes) {
  try {
    SafeTensorsFile::parse(bytes, kBad);
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), kBad);
    return e;
  }
  ADD_FAILURE() << "no error for a bad file";
  return DataError("", "", "");
}

void expect_error(const std::string& bytes, const std::string& field, const std::string& words) {
  const DataError e = parse_error(bytes);
  EXPECT_EQ(e.field(), field) << e.what();
  EXPECT_NE(e.problem().find(words), std::string::npos) << e.what();
}

TEST(SafeTensors, RoundTripKeepsDtypesShapesValuesAndMetadata) {
  const std::vector<float> f32 = {1.5F, -2.0F, 0.0F, 3.25F, 1e-30F, -7.0F};
  const std::vector<double> f64 = {3.141592653589793, -1e300};
  const std::vector<std::int64_t> i64 = {-(std::int64_t{1} << 62), 0, 42};
  const std::vector<std::int32_t> i32 = {-5};
  const std::vector<std::int16_t> i16 = {-300, 300};
  const std::vector<std::int8_t> i8 = {-128, 127, 0};
  const std::vector<std::uint8_t> u8 = {0, 255, 17, 9};
  const std::vector<std::uint16_t> f16 = {0x3C00, 0xC000};
  const std::vector<std::uint16_t> bf16 = {0x3F80};
  const std::vector<float> empty;
  SafeTensor flags = tensor_view("flags", {2}, std::vector<std::uint8_t>{});
  const std::vector<std::uint8_t> flag_bytes = {1, 0};
  flags.dtype = DType::kBool;
  flags.data = flag_bytes.data();
  flags.size_bytes = 2;
  const std::vector<SafeTensor> tensors = {
      tensor_view("encoder.weight", {2, 3}, f32),
      tensor_view("f64", {2}, f64),
      tensor_view("ids", {3}, i64),
      tensor_view("scalar", {}, i32),
      tensor_view("i16", {1, 2}, i16),
      tensor_view("i8", {3}, i8),
      tensor_view("u8", {2, 2}, u8),
      halves("half", DType::kF16, f16),
      halves("brain", DType::kBF16, bf16),
      tensor_view("empty", {0, 5}, empty),
      flags,
  };
  const std::map<std::string, std::string> metadata = {{"format", "pt"}, {"step", "1200"}};
  TempDir dir;
  const auto path = dir.path() / "sub" / "model.safetensors";
  hlsm::write_safetensors(path, tensors, metadata);

  const SafeTensorsFile file = SafeTensorsFile::load(path);
  EXPECT_EQ(file.file(), path.string());
  EXPECT_EQ(file.metadata(), metadata);
  EXPECT_EQ(file.names(),
            (std::vector<std::string>{"brain", "empty", "encoder.weight", "f64", "flags", "half",
                                      "i16", "i8", "ids", "scalar", "u8"}));
  for (const SafeTensor& written : tensors) {
    ASSERT_TRUE(file.contains(written.name));
    const SafeTensor& read = file.at(written.name);
    EXPECT_EQ(read.dtype, written.dtype) << written.name;
    EXPECT_EQ(read.shape, written.shape) << written.name;
    ASSERT_EQ(read.size_bytes, written.size_bytes) << written.name;
    EXPECT_EQ(bytes_of(read.data, read.size_bytes), bytes_of(written.data, written.size_bytes))
        << written.name;
  }
  EXPECT_FALSE(file.contains("missing"));
  EXPECT_EQ(tensor_floats(file.at("encoder.weight"), file.file()), f32);
  EXPECT_EQ(tensor_floats(file.at("half"), file.file()), (std::vector<float>{1.0F, -2.0F}));
  EXPECT_EQ(tensor_floats(file.at("brain"), file.file()), (std::vector<float>{1.0F}));
  EXPECT_EQ(tensor_int64s(file.at("ids"), file.file()), i64);
  EXPECT_EQ(tensor_int64s(file.at("i8"), file.file()), (std::vector<std::int64_t>{-128, 127, 0}));
  EXPECT_EQ(tensor_int64s(file.at("flags"), file.file()), (std::vector<std::int64_t>{1, 0}));
  EXPECT_EQ(file.at("scalar").element_count(), 1);
  EXPECT_EQ(file.at("empty").element_count(), 0);
}

TEST(SafeTensors, CopiesShareTheBufferTheTensorsPointInto) {
  const std::vector<float> values = {4.0F, 5.0F};
  std::vector<SafeTensorsFile> kept;
  {
    SafeTensorsFile original = SafeTensorsFile::parse(
        serialize_safetensors({tensor_view("v", {2}, values)}, {}), "memory");
    kept.push_back(original);             // a copy
    kept.push_back(std::move(original));  // and a move; the original then goes
  }
  for (const SafeTensorsFile& file : kept) {
    EXPECT_EQ(tensor_floats(file.at("v"), file.file()), values);
  }
}

TEST(SafeTensors, HalfConvertsKnownValuesExactly) {
  EXPECT_EQ(f16_to_float(0x3C00), 1.0F);
  EXPECT_EQ(f16_to_float(0xC000), -2.0F);
  EXPECT_EQ(f16_to_float(0x3800), 0.5F);
  EXPECT_EQ(f16_to_float(0x0001), std::ldexp(1.0F, -24));     // the smallest subnormal
  EXPECT_EQ(f16_to_float(0x03FF), std::ldexp(1023.0F, -24));  // the largest subnormal
  EXPECT_EQ(f16_to_float(0x7BFF), 65504.0F);                  // the largest finite half
  EXPECT_EQ(f16_to_float(0x3555), 0.333251953125F);           // the half nearest 1/3
  EXPECT_EQ(f16_to_float(0x7C00), std::numeric_limits<float>::infinity());
  EXPECT_EQ(f16_to_float(0xFC00), -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(f16_to_float(0x7E00)));
  EXPECT_EQ(f16_to_float(0x0000), 0.0F);
  EXPECT_TRUE(std::signbit(f16_to_float(0x8000)));
}

TEST(SafeTensors, BFloat16ConvertsKnownValuesExactly) {
  EXPECT_EQ(bf16_to_float(0x3F80), 1.0F);
  EXPECT_EQ(bf16_to_float(0xC000), -2.0F);
  EXPECT_EQ(bf16_to_float(0x3F00), 0.5F);
  EXPECT_EQ(bf16_to_float(0x0001), std::ldexp(1.0F, -133));  // the smallest subnormal
  EXPECT_EQ(bf16_to_float(0x7F80), std::numeric_limits<float>::infinity());
  EXPECT_EQ(bf16_to_float(0xFF80), -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(bf16_to_float(0x7FC0)));
  EXPECT_EQ(bf16_to_float(0x4049), 3.140625F);
}

// The reader against the spec rather than our writer: a file spelled out byte by byte,
// with tensors listed out of order, metadata last and the header padded with spaces.
TEST(SafeTensors, ReadsAFileBuiltByHandFromTheSpec) {
  const std::string header =
      "{" + entry("b", "I32", "[2]", "[8,16]") + "," + entry("a", "F32", "[2, 1]", "[0, 8]") + "," +
      entry("h", "F16", "[1]", "[16,18]") + "," + entry("g", "BF16", "[]", "[18,20]") +
      ",\"__metadata__\":{\"format\":\"pt\"}}   ";
  const std::string data = std::string("\x00\x00\xC0\x3F", 4) +  // 1.5f
                           std::string("\x00\x00\x00\xC0", 4) +  // -2.0f
                           std::string("\x07\x00\x00\x00", 4) +  // 7
                           std::string("\xFF\xFF\xFF\xFF", 4) +  // -1
                           std::string("\x00\x38", 2) +          // 0.5 as F16
                           std::string("\x80\xBF", 2);           // -1.0 as BF16
  const SafeTensorsFile file = SafeTensorsFile::parse(make_file(header, data), "spec");
  EXPECT_EQ(file.names(), (std::vector<std::string>{"a", "b", "g", "h"}));
  EXPECT_EQ(file.metadata(), (std::map<std::string, std::string>{{"format", "pt"}}));
  EXPECT_EQ(file.at("a").dtype, DType::kF32);
  EXPECT_EQ(file.at("a").shape, (std::vector<std::int64_t>{2, 1}));
  EXPECT_EQ(tensor_floats(file.at("a"), "spec"), (std::vector<float>{1.5F, -2.0F}));
  EXPECT_EQ(tensor_int64s(file.at("b"), "spec"), (std::vector<std::int64_t>{7, -1}));
  EXPECT_EQ(tensor_floats(file.at("h"), "spec"), (std::vector<float>{0.5F}));
  EXPECT_TRUE(file.at("g").shape.empty());
  EXPECT_EQ(tensor_floats(file.at("g"), "spec"), (std::vector<float>{-1.0F}));
}

// The writer's bytes as the spec lays them out: length, header padded with spaces to a
// multiple of 8, metadata first, then tensors widest dtype first so each is aligned.
TEST(SafeTensors, WriterOutputIsByteExact) {
  const std::vector<std::uint8_t> small = {1, 2, 3};
  const std::vector<double> wide = {1.0};
  const std::string bytes = serialize_safetensors(
      {tensor_view("a", {3}, small), tensor_view("z", {1}, wide)}, {{"format", "pt"}});
  std::string header = "{\"__metadata__\":{\"format\":\"pt\"}," +
                       entry("z", "F64", "[1]", "[0,8]") + "," + entry("a", "U8", "[3]", "[8,11]") +
                       "}";
  header.append((8 - header.size() % 8) % 8, ' ');
  ASSERT_EQ(header.size() % 8, 0U);
  EXPECT_EQ(bytes, make_file(header, bytes_of(wide.data(), 8) + "\x01\x02\x03"));

  // No tensors and no metadata: "{}" padded to 8 bytes.
  EXPECT_EQ(serialize_safetensors({}, {}), make_file("{}      ", ""));
  EXPECT_TRUE(SafeTensorsFile::parse(serialize_safetensors({}, {}), "empty").names().empty());
}

TEST(SafeTensors, WriterAlignsEveryTensorToItsElementSize) {
  const std::vector<std::uint8_t> u8 = {1};
  const std::vector<std::int16_t> i16 = {2};
  const std::vector<float> f32 = {3.0F};
  const std::vector<std::int64_t> i64 = {4};
  const std::string bytes =
      serialize_safetensors({tensor_view("u8", {1}, u8), tensor_view("i16", {1}, i16),
                             tensor_view("f32", {1}, f32), tensor_view("i64", {1}, i64)},
                            {});
  std::uint64_t length = 0;
  std::memcpy(&length, bytes.data(), 8);
  EXPECT_EQ((8 + length) % 8, 0U);
  const SafeTensorsFile file = SafeTensorsFile::parse(bytes, "aligned");
  const std::uint8_t* buffer = file.at("i64").data;  // the widest comes first, at offset 0
  for (const std::string& name : file.names()) {
    const SafeTensor& tensor = file.at(name);
    const auto offset = static_cast<std::size_t>(tensor.data - buffer);
    EXPECT_EQ(offset % hlsm::dtype_size(tensor.dtype), 0U) << name;
  }
  EXPECT_EQ(tensor_floats(file.at("f32"), "aligned"), f32);
}

TEST(SafeTensors, RejectsAFileShorterThanTheLengthField) {
  expect_error("abc", "header length", "fewer than the 8");
  expect_error("", "header length", "fewer than the 8");
}

TEST(SafeTensors, RejectsAHeaderLengthBeyondTheFile) {
  std::string bytes = make_file("{}", "");
  bytes[0] = 100;
  expect_error(bytes, "header length", "past the end of the file");
  bytes = make_file("{}", "");
  bytes[7] = '\x7F';
  expect_error(bytes, "header length", "past the end of the file");
}

TEST(SafeTensors, RejectsMalformedJson) {
  expect_error(make_file("{\"a\": ", ""), "header", "malformed JSON");
  expect_error(make_file("[1, 2]", ""), "header", "not a JSON object");
  expect_error(make_file("{\"a\": 3}", ""), "a", "not an object");
  expect_error(make_file("{\"__metadata__\": {\"k\": 1}}", ""), "__metadata__.k", "not a string");
  expect_error(make_file("{\"__metadata__\": [1]}", ""), "__metadata__", "not an object");
}

TEST(SafeTensors, RejectsAnUnknownDtype) {
  expect_error(make_file("{" + entry("w", "F8_E4M3", "[1]", "[0,1]") + "}", "x"), "w.dtype",
               "unsupported dtype \"F8_E4M3\"");
  expect_error(make_file("{" + entry("w", "f32", "[1]", "[0,4]") + "}", "xxxx"), "w.dtype",
               "unsupported");
}

TEST(SafeTensors, RejectsAMissingField) {
  expect_error(make_file("{\"w\":{\"dtype\":\"F32\",\"data_offsets\":[0,4]}}", "xxxx"), "w.shape",
               "missing");
  expect_error(make_file("{\"w\":{\"shape\":[1],\"data_offsets\":[0,4]}}", "xxxx"), "w.dtype",
               "missing");
}

TEST(SafeTensors, RejectsAShapeThatDoesNotMatchTheOffsets) {
  expect_error(make_file("{" + entry("w", "F32", "[3]", "[0,8]") + "}", std::string(8, '\0')),
               "w.data_offsets", "holds 8 bytes but shape [3] of F32 needs 12");
  expect_error(make_file("{" + entry("w", "F32", "[4294967296, 4294967296]", "[0,8]") + "}",
                         std::string(8, '\0')),
               "w.data_offsets", "more than 2^64");
}

TEST(SafeTensors, RejectsNegativeOrNonIntegerDimensions) {
  expect_error(make_file("{" + entry("w", "F32", "[-1]", "[0,0]") + "}", ""), "w.shape",
               "negative");
  expect_error(make_file("{" + entry("w", "F32", "[1.5]", "[0,4]") + "}", "xxxx"), "w.shape",
               "not an integer");
  expect_error(make_file("{" + entry("w", "F32", "3", "[0,12]") + "}", "xxxx"), "w.shape",
               "not an array");
}

TEST(SafeTensors, RejectsMalformedOffsets) {
  for (const char* offsets : {"[8,0]", "[0]", "[-4,0]", "[0,4,8]", "\"0-4\""}) {
    expect_error(make_file("{" + entry("w", "F32", "[1]", offsets) + "}", "xxxx"), "w.data_offsets",
                 "0 <= begin <= end");
  }
}

TEST(SafeTensors, RejectsOverlappingTensors) {
  const std::string header =
      "{" + entry("a", "F32", "[2]", "[0,8]") + "," + entry("b", "F32", "[2]", "[4,12]") + "}";
  expect_error(make_file(header, std::string(12, '\0')), "b.data_offsets", "overlap tensor 'a'");
}

TEST(SafeTensors, RejectsHolesInTheBuffer) {
  const std::string gap =
      "{" + entry("a", "F32", "[1]", "[0,4]") + "," + entry("b", "F32", "[1]", "[8,12]") + "}";
  expect_error(make_file(gap, std::string(12, '\0')), "b.data_offsets", "bytes [4, 8)");
  expect_error(make_file("{" + entry("a", "F32", "[1]", "[4,8]") + "}", std::string(8, '\0')),
               "a.data_offsets", "bytes [0, 4)");
  expect_error(make_file("{" + entry("a", "F32", "[1]", "[0,4]") + "}", std::string(6, '\0')),
               "data", "the last 2 bytes of the data belong to no tensor");
}

TEST(SafeTensors, RejectsOffsetsBeyondTheBuffer) {
  const std::string header =
      "{" + entry("a", "F32", "[1]", "[0,4]") + "," + entry("b", "U8", "[1000]", "[4,1004]") + "}";
  expect_error(make_file(header, std::string(8, '\0')), "b.data_offsets",
               "ends at byte 1004 of the data but the file holds only 8 data bytes");
}

TEST(SafeTensors, RejectsATruncatedFile) {
  const std::vector<float> a = {1.0F, 2.0F};
  const std::vector<float> b = {3.0F, 4.0F, 5.0F};
  std::string bytes =
      serialize_safetensors({tensor_view("a", {2}, a), tensor_view("b", {3}, b)}, {});
  bytes.resize(bytes.size() - 3);
  expect_error(bytes, "b.data_offsets", "the file is truncated");

  // Read from disk, the error names the path.
  TempDir dir;
  const auto path = dir.write("cut.safetensors", bytes);
  try {
    SafeTensorsFile::load(path);
    ADD_FAILURE() << "no error for a truncated file";
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  EXPECT_THROW(SafeTensorsFile::load(dir.path() / "absent.safetensors"), DataError);
}

TEST(SafeTensors, AtNamesTheFileAndTheMissingTensor) {
  const std::vector<float> w = {1.0F};
  const SafeTensorsFile file =
      SafeTensorsFile::parse(serialize_safetensors({tensor_view("w", {1}, w)}, {}), "m.st");
  try {
    file.at("bert.pooler.weight");
    ADD_FAILURE() << "no error for a missing tensor";
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), "m.st");
    EXPECT_EQ(e.field(), "bert.pooler.weight");
    EXPECT_NE(e.problem().find("no such tensor"), std::string::npos);
  }
}

TEST(SafeTensors, ExpectShapeNamesTheTensorAndBothShapes) {
  const std::vector<float> w(6, 0.0F);
  const SafeTensor tensor = tensor_view("layer.weight", {2, 3}, w);
  EXPECT_NO_THROW(hlsm::expect_shape(tensor, {2, 3}, "ckpt"));
  try {
    hlsm::expect_shape(tensor, {3, 2}, "ckpt");
    ADD_FAILURE() << "no error for a wrong shape";
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), "ckpt");
    EXPECT_EQ(e.field(), "layer.weight");
    EXPECT_EQ(e.problem(), "shape [2, 3], expected [3, 2]");
  }
}

TEST(SafeTensors, ReadingAsTheWrongKindOfNumberFails) {
  const std::vector<std::int64_t> ids = {1, 2};
  const std::vector<float> w = {1.0F};
  EXPECT_THROW(tensor_floats(tensor_view("ids", {2}, ids), "f"), DataError);
  EXPECT_THROW(tensor_int64s(tensor_view("w", {1}, w), "f"), DataError);
}

TEST(SafeTensors, WriterRejectsBadTensors) {
  const std::vector<float> w = {1.0F, 2.0F};
  const auto field_of = [](const std::vector<SafeTensor>& tensors) {
    try {
      serialize_safetensors(tensors, {}, "out.safetensors");
    } catch (const DataError& e) {
      EXPECT_EQ(e.file(), "out.safetensors");
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of({tensor_view("w", {3}, w)}), "w");
  EXPECT_EQ(field_of({tensor_view("w", {2}, w), tensor_view("w", {2}, w)}), "w");
  EXPECT_EQ(field_of({tensor_view("__metadata__", {2}, w)}), "__metadata__");
  EXPECT_EQ(field_of({tensor_view("w", {-1, -2}, w)}), "w.shape");
}

}  // namespace
