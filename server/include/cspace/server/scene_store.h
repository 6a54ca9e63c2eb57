#pragma once
// Stored scenes, in one of two stores with the same semantics:
// - SQLite (Open): DIR/scenes.sqlite3, WAL journal, synchronous=FULL; the
//   embedded default, one server per file.
// - PostgreSQL (OpenPostgres): a libpq URI; several servers share it.
// In both, a write returns only after it is committed durably, so an
// acknowledged scene survives a crash or kill -9 of the server; a replace
// adds one to the version atomically, so concurrent writers never lose an
// update, and a replace or delete that names the version it expects is
// refused (kStale) when another writer got there first. Scenes are listed in
// the order their creation committed, so a page once read never changes
// under concurrent inserts (new scenes come after it). Thread-safe.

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

// How a replace or a delete ended.
enum class StoreWrite {
  kDone,
  kNoScene,  // there is no such scene
  kStale,    // the scene's version is not the one the writer named
  kFailed,   // a database failure (disk full, I/O, the server unreachable)
};

struct WriteResult {
  StoreWrite outcome = StoreWrite::kFailed;
  std::string error;                 // kFailed: what failed
  std::int64_t current_version = 0;  // kStale: the version the scene has
};

class SceneStore {
 public:
  // Opens (creating if needed) DIR/scenes.sqlite3. Returns nullptr and sets
  // *error when the file cannot be opened or initialised. With read_only the
  // file must exist and is only read (a read-only directory or mount); the
  // writes then fail, and the server refuses them before they get here.
  static std::unique_ptr<SceneStore> Open(const std::string& dir, std::string* error,
                                          bool read_only = false);
  // Connects to PostgreSQL at uri ("postgresql://user@host:port/db" or
  // "postgresql:///db?host=/socket/dir"), creating the scenes table if
  // needed. Returns nullptr and sets *error when the server cannot be
  // reached or the table cannot be made. Later outages are failed writes
  // and reads (kFailed, an error) until the server is back; connections are
  // re-made as needed.
  static std::unique_ptr<SceneStore> OpenPostgres(const std::string& uri, std::string* error);
  // True when location names PostgreSQL (a postgresql:// or postgres:// URI).
  static bool IsPostgresUri(const std::string& location);

  virtual ~SceneStore() = default;
  SceneStore(const SceneStore&) = delete;
  SceneStore& operator=(const SceneStore&) = delete;

  // False with *error set on a database failure.
  virtual bool Create(const std::string& name, int dimension, const std::string& obstacles,
                      Scene* out, std::string* error) = 0;
  // nullopt when there is no such scene, or on a database failure, which then
  // sets *error (when given) non-empty.
  virtual std::optional<Scene> Get(const std::string& id, std::string* error = nullptr) const = 0;
  // Scenes in creation order, without their obstacles (summaries); *total
  // receives the number of stored scenes. On a database failure *error (when
  // given) is set non-empty.
  virtual std::vector<Scene> List(std::int64_t offset, std::int64_t limit, std::int64_t* total,
                                  std::string* error = nullptr) const = 0;
  // Replaces name, dimension and obstacles and adds one to the version; with
  // if_version, only when the scene's version is that. *out is the scene as
  // stored (kDone).
  virtual WriteResult Replace(const std::string& id, const std::string& name, int dimension,
                              const std::string& obstacles, std::optional<std::int64_t> if_version,
                              Scene* out) = 0;
  // Deletes the scene; with if_version, only when its version is that. On a
  // full disk (SQLite) a 1 MiB reserve file beside the database is given
  // back so that the delete, which frees space, goes through.
  virtual WriteResult Delete(const std::string& id, std::optional<std::int64_t> if_version) = 0;
  // The number of stored scenes; -1 on a database failure.
  virtual std::int64_t Count() const = 0;
  // Whether the store answers now; false with *error saying why.
  virtual bool Reachable(std::string* error) const = 0;
  virtual bool read_only() const = 0;
  // "sqlite" or "postgresql".
  virtual const char* kind() const = 0;

 protected:
  SceneStore() = default;
};

}  // namespace cspace::server
