#pragma once
// Shared by the request-core tests (server_api_test): the contract's schemas
// and a box polygon as JSON.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "json_schema_check.h"

namespace cspace::server {

// The schemas of proto/ (CSPACE_PROTO_DIR), loaded once.
inline const testing::SchemaChecker& Schemas() {
  static const testing::SchemaChecker checker(CSPACE_PROTO_DIR);
  return checker;
}

// A non-fatal failure naming the first violation when value breaks schema.
inline void ExpectConforms(const std::string& schema, const nlohmann::json& value) {
  const auto errors = Schemas().Check(schema, value);
  EXPECT_TRUE(errors.empty()) << schema << ": " << (errors.empty() ? "" : errors[0]);
}

// The axis-aligned box [x0, x1] x [y0, y1], counter-clockwise.
inline nlohmann::json Box(double x0, double y0, double x1, double y1) {
  return {{"outer", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

}  // namespace cspace::server
