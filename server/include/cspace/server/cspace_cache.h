#pragma once
// Computed C-spaces of stored scenes, kept in memory: an LRU with a byte
// budget. Keys begin with the scene id, so PUT and DELETE drop a scene's
// entries; the scene version is part of the key as well.

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/cspace_3d.h"

namespace cspace::planner {
class ClearanceIndex2d;
class ClearanceIndex3d;
}  // namespace cspace::planner

namespace cspace::server {

// A scene's C-space for one robot and reference: the domain objects, and
// what the queries on it need, built once. Encoders read these.
struct CachedCspace {
  int dimension = 2;
  geometry::Cspace2 cspace2;                      // 2D
  geometry::Cspace3 cspace3;                      // 3D
  std::vector<geometry::ConvexObstacle3> convex;  // 3D: exact contact tests (planning)
  std::shared_ptr<const planner::ClearanceIndex2d> clearance;    // 2D point queries
  std::shared_ptr<const planner::ClearanceIndex3d> clearance3d;  // 3D point queries
  std::size_t bytes = 0;                                         // estimated footprint
};

struct CacheStats {
  std::size_t hits = 0, misses = 0, entries = 0, bytes = 0, budget = 0, evictions = 0;
};

class CspaceCache {
 public:
  explicit CspaceCache(std::size_t budget_bytes) : budget_(budget_bytes) {}

  // The entry, now most recently used; nullptr (a miss) when absent.
  std::shared_ptr<const CachedCspace> Get(const std::string& key);
  // Inserts, evicting least recently used entries beyond the budget. An entry
  // larger than the whole budget is not kept.
  void Put(const std::string& key, std::shared_ptr<const CachedCspace> value);
  // Drops every entry of the scene.
  void EraseScene(const std::string& scene_id);
  CacheStats Stats() const;

  // The key of (scene, version, robot, reference): the robot and reference as
  // their canonical JSON text.
  static std::string Key(const std::string& scene_id, long long version, const std::string& rest);

 private:
  using Entry = std::pair<std::string, std::shared_ptr<const CachedCspace>>;
  mutable std::mutex mu_;
  std::list<Entry> lru_;  // front = most recent
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  std::size_t budget_;
  CacheStats stats_;
};

// Estimated bytes of a computed C-space and its query structures.
std::size_t EstimateBytes(const CachedCspace& c);

}  // namespace cspace::server
