#pragma once
// A small JSON Schema (2020-12) checker for the subset proto/ uses: $ref
// (local and across files), oneOf, type, properties, required,
// additionalProperties: false, items, minItems, maxItems, const, enum,
// minimum, maximum. Tests use it to hold responses to the contract.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cspace::testing {

class SchemaChecker {
 public:
  // Loads every *.schema.json in dir, keyed by file name.
  explicit SchemaChecker(const std::string& dir);

  // Violations of schema file `schema` by `value`, as "pointer: message".
  std::vector<std::string> Check(const std::string& schema, const nlohmann::json& value) const;

 private:
  void CheckNode(const std::string& file, const nlohmann::json& schema, const nlohmann::json& value,
                 const std::string& pointer, std::vector<std::string>& errors) const;
  const nlohmann::json& Resolve(const std::string& file, const std::string& ref,
                                std::string& target_file) const;

  std::map<std::string, nlohmann::json> schemas_;
};

}  // namespace cspace::testing
