#pragma once
// Stored scenes in an SQLite file (WAL journal, synchronous=FULL): a write
// returns only after it is durable, so an acknowledged scene survives a crash
// or kill -9 of the server. Thread-safe (one connection behind a mutex; the
// writes are small and the C-space work happens outside the lock).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cspace::server {

struct Scene {
  std::string id;
  std::string name;
  int dimension = 2;
  std::int64_t version = 1;  // incremented by every replace
  std::string obstacles;     // the JSON array as received (validated before storing)
  std::string created;       // ISO 8601 UTC
  std::string updated;
};

class SceneStore {
 public:
  // Opens (creating if needed) DIR/scenes.sqlite3. Returns nullptr and sets
  // *error when the file cannot be opened or initialised. With read_only the
  // file must exist and is only read (a read-only directory or mount); the
  // writes then fail, and the server refuses them before they get here.
  static std::unique_ptr<SceneStore> Open(const std::string& dir, std::string* error,
                                          bool read_only = false);
  ~SceneStore();
  SceneStore(const SceneStore&) = delete;
  SceneStore& operator=(const SceneStore&) = delete;

  // Each returns false with *error set on a database failure (disk full, I/O).
  bool Create(const std::string& name, int dimension, const std::string& obstacles, Scene* out,
              std::string* error);
  // nullopt when there is no such scene, or on a database failure, which then
  // sets *error (when given) non-empty.
  std::optional<Scene> Get(const std::string& id, std::string* error = nullptr) const;
  // Scenes ordered by creation, without their obstacles (summaries); *total
  // receives the number of stored scenes.
  std::vector<Scene> List(std::int64_t offset, std::int64_t limit, std::int64_t* total) const;
  // Replaces name, dimension and obstacles; false with an empty error when
  // there is no such scene.
  bool Replace(const std::string& id, const std::string& name, int dimension,
               const std::string& obstacles, Scene* out, std::string* error);
  // False with an empty *error when there was no such scene; false with
  // *error set on a database failure (the scene is then kept). On a full
  // disk a 1 MiB reserve file beside the database is given back so that the
  // delete, which frees space, goes through.
  bool Delete(const std::string& id, std::string* error);
  std::int64_t Count() const;
  bool read_only() const;

 private:
  struct Impl;
  explicit SceneStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace::server
