// Reading JSON files and typed fields with errors that name the file and the field.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_intake.h"

namespace locomod {

/// Typed access to the fields of one JSON object. `origin` (a file path) and the field path
/// ("modules[2].weights") appear in every error, a std::runtime_error. Holds a reference: the
/// JSON value must outlive it.
class JsonFields {
 public:
  /// Throws unless j is an object.
  JsonFields(const nlohmann::json& j, std::string origin, std::string prefix = "");
  /// It keeps a reference: a temporary would dangle, so name the JSON value first.
  JsonFields(nlohmann::json&& j, std::string origin, std::string prefix = "") = delete;

  bool has(const std::string& field) const;
  const nlohmann::json& at(const std::string& field) const;  // required, any type
  std::string string(const std::string& field) const;
  int integer(const std::string& field) const;
  uint64_t unsigned64(const std::string& field) const;
  double number(const std::string& field) const;  // finite
  bool boolean(const std::string& field) const;
  /// Exactly n finite numbers.
  std::vector<double> numbers(const std::string& field, size_t n) const;
  /// A non-empty array of finite numbers, of any length.
  std::vector<double> numbers(const std::string& field) const;
  /// A non-empty array of non-empty strings.
  std::vector<std::string> strings(const std::string& field) const;
  /// Fails on the first key of the object that is not in `allowed`.
  void check_keys(std::initializer_list<const char*> allowed) const;
  /// Checks "format" == tag and "version" == version.
  void check_format(const std::string& tag, int version) const;

  /// The fields of a nested object, errors prefixed with its path.
  JsonFields object(const std::string& field) const;
  /// The fields of the object at field[i] of an array, errors prefixed with "field[i]".
  JsonFields element(const std::string& field, size_t i) const;
  /// The path of a field, for errors raised by the caller.
  std::string path(const std::string& field) const;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const;

 private:
  const nlohmann::json& j_;
  std::string origin_, prefix_;
};

}  // namespace locomod
