#include "cspace/server/scene_store.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>

#include "scene_store_internal.h"

namespace cspace::server {
namespace internal {

std::string NowIso() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string NewSceneId() {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  static const char* kHex = "0123456789abcdef";
  std::uint64_t v = rng();
  std::string id(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) id[i] = kHex[v & 15];
  return id;
}

}  // namespace internal
namespace {

using internal::NewSceneId;
using internal::NowIso;

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) { sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr); }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  bool ok() const { return stmt_ != nullptr; }
  void Bind(int i, const std::string& s) {
    sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
  }
  void Bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  int Step() { return sqlite3_step(stmt_); }
  std::string Text(int i) const {
    const unsigned char* t = sqlite3_column_text(stmt_, i);
    return t ? std::string(reinterpret_cast<const char*>(t), sqlite3_column_bytes(stmt_, i)) : "";
  }
  std::int64_t Int(int i) const { return sqlite3_column_int64(stmt_, i); }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS scenes ("
    "  seq INTEGER PRIMARY KEY AUTOINCREMENT,"
    "  id TEXT NOT NULL UNIQUE,"
    "  name TEXT NOT NULL,"
    "  dimension INTEGER NOT NULL,"
    "  version INTEGER NOT NULL,"
    "  obstacles TEXT NOT NULL,"
    "  created TEXT NOT NULL,"
    "  updated TEXT NOT NULL)";

// Space kept free for deletes on a full disk: SQLite appends a delete to the
// WAL like any write, so with no byte left even freeing space would fail.
// The reserve file is given back to let a delete through, then re-created.
constexpr std::size_t kReserveBytes = 1u << 20;

bool MakeReserve(const std::string& path) {
  if (std::filesystem::exists(path)) return true;
  std::ofstream f(path, std::ios::binary);
  const std::string block(64 << 10, '\0');
  for (std::size_t n = 0; n < kReserveBytes && f; n += block.size())
    f.write(block.data(), block.size());
  f.flush();
  if (!f) {
    f.close();
    std::filesystem::remove(path);
    return false;
  }
  return true;
}

// A read-only store: the file is opened for reading only. SQLite reads a WAL
// database only with its -shm beside it, which a read-only directory cannot
// hold once the last writer has closed (and removed it); with no -wal file
// left the database is complete in itself and is opened as immutable.
bool OpenReadOnly(const std::string& dir, const std::string& path, sqlite3** db,
                  std::string* error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = "cannot open " + path + " read-only: there is no store there";
    return false;
  }
  if (access(path.c_str(), R_OK) != 0) {
    *error = "cannot open " + path + " read-only: " + std::strerror(errno);
    return false;
  }
  const bool immutable =
      access(dir.c_str(), W_OK) != 0 && !std::filesystem::exists(path + "-wal", ec);
  const std::string uri = "file:" + path + (immutable ? "?immutable=1" : "?mode=ro");
  if (sqlite3_open_v2(uri.c_str(), db,
                      SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    *error = "cannot open " + path + " read-only: " + sqlite3_errmsg(*db);
    return false;
  }
  char* msg = nullptr;
  if (sqlite3_exec(*db, "SELECT COUNT(*) FROM scenes", nullptr, nullptr, &msg) != SQLITE_OK) {
    *error = "cannot read " + path + ": " + (msg ? msg : "?") +
             " (a corrupt or foreign file, or not a scene store)";
    sqlite3_free(msg);
    return false;
  }
  return true;
}

class SqliteStore final : public SceneStore {
 public:
  SqliteStore(sqlite3* db, std::string reserve, bool read_only)
      : db_(db), reserve_(std::move(reserve)), read_only_(read_only) {}
  ~SqliteStore() override { sqlite3_close(db_); }

  bool Create(const std::string& name, int dimension, const std::string& obstacles, Scene* out,
              std::string* error) override;
  std::optional<Scene> Get(const std::string& id, std::string* error) const override;
  std::vector<Scene> List(std::int64_t offset, std::int64_t limit, std::int64_t* total,
                          std::string* error) const override;
  WriteResult Replace(const std::string& id, const std::string& name, int dimension,
                      const std::string& obstacles, std::optional<std::int64_t> if_version,
                      Scene* out) override;
  WriteResult Delete(const std::string& id, std::optional<std::int64_t> if_version) override;
  std::int64_t Count() const override;
  bool Reachable(std::string*) const override { return true; }
  bool read_only() const override { return read_only_; }
  const char* kind() const override { return "sqlite"; }

 private:
  // Under mu_: the scene's version, 0 when there is none, -1 on failure.
  std::int64_t VersionOf(const std::string& id) const;
  WriteResult Failed() const { return {StoreWrite::kFailed, sqlite3_errmsg(db_), 0}; }

  sqlite3* db_;
  std::string reserve_;  // path of the reserve file
  bool read_only_;
  mutable std::mutex mu_;
};

std::int64_t SqliteStore::VersionOf(const std::string& id) const {
  Statement st(db_, "SELECT version FROM scenes WHERE id = ?");
  st.Bind(1, id);
  const int rc = st.ok() ? st.Step() : SQLITE_ERROR;
  return rc == SQLITE_ROW ? st.Int(0) : rc == SQLITE_DONE ? 0 : -1;
}

bool SqliteStore::Create(const std::string& name, int dimension, const std::string& obstacles,
                         Scene* out, std::string* error) {
  std::lock_guard lock(mu_);
  Scene s{NewSceneId(), name, dimension, 1, obstacles, NowIso(), {}};
  s.updated = s.created;
  Statement st(db_,
               "INSERT INTO scenes (id, name, dimension, version, obstacles, created, updated) "
               "VALUES (?, ?, ?, 1, ?, ?, ?)");
  st.Bind(1, s.id);
  st.Bind(2, s.name);
  st.Bind(3, std::int64_t{dimension});
  st.Bind(4, s.obstacles);
  st.Bind(5, s.created);
  st.Bind(6, s.updated);
  if (!st.ok() || st.Step() != SQLITE_DONE) {
    *error = sqlite3_errmsg(db_);
    return false;
  }
  *out = std::move(s);
  return true;
}

std::optional<Scene> SqliteStore::Get(const std::string& id, std::string* error) const {
  std::lock_guard lock(mu_);
  if (error != nullptr) error->clear();
  Statement st(db_,
               "SELECT id, name, dimension, version, obstacles, created, updated FROM scenes "
               "WHERE id = ?");
  st.Bind(1, id);
  const int rc = st.ok() ? st.Step() : SQLITE_ERROR;
  if (rc != SQLITE_ROW) {
    if (rc != SQLITE_DONE && error != nullptr) *error = sqlite3_errmsg(db_);
    return std::nullopt;
  }
  return Scene{st.Text(0), st.Text(1), static_cast<int>(st.Int(2)), st.Int(3), st.Text(4),
               st.Text(5), st.Text(6)};
}

std::vector<Scene> SqliteStore::List(std::int64_t offset, std::int64_t limit, std::int64_t* total,
                                     std::string* error) const {
  std::lock_guard lock(mu_);
  if (error != nullptr) error->clear();
  std::vector<Scene> out;
  Statement st(db_,
               "SELECT id, name, dimension, version, created, updated FROM scenes ORDER BY seq "
               "LIMIT ? OFFSET ?");
  st.Bind(1, limit);
  st.Bind(2, offset);
  int rc = st.ok() ? SQLITE_ROW : SQLITE_ERROR;
  while (rc == SQLITE_ROW && (rc = st.Step()) == SQLITE_ROW) {
    out.push_back({st.Text(0), st.Text(1), static_cast<int>(st.Int(2)), st.Int(3), "", st.Text(4),
                   st.Text(5)});
  }
  Statement count(db_, "SELECT COUNT(*) FROM scenes");
  const bool counted = count.ok() && count.Step() == SQLITE_ROW;
  *total = counted ? count.Int(0) : 0;
  if ((rc != SQLITE_DONE || !counted) && error != nullptr) *error = sqlite3_errmsg(db_);
  return out;
}

WriteResult SqliteStore::Replace(const std::string& id, const std::string& name, int dimension,
                                 const std::string& obstacles,
                                 std::optional<std::int64_t> if_version, Scene* out) {
  std::lock_guard lock(mu_);
  const std::string now = NowIso();
  // One connection behind mu_: nothing writes between this read and the update.
  const std::int64_t version = VersionOf(id);
  if (version < 0) return Failed();
  if (version == 0) return {StoreWrite::kNoScene, "", 0};
  if (if_version && *if_version != version) return {StoreWrite::kStale, "", version};
  Statement st(db_,
               "UPDATE scenes SET name = ?, dimension = ?, obstacles = ?, version = version + 1, "
               "updated = ? WHERE id = ? RETURNING version, created");
  st.Bind(1, name);
  st.Bind(2, std::int64_t{dimension});
  st.Bind(3, obstacles);
  st.Bind(4, now);
  st.Bind(5, id);
  if (!st.ok() || st.Step() != SQLITE_ROW) return Failed();
  *out = Scene{id, name, dimension, st.Int(0), obstacles, st.Text(1), now};
  if (st.Step() != SQLITE_DONE) return Failed();
  return {StoreWrite::kDone, "", out->version};
}

WriteResult SqliteStore::Delete(const std::string& id, std::optional<std::int64_t> if_version) {
  std::lock_guard lock(mu_);
  const std::int64_t version = VersionOf(id);
  if (version < 0) return Failed();
  if (version == 0) return {StoreWrite::kNoScene, "", 0};
  if (if_version && *if_version != version) return {StoreWrite::kStale, "", version};
  auto attempt = [&] {
    Statement st(db_, "DELETE FROM scenes WHERE id = ?");
    st.Bind(1, id);
    return st.ok() ? st.Step() : SQLITE_ERROR;
  };
  int rc = attempt();
  if (rc == SQLITE_FULL && std::filesystem::remove(reserve_)) {
    // The disk is full: give back the reserve so the delete (which frees
    // space) can be logged, fold the WAL into the database, and keep a new
    // reserve if there is room again.
    rc = attempt();
    if (rc == SQLITE_DONE) {
      sqlite3_exec(db_, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr);
    }
    MakeReserve(reserve_);
  }
  if (rc != SQLITE_DONE) return Failed();
  return {StoreWrite::kDone, "", version};
}

std::int64_t SqliteStore::Count() const {
  std::lock_guard lock(mu_);
  Statement st(db_, "SELECT COUNT(*) FROM scenes");
  return st.ok() && st.Step() == SQLITE_ROW ? st.Int(0) : -1;
}

}  // namespace

