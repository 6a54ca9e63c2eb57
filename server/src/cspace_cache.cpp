#include "cspace/server/cspace_cache.h"

#include <algorithm>

#include "cspace/planner/grid_polygons.h"
#include "cspace/planner/point_query_2d.h"
#include "cspace/planner/point_query_3d.h"
#include "cspace/planner/shortest_path_2d.h"
#include "cspace/planner/voxel_3d.h"

namespace cspace::server {
namespace {

std::size_t EstimateBytes(const geometry::Cspace2& c2, const geometry::Cspace3& c3) {
  std::size_t bytes = 512;
  // 2D: the polygons, and for the shortest paths a copy of them, their
  // boxes, a corner (72 bytes) and an indexed edge per vertex at most, and
  // the corners' kept tangent lists (about V^2 / 4 4-byte entries, for at
  // most kKeepCorners corners).
  std::size_t vertices = 0;
  for (const auto& p : c2.obstacles) {
    bytes += 2 * (64 + 16 * p.outer.size()) + 32 + 120 * p.outer.size();
    vertices += p.outer.size();
    for (const auto& h : p.holes) {
      bytes += 2 * (32 + 16 * h.size()) + 120 * h.size();
      vertices += h.size();
    }
  }
  const std::size_t kept = std::min(vertices, planner::ShortestPaths2d::kKeepCorners);
  bytes += kept * kept;
  // The offsets kept for the answer as arcs: their cores' rings.
  for (const auto& o : c2.offsets) {
    bytes += sizeof o + 16 * o.polygon.outer.size();
    for (const auto& h : o.polygon.holes) bytes += 32 + 16 * h.size();
  }
  for (const auto& p : c3.obstacles) {
    // The polytope, and about as much again twice over for its ConvexObstacle3
    // (vertices, faces, edges, silhouettes) and its ClearanceIndex3d body.
    std::size_t one = 64 + 24 * p.vertices.size();
    for (const auto& f : p.faces) one += 32 + 4 * f.size();
    bytes += 3 * one;
  }
  return bytes;
}

}  // namespace

CachedCspace::CachedCspace(geometry::Cspace2 cspace)
    : dimension_(2), cspace2_(std::move(cspace)), bytes_(EstimateBytes(cspace2_, cspace3_)) {}

CachedCspace::CachedCspace(geometry::Cspace3 cspace)
    : dimension_(3), cspace3_(std::move(cspace)), bytes_(EstimateBytes(cspace2_, cspace3_)) {}

// The layers' polygons (a ring vertex is 16 bytes, plus each ring's and
// polygon's own), copied once more for each plan's grid.
CachedCspace::CachedCspace(geometry::CspaceSe2 layers) : dimension_(2), layers_(std::move(layers)) {
  bytes_ = 512;
  for (const geometry::Cspace2& layer : layers_.layers) {
    for (const auto& p : layer.obstacles) {
      bytes_ += 2 * (96 + 16 * p.outer.size());
      for (const auto& h : p.holes) bytes_ += 2 * (32 + 16 * h.size());
    }
  }
}

// Both grids' words, and the voxel grid's byte per cell; in 2D also the
// exact search's polygons of the set cells (about 200 bytes a vertex, and
// the corners' kept tangent lists).
CachedCspace::CachedCspace(GridCspace grid)
    : dimension_(grid.cells.frame().Dimension()), grid_form_(true), grid_(std::move(grid)) {
  const std::size_t cells = grid_.cells.frame().Cells();
  bytes_ = 512 + 2 * (cells / 8 + 8) + cells;
  if (dimension_ == 2) {
    grid_polygon_vertices_ = planner::BlockedPolygonVertices(planner::OccupancyOfBits(grid_.cells));
    const std::size_t kept =
        std::min(grid_polygon_vertices_, planner::ShortestPaths2d::kKeepCorners);
    bytes_ += 200 * grid_polygon_vertices_ + kept * kept;
  }
}

CachedCspace::~CachedCspace() = default;

const planner::VoxelGrid& CachedCspace::GridVoxels() const {
  std::call_once(voxels_once_, [&] {
    voxels_ = std::make_unique<planner::VoxelGrid>(planner::VoxelGridFromBits(grid_.cells));
  });
  return *voxels_;
}

const std::vector<geometry::ConvexObstacle3>& CachedCspace::Contacts() const {
  std::call_once(contacts_once_, [&] { contacts_ = geometry::ContactTests(cspace3_.obstacles); });
  return contacts_;
}

const planner::ClearanceIndex2d& CachedCspace::Clearance2() const {
  std::call_once(clearance_once_, [&] {
    // Offsets (a disk robot; a rounded one among polygons) are answered
    // from their exact arcs, within about 2^-43 of the magnitude instead of
    // the polygons' tolerance (a ring that fails stays its polygon: no
    // retries from finer polygons before the first answer).
    clearance2_ = cspace2_.offsets.empty()
                      ? std::make_unique<planner::ClearanceIndex2d>(cspace2_.obstacles)
                      : std::make_unique<planner::ClearanceIndex2d>(
                            geometry::CurvedObstaclesAsBuilt(cspace2_).polygons);
  });
  return *clearance2_;
}

const planner::ClearanceIndex3d& CachedCspace::Clearance3() const {
  std::call_once(clearance_once_, [&] {
    clearance3_ = std::make_unique<planner::ClearanceIndex3d>(cspace3_.obstacles);
  });
  return *clearance3_;
}

const planner::ShortestPaths2d& CachedCspace::Paths2() const {
  std::call_once(paths_once_, [&] {
    paths2_ = std::make_unique<planner::ShortestPaths2d>(
        grid_form_ ? planner::BlockedPolygons(grid_.cells) : cspace2_.obstacles);
  });
  return *paths2_;
}

std::string CspaceCache::Key(const std::string& scene_id, long long version,
                             const std::string& rest) {
  return scene_id + '\n' + std::to_string(version) + '\n' + rest;
}

std::shared_ptr<const CachedCspace> CspaceCache::Get(const std::string& key) {
  std::lock_guard lock(mu_);
  const auto it = index_.find(key);
  if (it == index_.end()) {
    ++stats_.misses;
    return nullptr;
  }
  ++stats_.hits;
  lru_.splice(lru_.begin(), lru_, it->second);
  return it->second->second;
}

// An entry's bytes: its value's estimate and its key (twice: the list and
// the index each hold it), which for a grid's polygons is the grid itself.
std::size_t CspaceCache::EntryBytes(const Entry& e) {
  return e.second->bytes() + 2 * e.first.size();
}

void CspaceCache::Put(const std::string& key, std::shared_ptr<const CachedCspace> value) {
  std::lock_guard lock(mu_);
  Entry entry{key, std::move(value)};
  if (EntryBytes(entry) > budget_) return;
  if (const auto it = index_.find(key); it != index_.end()) {
    stats_.bytes -= EntryBytes(*it->second);
    lru_.erase(it->second);
    index_.erase(it);
  }
  stats_.bytes += EntryBytes(entry);
  lru_.push_front(std::move(entry));
  index_[key] = lru_.begin();
  while (stats_.bytes > budget_ && !lru_.empty()) {
    stats_.bytes -= EntryBytes(lru_.back());
    index_.erase(lru_.back().first);
    lru_.pop_back();
    ++stats_.evictions;
  }
}

void CspaceCache::EraseScene(const std::string& scene_id) {
  std::lock_guard lock(mu_);
  const std::string prefix = scene_id + '\n';
  for (auto it = lru_.begin(); it != lru_.end();) {
    if (it->first.compare(0, prefix.size(), prefix) == 0) {
      stats_.bytes -= EntryBytes(*it);
      index_.erase(it->first);
      it = lru_.erase(it);
    } else {
      ++it;
    }
  }
}

CacheStats CspaceCache::Stats() const {
  std::lock_guard lock(mu_);
  CacheStats s = stats_;
  s.entries = lru_.size();
  s.budget = budget_;
  return s;
}

}  // namespace cspace::server
