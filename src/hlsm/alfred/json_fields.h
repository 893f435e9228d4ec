#pragma once
// Reads known fields out of a parsed nlohmann::json document (the results files), naming the
// file and the JSON path, such as "episode_records[3].steps", in the DataError for a missing
// or mistyped field. (json_reader.h does the same for trajectories parsed with simdjson.)

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace hlsm {

class JsonFields {
 public:
  explicit JsonFields(std::string file);

  const std::string& file() const { return file_; }

  // Throws DataError(file, path, problem).
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;

  // "parent.key" ("key" when parent is the root, "") and "parent[i]".
  static std::string join(const std::string& parent, const std::string& key);
  static std::string index(const std::string& parent, std::size_t i);

  // Throws unless `value` is an object; the root (path "") is named "<root>".
  void require_object(const nlohmann::json& value, const std::string& path) const;

  // The member `key` of `object` (which must already be known to be an object) at JSON path
  // `parent`; each throws "missing" if it is absent, or "expected ..., got ..." if it is of
  // the wrong type.
  const nlohmann::json& member(const nlohmann::json& object, const std::string& parent,
                               const std::string& key) const;
  const nlohmann::json& object_member(const nlohmann::json& object, const std::string& parent,
                                      const std::string& key) const;
  const nlohmann::json& array_member(const nlohmann::json& object, const std::string& parent,
                                     const std::string& key) const;
  std::string string_member(const nlohmann::json& object, const std::string& parent,
                            const std::string& key) const;
  bool bool_member(const nlohmann::json& object, const std::string& parent,
                   const std::string& key) const;
  double number_member(const nlohmann::json& object, const std::string& parent,
                       const std::string& key) const;  // integers are accepted
  // Durations and rates: any number >= 0.
  double non_negative_number_member(const nlohmann::json& object, const std::string& parent,
                                    const std::string& key) const;

  // A count: a non-negative integer that fits T; 3.0 is rejected so a float never silently
  // truncates.
  template <typename T>
  T count_member(const nlohmann::json& object, const std::string& parent,
                 const std::string& key) const {
    return static_cast<T>(unsigned_member(
        object, parent, key, static_cast<std::uint64_t>(std::numeric_limits<T>::max())));
  }

 private:
  std::uint64_t unsigned_member(const nlohmann::json& object, const std::string& parent,
                                const std::string& key, std::uint64_t max) const;

  std::string file_;
};

}  // namespace hlsm
