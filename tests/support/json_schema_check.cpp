#include "json_schema_check.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace cspace::testing {

using nlohmann::json;

SchemaChecker::SchemaChecker(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 12 || name.substr(name.size() - 12) != ".schema.json") continue;
    std::ifstream in(entry.path());
    schemas_[name] = json::parse(in);
  }
}

std::vector<std::string> SchemaChecker::Check(const std::string& schema, const json& value) const {
  std::vector<std::string> errors;
  CheckNode(schema, schemas_.at(schema), value, "", errors);
  return errors;
}

const json& SchemaChecker::Resolve(const std::string& file, const std::string& ref,
                                   std::string& target_file) const {
  const size_t hash = ref.find('#');
  target_file = hash == 0 ? file : ref.substr(0, hash);
  const json& doc = schemas_.at(target_file);
  if (hash == std::string::npos || hash + 1 == ref.size()) return doc;
  return doc.at(json::json_pointer(ref.substr(hash + 1)));
}

namespace {

bool HasType(const json& v, const std::string& type) {
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "boolean") return v.is_boolean();
  if (type == "null") return v.is_null();
  if (type == "number") return v.is_number();
  if (type == "integer") {
    return v.is_number_integer() ||
           (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
  }
  throw std::runtime_error("unsupported type " + type);
}

}  // namespace

void SchemaChecker::CheckNode(const std::string& file, const json& schema, const json& value,
                              const std::string& pointer, std::vector<std::string>& errors) const {
  auto fail = [&](const std::string& message) { errors.push_back(pointer + ": " + message); };
  if (auto ref = schema.find("$ref"); ref != schema.end()) {
    std::string target;
    const json& resolved = Resolve(file, ref->get<std::string>(), target);
    CheckNode(target, resolved, value, pointer, errors);
  }
  if (auto one = schema.find("oneOf"); one != schema.end()) {
    int matches = 0;
    for (const json& option : *one) {
      std::vector<std::string> sub;
      CheckNode(file, option, value, pointer, sub);
      matches += sub.empty();
    }
    if (matches != 1)
      fail("matches " + std::to_string(matches) + " of the oneOf schemas, not exactly one");
  }
  // if / then / else (draft 2020-12): the branch the "if" schema picks applies.
  if (auto cond = schema.find("if"); cond != schema.end()) {
    std::vector<std::string> sub;
    CheckNode(file, *cond, value, pointer, sub);
    const char* branch = sub.empty() ? "then" : "else";
    if (auto b = schema.find(branch); b != schema.end())
      CheckNode(file, *b, value, pointer, errors);
  }
  if (auto t = schema.find("type"); t != schema.end()) {
    bool any = false;
    for (const json& one : t->is_array() ? *t : json::array({*t})) any |= HasType(value, one);
    if (!any) return fail("expected type " + t->dump());
  }
  if (auto c = schema.find("const"); c != schema.end() && *c != value)
    fail("expected " + c->dump());
  if (auto e = schema.find("enum");
      e != schema.end() && std::find(e->begin(), e->end(), value) == e->end()) {
    fail("not one of " + e->dump());
  }
  if (value.is_number()) {
    const double v = value.get<double>();
    if (auto m = schema.find("minimum"); m != schema.end() && v < m->get<double>())
      fail("below minimum");
    if (auto m = schema.find("maximum"); m != schema.end() && v > m->get<double>())
      fail("above maximum");
  }
  if (value.is_array()) {
    if (auto m = schema.find("minItems"); m != schema.end() && value.size() < m->get<size_t>()) {
      fail("fewer than " + m->dump() + " items");
    }
    if (auto m = schema.find("maxItems"); m != schema.end() && value.size() > m->get<size_t>()) {
      fail("more than " + m->dump() + " items");
    }
    if (auto items = schema.find("items"); items != schema.end()) {
      for (size_t i = 0; i < value.size(); ++i) {
        CheckNode(file, *items, value[i], pointer + "/" + std::to_string(i), errors);
      }
    }
  }
  if (value.is_object()) {
    const json empty = json::object();
    const json& props = schema.contains("properties") ? schema["properties"] : empty;
    for (const json& key : schema.value("required", json::array())) {
      if (!value.contains(key.get<std::string>())) fail("missing " + key.get<std::string>());
    }
    const bool closed =
        schema.contains("additionalProperties") && schema["additionalProperties"] == false;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (props.contains(it.key())) {
        CheckNode(file, props[it.key()], it.value(), pointer + "/" + it.key(), errors);
      } else if (closed) {
        fail("unexpected field " + it.key());
      }
    }
  }
}

}  // namespace cspace::testing
