#include "cspace/server/problem.h"

#include <nlohmann/json.hpp>

namespace cspace::server {

Problem::Problem(int status, std::string slug, std::string title, std::string detail,
                 std::vector<FieldError> errors, std::string code)
    : std::runtime_error(detail),
      status_(status),
      slug_(std::move(slug)),
      title_(std::move(title)),
      detail_(std::move(detail)),
      errors_(std::move(errors)),
      code_(std::move(code)) {}

std::string Problem::Body() const {
  nlohmann::json j = {
      {"type", "/problems/" + slug_}, {"title", title_}, {"status", status_}, {"detail", detail_}};
  nlohmann::json list = nlohmann::json::array();
  for (const FieldError& e : errors_)
    list.push_back({{"pointer", e.pointer}, {"message", e.message}});
  j["errors"] = std::move(list);
  if (!code_.empty()) j["code"] = code_;
  // Replace invalid UTF-8 (it can come from echoed user keys) rather than throw.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Problem SchemaViolation(std::string pointer, std::string message) {
  std::string detail = message + (pointer.empty() ? "" : " (at " + pointer + ")");
  return Problem(422, "invalid-request", "Request does not match the schema", std::move(detail),
                 {{std::move(pointer), std::move(message)}});
}

std::string EscapePointerToken(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace cspace::server
