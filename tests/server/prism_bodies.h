#pragma once
// Shared by the 3D memory tests (server_api_test, server_overload_test): two
// crossed prisms as a /v1/minkowski/3d body.

#include <nlohmann/json.hpp>

#include <vector>

#include "random_polytopes.h"

namespace cspace::testing {

// CrossedPrismPoints(sides) as {"a": {"vertices"}, "b": {"vertices"}}:
// about sides^2 edges in the sum from a body of about 100 bytes a side.
inline nlohmann::json CrossedPrisms(int sides) {
  const auto [a, b] = CrossedPrismPoints(sides);
  auto points = [](const std::vector<geometry::Point3>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const geometry::Point3& p : v) out.push_back({p.x, p.y, p.z});
    return out;
  };
  return {{"a", {{"vertices", points(a)}}}, {"b", {{"vertices", points(b)}}}};
}

}  // namespace cspace::testing