bool SceneStore::IsPostgresUri(const std::string& location) {
  return location.rfind("postgresql://", 0) == 0 || location.rfind("postgres://", 0) == 0;
}

std::unique_ptr<SceneStore> SceneStore::Open(const std::string& dir, std::string* error,
                                             bool read_only) {
  const std::string path = dir + "/scenes.sqlite3";
  sqlite3* db = nullptr;
  // Closes db on every early return.
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> guard(nullptr, sqlite3_close);
  // SQLite says only "unable to open database file"; name the cause.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = "cannot open " + path + ": it is a directory, not a database file";
    return nullptr;
  }
  if (read_only) {
    const bool opened = OpenReadOnly(dir, path, &db, error);
    guard.reset(db);
    if (!opened) return nullptr;
    return std::make_unique<SqliteStore>(guard.release(), "", true);
  }
  // The WAL journal needs DIR/scenes.sqlite3-wal and -shm beside the file.
  if (access(dir.c_str(), W_OK) != 0) {
    *error = "cannot open " + path + ": the data directory " + dir + " is not writable (" +
             std::strerror(errno) + "); --read-only serves its scenes without writing";
    return nullptr;
  }
  if (std::filesystem::exists(path, ec) && access(path.c_str(), R_OK | W_OK) != 0) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  const int rc =
      sqlite3_open_v2(path.c_str(), &db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
  guard.reset(db);
  if (rc != SQLITE_OK) {
    *error = "cannot open " + path + ": " + sqlite3_errmsg(db);
    return nullptr;
  }
  sqlite3_busy_timeout(db, 5000);
  // WAL with synchronous=FULL: a commit is on disk (the WAL fsynced) before
  // sqlite3_step returns, so an acknowledged write survives power loss.
  for (const char* sql : {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=FULL", kSchema}) {
    char* msg = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &msg) != SQLITE_OK) {
      *error = std::string("cannot initialise ") + path + ": " + (msg ? msg : "?") +
               " (a corrupt or foreign file: move it away to start with an empty store)";
      sqlite3_free(msg);
      return nullptr;
    }
  }
  const std::string reserve = dir + "/scenes.reserve";
  MakeReserve(reserve);
  return std::make_unique<SqliteStore>(guard.release(), reserve, false);
}

}  // namespace cspace::server
