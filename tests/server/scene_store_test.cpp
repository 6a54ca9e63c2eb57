// The two scene stores (SQLite, PostgreSQL) against one set of semantics:
// versions that add one per replace under concurrent writers, writes that
// name the version they expect, listing that stays put under concurrent
// inserts, and (PostgreSQL) an outage and its end. Real SQLite files, a real
// PostgreSQL cluster (CTest's `postgres` fixture).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cspace/server/scene_store.h"
#include "postgres_db.h"

namespace cspace::server {
namespace {

const std::string kObstacles = R"([{"outer":[[0,0],[1,0],[1,1],[0,1]]}])";

class StoreTest : public ::testing::TestWithParam<std::string> {
 protected:
  // A fresh, empty store of the parameter's kind, named after the test.
  std::unique_ptr<SceneStore> Fresh() {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    name = name.substr(0, name.find('/'));
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return std::isalnum(c) ? std::tolower(c) : '_'; });
    std::string error;
    std::unique_ptr<SceneStore> store;
    if (GetParam() == "sqlite") {
      const std::string dir = ::testing::TempDir() + "/cspace-store-" + name;
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
      store = SceneStore::Open(dir, &error);
    } else {
      uri_ = testing::FreshPostgresDatabase("store_" + name, &error);
      if (!uri_.empty()) store = SceneStore::OpenPostgres(uri_, &error);
    }
    EXPECT_TRUE(store) << error;
    return store;
  }
  std::string uri_;  // the PostgreSQL database's
};

std::string Created(SceneStore& store, const std::string& name) {
  Scene s;
  std::string error;
  EXPECT_TRUE(store.Create(name, 2, kObstacles, &s, &error)) << error;
  return s.id;
}

TEST_P(StoreTest, VersionsAndConditionalWrites) {
  auto store = Fresh();
  ASSERT_TRUE(store);
  EXPECT_STREQ(store->kind(), GetParam().c_str());
  std::string error;
  EXPECT_TRUE(store->Reachable(&error)) << error;
  const std::string id = Created(*store, "a");
  Scene s;
  WriteResult r = store->Replace(id, "b", 2, kObstacles, std::nullopt, &s);
  ASSERT_EQ(r.outcome, StoreWrite::kDone) << r.error;
  EXPECT_EQ(s.version, 2);
  EXPECT_EQ(s.name, "b");
  r = store->Replace(id, "c", 2, kObstacles, 2, &s);
  ASSERT_EQ(r.outcome, StoreWrite::kDone) << r.error;
  EXPECT_EQ(s.version, 3);
  // A writer that read version 2 is refused and told the version there is.
  r = store->Replace(id, "stale", 2, kObstacles, 2, &s);
  EXPECT_EQ(r.outcome, StoreWrite::kStale);
  EXPECT_EQ(r.current_version, 3);
  EXPECT_EQ(store->Get(id)->name, "c");
  EXPECT_EQ(store->Replace("nosuchscene", "x", 2, kObstacles, std::nullopt, &s).outcome,
            StoreWrite::kNoScene);
  EXPECT_EQ(store->Replace("nosuchscene", "x", 2, kObstacles, 1, &s).outcome, StoreWrite::kNoScene);
  // Deletes likewise.
  r = store->Delete(id, 2);
  EXPECT_EQ(r.outcome, StoreWrite::kStale);
  EXPECT_EQ(r.current_version, 3);
  ASSERT_TRUE(store->Get(id));
  EXPECT_EQ(store->Delete(id, 3).outcome, StoreWrite::kDone);
  EXPECT_FALSE(store->Get(id, &error));
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(store->Delete(id, std::nullopt).outcome, StoreWrite::kNoScene);
  EXPECT_EQ(store->Count(), 0);
}

