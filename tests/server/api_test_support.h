#pragma once
// Shared by the request-core tests (server_api_test): the contract's schemas,
// a box polygon as JSON, request cores over a scene store or a busy budget.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "admission.h"
#include "cspace/server/api.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/metrics.h"
#include "cspace/server/scene_store.h"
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

// A request core over a fresh scene store (the real SQLite file) in
// TempDir()/name, with a C-space cache of cache_bytes.
struct SceneApi {
  explicit SceneApi(const std::string& name, std::size_t cache_bytes = 64 << 20)
      : cache(cache_bytes) {
    const std::string dir = ::testing::TempDir() + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::string error;
    store = SceneStore::Open(dir, &error);
    if (!store) ADD_FAILURE() << "scene store in " << dir << ": " << error;
    api = std::make_unique<Api>(ApiLimits{}, Service{store.get(), &cache, &metrics, ""});
  }
  std::unique_ptr<SceneStore> store;
  CspaceCache cache;
  Metrics metrics;
  std::unique_ptr<Api> api;
};

// A request core whose admission (2 slots, 64 MB) another computation holds
// 60 MB of, waiting 100 ms for memory: a request that asks for more than the
// 4 MB left is refused.
struct BusyMemoryApi {
  BusyMemoryApi() {
    if (admission.Enter(geometry::Deadline(), kOthers) != Admission::Outcome::kAdmitted) {
      ADD_FAILURE() << "the other computation was not admitted";
    }
    service.admission = &admission;
    service.admission_wait_ms = 100;
    api = std::make_unique<Api>(ApiLimits{}, service);
  }
  // The other computation leaves.
  void FreeTheOthers() { admission.Leave(kOthers); }
  static constexpr std::size_t kOthers = std::size_t{60} << 20;
  Admission admission{/*slots=*/2, /*queue=*/8, /*memory_bytes=*/std::size_t{64} << 20};
  Service service;
  std::unique_ptr<Api> api;
};

}  // namespace cspace::server
