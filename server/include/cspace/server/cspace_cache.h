#pragma once
// Computed C-spaces of stored scenes, kept in memory: an LRU with a byte
// budget (each entry's estimate and its key). Keys begin with the scene id,
// so PUT and DELETE drop a scene's entries; the scene version is part of the
// key as well. The polygons of a stateless occupancy grid's blocked cells are
// kept here too, under a key of the grid's cells (plan_2d_route.cpp).

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/cspace_3d.h"
#include "cspace/geometry/cspace_se2.h"

namespace cspace::planner {
class ClearanceIndex2d;
class ClearanceIndex3d;
class ShortestPaths2d;
struct VoxelGrid;
}  // namespace cspace::planner

namespace cspace::server {

// A C-space grid by volume translation and what it was made from.
struct GridCspace {
  geometry::BitGrid cells;
  geometry::BitGrid obstacle;
  std::size_t obstacle_cells = 0;
  std::size_t robot_offsets = 0;
  std::string robot_form;    // solid, polygon, polytope or cells
  bool conservative = true;  // continuous placements (false: whole-cell translations)
};

// A scene's C-space for one robot and reference: the domain objects (the
// encoders read them), and what each kind of query needs, built on its first
// use (a scene only planned on never builds the clearance index). Shared
// between requests: the lazy parts are built once, under their own flag.
class CachedCspace {
 public:
  explicit CachedCspace(geometry::Cspace2 cspace);
  explicit CachedCspace(geometry::Cspace3 cspace);
  // A turning robot's orientation layers (a 2D scene's, for /plan/se2).
  explicit CachedCspace(geometry::CspaceSe2 layers);
  // A grid scene's C-space grid for one robot and outside rule.
  explicit CachedCspace(GridCspace grid);
  ~CachedCspace();

  int dimension() const { return dimension_; }
  const geometry::CspaceSe2& layers() const { return layers_; }
  const geometry::Cspace2& cspace2() const { return cspace2_; }
  const geometry::Cspace3& cspace3() const { return cspace3_; }
  const GridCspace& grid() const { return grid_; }
  // A grid scene's C-space grid as the planner's voxel grid (planning).
  const planner::VoxelGrid& GridVoxels() const;
  // 3D: the exact contact tests of the C-obstacles (planning).
  const std::vector<geometry::ConvexObstacle3>& Contacts() const;
  // The point queries' index (2D or 3D; over the exact arcs of a C-space of
  // offsets, CurvedObstacles).
  const planner::ClearanceIndex2d& Clearance2() const;
  const planner::ClearanceIndex3d& Clearance3() const;
  // 2D: the exact shortest paths' corners and index (planning); of a 2D
  // grid, among its set cells' polygons (planner::BlockedPolygons).
  const planner::ShortestPaths2d& Paths2() const;
  // A 2D grid's: the vertices of its set cells' polygons (counted when made).
  std::size_t GridPolygonVertices() const { return grid_polygon_vertices_; }
  // Estimated bytes, the lazy parts included (whether built or not).
  std::size_t bytes() const { return bytes_; }

 private:
  int dimension_;
  bool grid_form_ = false;  // made from a GridCspace
  std::size_t grid_polygon_vertices_ = 0;
  geometry::Cspace2 cspace2_;
  geometry::Cspace3 cspace3_;
  geometry::CspaceSe2 layers_;
  GridCspace grid_;
  std::size_t bytes_ = 0;
  mutable std::once_flag contacts_once_, clearance_once_, paths_once_, voxels_once_;
  mutable std::vector<geometry::ConvexObstacle3> contacts_;
  mutable std::unique_ptr<const planner::ClearanceIndex2d> clearance2_;
  mutable std::unique_ptr<const planner::ClearanceIndex3d> clearance3_;
  mutable std::unique_ptr<const planner::ShortestPaths2d> paths2_;
  mutable std::unique_ptr<const planner::VoxelGrid> voxels_;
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
  static std::size_t EntryBytes(const Entry& e);
  mutable std::mutex mu_;
  std::list<Entry> lru_;  // front = most recent
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  std::size_t budget_;
  CacheStats stats_;
};

}  // namespace cspace::server