// 16 writers, each reading the scene and replacing the version it read,
// retrying when refused: every acknowledged replace has its own version, and
// together they are 2..N+1 with no gap and no repeat.
TEST_P(StoreTest, ConcurrentConditionalReplacesLoseNothing) {
  auto store = Fresh();
  ASSERT_TRUE(store);
  const std::string id = Created(*store, "shared");
  constexpr int kWriters = 16, kEach = 8;
  std::vector<std::vector<std::int64_t>> acknowledged(kWriters);
  std::atomic<int> refused{0}, failed{0};
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      for (int done = 0; done < kEach;) {
        const std::optional<Scene> seen = store->Get(id);
        if (!seen) {
          ++failed;
          return;
        }
        Scene s;
        const WriteResult r =
            store->Replace(id, "writer " + std::to_string(w), 2, kObstacles, seen->version, &s);
        if (r.outcome == StoreWrite::kDone) {
          EXPECT_EQ(s.version, seen->version + 1);
          acknowledged[w].push_back(s.version);
          ++done;
        } else if (r.outcome == StoreWrite::kStale) {
          EXPECT_GT(r.current_version, seen->version);
          ++refused;
        } else {
          ADD_FAILURE() << "replace: " << r.error;
          ++failed;
          return;
        }
      }
    });
  }
  for (auto& t : writers) t.join();
  ASSERT_EQ(failed, 0);
  std::multiset<std::int64_t> versions;
  for (const auto& a : acknowledged) versions.insert(a.begin(), a.end());
  ASSERT_EQ(versions.size(), std::size_t{kWriters * kEach});
  std::int64_t expected = 2;
  for (std::int64_t v : versions) EXPECT_EQ(v, expected++);  // no gap, no repeat
  EXPECT_EQ(store->Get(id)->version, 1 + kWriters * kEach);
  EXPECT_GT(refused, 0);  // they did race
}

// Unconditional replaces from 16 threads: each adds exactly one.
TEST_P(StoreTest, ConcurrentReplacesEachAddOne) {
  auto store = Fresh();
  ASSERT_TRUE(store);
  const std::string id = Created(*store, "shared");
  constexpr int kWriters = 16, kEach = 10;
  std::vector<std::thread> writers;
  std::vector<std::vector<std::int64_t>> seen(kWriters);
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      for (int i = 0; i < kEach; ++i) {
        Scene s;
        const WriteResult r = store->Replace(id, "w", 2, kObstacles, std::nullopt, &s);
        ASSERT_EQ(r.outcome, StoreWrite::kDone) << r.error;
        seen[w].push_back(s.version);
      }
    });
  }
  for (auto& t : writers) t.join();
  std::set<std::int64_t> versions;
  for (const auto& v : seen) versions.insert(v.begin(), v.end());
  EXPECT_EQ(versions.size(), std::size_t{kWriters * kEach});
  EXPECT_EQ(*versions.begin(), 2);
  EXPECT_EQ(*versions.rbegin(), 1 + kWriters * kEach);
}

// While 4 threads insert, a reader pages through the list again and again: a
// full page, once seen, never changes (new scenes only come after it), and
// every listed total is at least the scenes listed.
TEST_P(StoreTest, ListingIsStableUnderConcurrentInserts) {
  auto store = Fresh();
  ASSERT_TRUE(store);
  for (int i = 0; i < 10; ++i) Created(*store, "before " + std::to_string(i));
  std::atomic<bool> stop{false};
  std::vector<std::thread> inserters;
  for (int w = 0; w < 4; ++w) {
    inserters.emplace_back([&, name = std::string("inserter ") + std::to_string(w)] {
      for (int i = 0; i < 40 && !stop; ++i) Created(*store, name);
    });
  }
  std::vector<std::vector<std::string>> pages;  // the first full version of each page
  std::int64_t last_total = 0;
  for (int round = 0; round < 60; ++round) {
    for (std::int64_t page = 0;; ++page) {
      std::int64_t total = 0;
      std::string error;
      const std::vector<Scene> got = store->List(page * 10, 10, &total, &error);
      ASSERT_TRUE(error.empty()) << error;
      EXPECT_GE(total, page * 10 + static_cast<std::int64_t>(got.size()));
      EXPECT_GE(total, last_total);  // inserts only: never fewer
      last_total = total;
      if (got.size() < 10) break;
      std::vector<std::string> ids;
      for (const Scene& s : got) ids.push_back(s.id);
      if (static_cast<std::size_t>(page) == pages.size()) pages.push_back(ids);
      EXPECT_EQ(ids, pages[page]) << "page " << page << " changed under inserts";
    }
  }
  stop = true;
  for (auto& t : inserters) t.join();
  std::int64_t total = 0;
  store->List(0, 1000, &total);
  EXPECT_EQ(total, store->Count());
  EXPECT_GE(pages.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Stores, StoreTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& param_info) { return param_info.param; });

// Runs the throwaway-cluster script; its exit status.
int PgScript(const std::string& command, const std::string& dir) {
  return std::system(
      (std::string(CSPACE_PG_SCRIPT) + " " + command + " '" + dir + "' >/dev/null").c_str());
}

