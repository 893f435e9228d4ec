#include "hlsm/alfred/json_fields.h"

#include <utility>

#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"

namespace hlsm {

using nlohmann::json;

namespace {

// The member, or a DataError "expected <expected>, got <type>" unless is_type(member).
template <typename IsType>
const json& typed_member(const JsonFields& in, const json& object, const std::string& parent,
                         const std::string& key, const char* expected, IsType is_type) {
  const json& value = in.member(object, parent, key);
  if (!is_type(value)) {
    in.fail(JsonFields::join(parent, key),
            std::string("expected ") + expected + ", got " + value.type_name());
  }
  return value;
}

}  // namespace

JsonFields::JsonFields(std::string file) : file_(std::move(file)) {}

void JsonFields::fail(const std::string& path, const std::string& problem) const {
  throw DataError(file_, path, problem);
}

std::string JsonFields::join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string JsonFields::index(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

void JsonFields::require_object(const json& value, const std::string& path) const {
  if (!value.is_object()) {
    fail(path.empty() ? std::string("<root>") : path,
         std::string("expected an object, got ") + value.type_name());
  }
}

const json& JsonFields::member(const json& object, const std::string& parent,
                               const std::string& key) const {
  auto it = object.find(key);
  if (it == object.end()) {
    fail(join(parent, key), "missing");
  }
  return *it;
}

const json& JsonFields::object_member(const json& object, const std::string& parent,
                                      const std::string& key) const {
  const json& value = member(object, parent, key);
  require_object(value, join(parent, key));
  return value;
}

const json& JsonFields::array_member(const json& object, const std::string& parent,
                                     const std::string& key) const {
  return typed_member(*this, object, parent, key, "an array",
                      [](const json& value) { return value.is_array(); });
}

std::string JsonFields::string_member(const json& object, const std::string& parent,
                                      const std::string& key) const {
  return typed_member(*this, object, parent, key, "a string",
                      [](const json& value) { return value.is_string(); })
      .get<std::string>();
}

bool JsonFields::bool_member(const json& object, const std::string& parent,
                             const std::string& key) const {
  return typed_member(*this, object, parent, key, "a boolean",
                      [](const json& value) { return value.is_boolean(); })
      .get<bool>();
}

double JsonFields::number_member(const json& object, const std::string& parent,
                                 const std::string& key) const {
  return typed_member(*this, object, parent, key, "a number",
                      [](const json& value) { return value.is_number(); })
      .get<double>();
}

double JsonFields::non_negative_number_member(const json& object, const std::string& parent,
                                              const std::string& key) const {
  const double d = number_member(object, parent, key);
  if (!(d >= 0.0)) {
    fail(join(parent, key), "expected a non-negative number, got " + object.at(key).dump());
  }
  return d;
}

std::uint64_t JsonFields::unsigned_member(const json& object, const std::string& parent,
                                          const std::string& key, std::uint64_t max) const {
  const json& value = member(object, parent, key);
  const std::string path = join(parent, key);
  if (!value.is_number_integer()) {
    fail(path, std::string("expected a non-negative integer, got ") + value.type_name());
  }
  if (!value.is_number_unsigned()) {
    fail(path, "expected a non-negative integer, got " + value.dump());
  }
  const auto u = value.get<std::uint64_t>();
  if (u > max) {
    fail(path, "out of range: " + value.dump());
  }
  return u;
}

}  // namespace hlsm
