#pragma once
// RFC 9457 problem details. Handlers throw Problem; Api::Handle turns it into
// an application/problem+json response. Nothing else is thrown across a handler.

#include <stdexcept>
#include <string>
#include <vector>

namespace cspace::server {

struct FieldError {
  std::string pointer;  // RFC 6901 JSON Pointer into the request body
  std::string message;
};

class Problem : public std::runtime_error {
 public:
  Problem(int status, std::string slug, std::string title, std::string detail,
          std::vector<FieldError> errors = {}, std::string code = {});

  int status() const { return status_; }
  const std::string& slug() const { return slug_; }
  const std::string& title() const { return title_; }
  const std::string& detail() const { return detail_; }
  const std::vector<FieldError>& errors() const { return errors_; }
  // A stable machine-readable reason, e.g. "self_intersection"; may be empty.
  const std::string& code() const { return code_; }

  // The problem+json document.
  std::string Body() const;

 private:
  int status_;
  std::string slug_;
  std::string title_;
  std::string detail_;
  std::vector<FieldError> errors_;
  std::string code_;
};

// 422 "invalid-request": the body is JSON but does not fit the schema.
Problem SchemaViolation(std::string pointer, std::string message);

// Escapes one reference token for a JSON Pointer ("~" -> "~0", "/" -> "~1").
std::string EscapePointerToken(const std::string& token);

}  // namespace cspace::server
