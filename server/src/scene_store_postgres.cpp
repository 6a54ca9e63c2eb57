// The scene store on PostgreSQL (libpq), shared by several servers.
//
// Durability: every connection runs with synchronous_commit = on, so a
// commit returns once its WAL record is flushed; a write is acknowledged only
// after its COMMIT returned. Versions: a replace is one UPDATE that adds one
// to the version, and with an expected version its WHERE names it; under
// READ COMMITTED a second writer on the same row waits for the first and
// re-checks the WHERE against the row the first wrote, so no update is lost
// and a stale writer gets kStale. Listing: creations take a transaction-scoped
// advisory lock before drawing their seq, so seq order is commit order and a
// page once listed never changes under concurrent inserts.
//
// Outages: connections are pooled; when the server restarts, a pooled
// connection is broken. Reads are sent again on a new connection; a write
// starts with BEGIN, which is sent again the same way, so nothing of a write
// is ever sent twice. A COMMIT whose answer is lost is reported as a failure
// saying the write may or may not have been stored.

#include <libpq-fe.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cspace/server/scene_store.h"
#include "scene_store_internal.h"

namespace cspace::server {
namespace {

using internal::NewSceneId;
using internal::NowIso;

using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;
using Param = std::optional<std::string>;  // nullopt: SQL NULL

// Keys of the transaction-scoped advisory locks ('cspa' and 'cspb').
constexpr const char* kSchemaLock = "1668510817";
constexpr const char* kCreateLock = "1668510818";

// Connections one server holds at most; more requests wait for one.
constexpr std::size_t kMaxConnections = 16;
constexpr auto kConnectionWait = std::chrono::seconds(10);

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS scenes ("
    "  seq BIGSERIAL PRIMARY KEY,"
    "  id TEXT NOT NULL UNIQUE,"
    "  name TEXT NOT NULL,"
    "  dimension INTEGER NOT NULL,"
    "  version BIGINT NOT NULL,"
    "  obstacles TEXT NOT NULL,"
    "  created TEXT NOT NULL,"
    "  updated TEXT NOT NULL)";

// libpq's messages on one line: their newlines and tabs (one message can
// hold several lines) become single spaces, and the last one goes.
std::string Trimmed(const char* message) {
  std::string s;
  for (const char* p = message != nullptr ? message : ""; *p != '\0'; ++p) {
    const bool space = *p == '\n' || *p == '\t' || *p == ' ';
    if (!space) {
      s += *p;
    } else if (!s.empty() && s.back() != ' ') {
      s += ' ';
    }
  }
  if (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? "unknown PostgreSQL error" : s;
}

bool Succeeded(const PGresult* r) {
  const ExecStatusType status = PQresultStatus(r);
  return status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK;
}

Result Exec(PGconn* c, const char* sql, const std::vector<Param>& params = {}) {
  std::vector<const char*> values;
  for (const Param& p : params) values.push_back(p ? p->c_str() : nullptr);
  return Result(PQexecParams(c, sql, static_cast<int>(values.size()), nullptr, values.data(),
                             nullptr, nullptr, 0),
                PQclear);
}

std::string Text(const PGresult* r, int row, int column) {
  return std::string(PQgetvalue(r, row, column),
                     static_cast<std::size_t>(PQgetlength(r, row, column)));
}

std::int64_t Int(const PGresult* r, int row, int column) {
  return std::stoll(Text(r, row, column));
}

class PostgresStore final : public SceneStore {
 public:
  explicit PostgresStore(std::string uri) : uri_(std::move(uri)) {}
  ~PostgresStore() override {
    for (PGconn* c : idle_) PQfinish(c);
  }

  // Creates the table (once, whichever server gets there first).
  bool Initialise(std::string* error);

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
  bool Reachable(std::string* error) const override;
  bool read_only() const override { return false; }
  const char* kind() const override { return "postgresql"; }

 private:
  // A pooled connection, given back when the lease ends unless it broke.
  class Lease {
   public:
    Lease(const PostgresStore* store, PGconn* c) : store_(store), c_(c) {}
    Lease(Lease&& o) noexcept : store_(o.store_), c_(o.c_) { o.c_ = nullptr; }
    Lease& operator=(Lease&&) = delete;
    ~Lease() {
      if (c_ != nullptr) store_->GiveBack(c_);
    }
    PGconn* get() const { return c_; }
    explicit operator bool() const { return c_ != nullptr; }
    // Drops a broken connection and every pooled one (after a restart they
    // are all broken) and takes a new one.
    bool Renew(std::string* error) {
      store_->GiveBack(c_);
      store_->DropIdle();
      c_ = store_->Take(error);
      return c_ != nullptr;
    }

   private:
    const PostgresStore* store_;
    PGconn* c_;
  };

  PGconn* Connect(std::string* error) const;
  PGconn* Take(std::string* error) const;
  void GiveBack(PGconn* c) const;
  void DropIdle() const;
  Lease Acquire(std::string* error) const { return Lease(this, Take(error)); }

  // Runs a statement that may be sent twice (a read, or BEGIN): on a
  // connection found broken it is sent again on a new one. nullptr with
  // *error set when it failed.
  Result Retried(Lease& lease, const char* sql, const std::vector<Param>& params,
                 std::string* error) const;
  // A lease whose connection has begun a transaction; empty with *error set
  // when none could.
  Lease Begin(std::string* error) const;
  // Commits; false with *error set when the outcome is unknown or failed.
  static bool Commit(const Lease& lease, std::string* error);
  // A statement of a write failed: rolls back and says why.
  static WriteResult RolledBack(const Lease& lease);
  // A replace or delete that changed no row: there is no such scene, or it
  // is at another version. Rolls back.
  static WriteResult Unchanged(const Lease& lease, const std::string& id);

  std::string uri_;
  mutable std::mutex mu_;
  mutable std::condition_variable returned_;
  mutable std::vector<PGconn*> idle_;
  mutable std::size_t open_ = 0;  // connections out of the pool or in it
};

PGconn* PostgresStore::Connect(std::string* error) const {
  // Defaults the URI may override (libpq keeps the last value of a key; the
  // URI, expanded from dbname, comes last): no wait without an end - a lock
  // held elsewhere is an error after 5 s and any statement after 10 s, and a
  // TCP peer that went silent is given up after about 10 s.
  const char* keys[] = {"connect_timeout",
                        "application_name",
                        "options",
                        "keepalives_idle",
                        "keepalives_interval",
                        "keepalives_count",
                        "tcp_user_timeout",
                        "dbname",
                        nullptr};
  const char* values[] = {"3",
                          "cspace-server",
                          "-c lock_timeout=5000 -c statement_timeout=10000",
                          "5",
                          "2",
                          "3",
                          "10000",
                          uri_.c_str(),
                          nullptr};
  PGconn* c = PQconnectdbParams(keys, values, /*expand_dbname=*/1);
  if (c == nullptr || PQstatus(c) != CONNECTION_OK) {
    *error = "cannot connect to PostgreSQL: " + Trimmed(c ? PQerrorMessage(c) : "out of memory");
    PQfinish(c);
    return nullptr;
  }
  // Durable acknowledgements whatever the server's default.
  Result r = Exec(c, "SET synchronous_commit = on");
  if (!Succeeded(r.get())) {
    *error = "cannot set up a PostgreSQL connection: " + Trimmed(PQerrorMessage(c));
    PQfinish(c);
    return nullptr;
  }
  return c;
}

PGconn* PostgresStore::Take(std::string* error) const {
  {
    std::unique_lock lock(mu_);
    if (!returned_.wait_for(lock, kConnectionWait,
                            [&] { return !idle_.empty() || open_ < kMaxConnections; })) {
      *error = "no PostgreSQL connection came free within 10 s";
      return nullptr;
    }
    if (!idle_.empty()) {
      PGconn* c = idle_.back();
      idle_.pop_back();
      return c;
    }
    ++open_;
  }
  PGconn* c = Connect(error);
  if (c == nullptr) {
    std::lock_guard lock(mu_);
    --open_;
    returned_.notify_one();
  }
  return c;
}

void PostgresStore::GiveBack(PGconn* c) const {
  if (c == nullptr) return;
  const bool healthy = PQstatus(c) == CONNECTION_OK && PQtransactionStatus(c) == PQTRANS_IDLE;
  std::lock_guard lock(mu_);
  if (healthy) {
    idle_.push_back(c);
  } else {
    PQfinish(c);
    --open_;
  }
  returned_.notify_one();
}

void PostgresStore::DropIdle() const {
  std::lock_guard lock(mu_);
  for (PGconn* c : idle_) PQfinish(c);
  open_ -= idle_.size();
  idle_.clear();
  returned_.notify_all();
}

Result PostgresStore::Retried(Lease& lease, const char* sql, const std::vector<Param>& params,
                              std::string* error) const {
  for (int attempt = 0; lease; ++attempt) {
    Result r = Exec(lease.get(), sql, params);
    if (Succeeded(r.get())) return r;
    if (PQstatus(lease.get()) == CONNECTION_OK || attempt == 1) {
      *error = Trimmed(PQerrorMessage(lease.get()));
      return Result(nullptr, PQclear);
    }
    if (!lease.Renew(error)) break;
  }
  return Result(nullptr, PQclear);
}

PostgresStore::Lease PostgresStore::Begin(std::string* error) const {
  Lease lease = Acquire(error);
  if (!Retried(lease, "BEGIN", {}, error)) return Lease(this, nullptr);
  return lease;
}

bool PostgresStore::Commit(const Lease& lease, std::string* error) {
  Result r = Exec(lease.get(), "COMMIT");
  if (Succeeded(r.get())) return true;
  *error = PQstatus(lease.get()) == CONNECTION_OK
               ? Trimmed(PQerrorMessage(lease.get()))
               : "the connection to PostgreSQL was lost during COMMIT; the write may or may not "
                 "have been stored: " +
                     Trimmed(PQerrorMessage(lease.get()));
  return false;
}

WriteResult PostgresStore::RolledBack(const Lease& lease) {
  WriteResult failed{StoreWrite::kFailed, Trimmed(PQerrorMessage(lease.get())), 0};
  Exec(lease.get(), "ROLLBACK");
  return failed;
}

WriteResult PostgresStore::Unchanged(const Lease& lease, const std::string& id) {
  const Result v = Exec(lease.get(), "SELECT version FROM scenes WHERE id = $1", {id});
  if (!Succeeded(v.get())) return RolledBack(lease);
  Exec(lease.get(), "ROLLBACK");
  if (PQntuples(v.get()) == 0) return {StoreWrite::kNoScene, "", 0};
  return {StoreWrite::kStale, "", Int(v.get(), 0, 0)};
}

bool PostgresStore::Initialise(std::string* error) {
  Lease lease = Begin(error);
  if (!lease) return false;
  for (const std::string& sql :
       {std::string("SELECT pg_advisory_xact_lock(") + kSchemaLock + ")", std::string(kSchema)}) {
    if (!Succeeded(Exec(lease.get(), sql.c_str()).get())) {
      *error = "cannot create the scenes table: " + RolledBack(lease).error;
      return false;
    }
  }
  return Commit(lease, error);
}

bool PostgresStore::Create(const std::string& name, int dimension, const std::string& obstacles,
                           Scene* out, std::string* error) {
  Scene s{NewSceneId(), name, dimension, 1, obstacles, NowIso(), {}};
  s.updated = s.created;
  Lease lease = Begin(error);
  if (!lease) return false;
  if (!Succeeded(
          Exec(lease.get(), "SELECT pg_advisory_xact_lock($1::bigint)", {kCreateLock}).get()) ||
      !Succeeded(Exec(lease.get(),
                      "INSERT INTO scenes (id, name, dimension, version, obstacles, created, "
                      "updated) VALUES ($1, $2, $3::integer, 1, $4, $5, $5)",
                      {s.id, s.name, std::to_string(dimension), s.obstacles, s.created})
                     .get())) {
    *error = RolledBack(lease).error;
    return false;
  }
  if (!Commit(lease, error)) return false;
  *out = std::move(s);
  return true;
}

std::optional<Scene> PostgresStore::Get(const std::string& id, std::string* error) const {
  std::string failure;
  Lease lease = Acquire(&failure);
  const Result r = Retried(lease,
                           "SELECT id, name, dimension, version, obstacles, created, updated "
                           "FROM scenes WHERE id = $1",
                           {id}, &failure);
  if (error != nullptr) *error = r ? "" : failure;
  if (!r || PQntuples(r.get()) == 0) return std::nullopt;
  const PGresult* p = r.get();
  return Scene{Text(p, 0, 0), Text(p, 0, 1), static_cast<int>(Int(p, 0, 2)),
               Int(p, 0, 3),  Text(p, 0, 4), Text(p, 0, 5),
               Text(p, 0, 6)};
}

std::vector<Scene> PostgresStore::List(std::int64_t offset, std::int64_t limit, std::int64_t* total,
                                       std::string* error) const {
  std::string failure;
  std::vector<Scene> out;
  *total = 0;
  Lease lease = Acquire(&failure);
  // One statement, one snapshot: the page and the total agree.
  const Result r = Retried(lease,
                           "SELECT id, name, dimension, version, created, updated, "
                           "(SELECT COUNT(*) FROM scenes) FROM scenes ORDER BY seq "
                           "LIMIT $1::bigint OFFSET $2::bigint",
                           {std::to_string(limit), std::to_string(offset)}, &failure);
  if (r) {
    const PGresult* p = r.get();
    for (int i = 0; i < PQntuples(p); ++i) {
      out.push_back({Text(p, i, 0), Text(p, i, 1), static_cast<int>(Int(p, i, 2)), Int(p, i, 3), "",
                     Text(p, i, 4), Text(p, i, 5)});
    }
    if (PQntuples(p) > 0) {
      *total = Int(p, 0, 6);
    } else if (const Result c = Retried(lease, "SELECT COUNT(*) FROM scenes", {}, &failure)) {
      *total = Int(c.get(), 0, 0);
    }
  }
  if (error != nullptr) *error = r ? "" : failure;
  return out;
}

WriteResult PostgresStore::Replace(const std::string& id, const std::string& name, int dimension,
                                   const std::string& obstacles,
                                   std::optional<std::int64_t> if_version, Scene* out) {
  WriteResult result;
  const std::string now = NowIso();
  Lease lease = Begin(&result.error);
  if (!lease) return result;
  const Param expected = if_version ? Param(std::to_string(*if_version)) : std::nullopt;
  const Result r = Exec(lease.get(),
                        "UPDATE scenes SET name = $1, dimension = $2::integer, obstacles = $3, "
                        "version = version + 1, updated = $4 "
                        "WHERE id = $5 AND ($6::bigint IS NULL OR version = $6::bigint) "
                        "RETURNING version, created",
                        {name, std::to_string(dimension), obstacles, now, id, expected});
  if (!Succeeded(r.get())) return RolledBack(lease);
  if (PQntuples(r.get()) == 0) return Unchanged(lease, id);
  Scene s{id, name, dimension, Int(r.get(), 0, 0), obstacles, Text(r.get(), 0, 1), now};
  if (!Commit(lease, &result.error)) return result;
  *out = std::move(s);
  return {StoreWrite::kDone, "", out->version};
}

WriteResult PostgresStore::Delete(const std::string& id, std::optional<std::int64_t> if_version) {
  WriteResult result;
  Lease lease = Begin(&result.error);
  if (!lease) return result;
  const Param expected = if_version ? Param(std::to_string(*if_version)) : std::nullopt;
  const Result r = Exec(lease.get(),
                        "DELETE FROM scenes WHERE id = $1 "
                        "AND ($2::bigint IS NULL OR version = $2::bigint) RETURNING version",
                        {id, expected});
  if (!Succeeded(r.get())) return RolledBack(lease);
  if (PQntuples(r.get()) == 0) return Unchanged(lease, id);
  const std::int64_t version = Int(r.get(), 0, 0);
  if (!Commit(lease, &result.error)) return result;
  return {StoreWrite::kDone, "", version};
}

std::int64_t PostgresStore::Count() const {
  std::string error;
  Lease lease = Acquire(&error);
  const Result r = Retried(lease, "SELECT COUNT(*) FROM scenes", {}, &error);
  return r ? Int(r.get(), 0, 0) : -1;
}

bool PostgresStore::Reachable(std::string* error) const {
  Lease lease = Acquire(error);
  return Retried(lease, "SELECT 1", {}, error) != nullptr;
}

}  // namespace

std::unique_ptr<SceneStore> SceneStore::OpenPostgres(const std::string& uri, std::string* error) {
  auto store = std::make_unique<PostgresStore>(uri);
  if (!store->Initialise(error)) return nullptr;
  return store;
}

}  // namespace cspace::server