// PostgreSQL stopped: reads and writes fail with an error (nothing hangs, no
// crash), Reachable says so; started again: the pooled connections, broken by
// the restart, are replaced and everything acknowledged before is there. On
// a cluster of its own, so that the other tests' cluster stays up.
TEST(PostgresStore, OutageFailsCleanlyAndEnds) {
  // Per process: two builds' suites may run at once.
  const std::string dir = ::testing::TempDir() + "/cspace-pg-outage-" + std::to_string(getpid());
  ASSERT_EQ(PgScript("reset", dir), 0);
  struct StopAtEnd {
    std::string dir;
    ~StopAtEnd() {
      PgScript("stop", dir);
      std::filesystem::remove_all(dir);
    }
  } stop_at_end{dir};
  std::string error;
  auto store =
      SceneStore::OpenPostgres("postgresql:///cspace?host=" + dir + "&user=cspace", &error);
  ASSERT_TRUE(store) << error;
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(Created(*store, "kept " + std::to_string(i)));
  ASSERT_EQ(PgScript("stop", dir), 0);
  EXPECT_FALSE(store->Reachable(&error));
  EXPECT_NE(error.find("PostgreSQL"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(store->Get(ids[0], &error));
  EXPECT_FALSE(error.empty());
  Scene s;
  error.clear();
  EXPECT_FALSE(store->Create("lost", 2, kObstacles, &s, &error));
  EXPECT_FALSE(error.empty());
  const WriteResult r = store->Replace(ids[0], "x", 2, kObstacles, std::nullopt, &s);
  EXPECT_EQ(r.outcome, StoreWrite::kFailed);
  EXPECT_FALSE(r.error.empty());
  EXPECT_EQ(store->Count(), -1);
  ASSERT_EQ(PgScript("start", dir), 0);
  EXPECT_TRUE(store->Reachable(&error)) << error;
  EXPECT_EQ(store->Count(), 5);
  for (const std::string& id : ids) EXPECT_TRUE(store->Get(id));
  EXPECT_EQ(store->Replace(ids[0], "x", 2, kObstacles, 1, &s).outcome, StoreWrite::kDone);
  EXPECT_EQ(s.version, 2);
}

// A row lock held by another session (a stuck client, an administrator's
// open transaction) makes a replace fail with an error, not wait without end:
// here after the 300 ms lock_timeout the URI sets (the default is 5 s; the
// URI's options override the store's defaults).
TEST(PostgresStore, AHeldLockIsAnErrorNotAHang) {
  std::string error;
  const std::string uri = testing::FreshPostgresDatabase("store_lock", &error);
  ASSERT_FALSE(uri.empty()) << error;
  auto store = SceneStore::OpenPostgres(uri + "&options=-c%20lock_timeout%3D300", &error);
  ASSERT_TRUE(store) << error;
  const std::string id = Created(*store, "locked");
  const std::string psql = std::string(CSPACE_PG_SCRIPT) + " psql '" +
                           std::getenv("CSPACE_TEST_POSTGRES_DIR") + "' store_lock ";
  // Holds the row for 6 s in the background; waits until it does.
  ASSERT_EQ(std::system((psql + "-c \"BEGIN; SELECT 1 FROM scenes WHERE id = '" + id +
                         "' FOR UPDATE; SELECT pg_sleep(6); COMMIT;\" >/dev/null 2>&1 &")
                            .c_str()),
            0);
  const std::string holding =
      psql +
      "-Atc \"SELECT 1 FROM pg_stat_activity WHERE state = 'active' AND query LIKE "
      "'%pg_sleep(6)%' AND pid <> pg_backend_pid()\" | grep -q 1";
  bool held = false;
  for (int i = 0; i < 100 && !(held = std::system(holding.c_str()) == 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(held) << "the background session did not take the lock";
  Scene s;
  const auto t0 = std::chrono::steady_clock::now();
  const WriteResult r = store->Replace(id, "x", 2, kObstacles, std::nullopt, &s);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.outcome, StoreWrite::kFailed);
  EXPECT_NE(r.error.find("lock timeout"), std::string::npos) << r.error;
  EXPECT_LT(seconds, 2.0);
  // The store goes on: once the lock is gone the replace goes through.
  WriteResult again;
  for (int i = 0; i < 40 && again.outcome != StoreWrite::kDone; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    again = store->Replace(id, "x", 2, kObstacles, std::nullopt, &s);
  }
  EXPECT_EQ(again.outcome, StoreWrite::kDone) << again.error;
  EXPECT_EQ(s.version, 2);
}

TEST(PostgresStore, UnreachableAtStartIsAClearError) {
  std::string error;
  EXPECT_FALSE(SceneStore::OpenPostgres(
      "postgresql:///cspace?host=/nonexistent-socket-dir&user=cspace", &error));
  EXPECT_NE(error.find("cannot connect to PostgreSQL"), std::string::npos) << error;
  EXPECT_TRUE(SceneStore::IsPostgresUri("postgres://h/db"));
  EXPECT_FALSE(SceneStore::IsPostgresUri("./data"));
}

}  // namespace
}  // namespace cspace::server
