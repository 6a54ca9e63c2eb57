#pragma once
// Databases on the throwaway PostgreSQL cluster that CTest's `postgres`
// fixture starts (scripts/pg-throwaway.sh; its directory in
// CSPACE_TEST_POSTGRES_DIR, the script in CSPACE_PG_SCRIPT).

#include <cstdio>
#include <cstdlib>
#include <string>

namespace cspace::testing {

// A new empty database `name` (lower case, digits, '_'), dropped first if
// there; its libpq URI. Empty, with *error set, when the cluster is not
// there: a test then fails (the fixture is part of `make test`; no skipping).
inline std::string FreshPostgresDatabase(const std::string& name, std::string* error) {
  const char* dir = std::getenv("CSPACE_TEST_POSTGRES_DIR");
  if (dir == nullptr || *dir == '\0') {
    *error = "CSPACE_TEST_POSTGRES_DIR is not set: run the test through ctest (fixture postgres)";
    return "";
  }
  const std::string command =
      std::string(CSPACE_PG_SCRIPT) + " createdb '" + dir + "' " + name + " 2>&1";
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) {
    *error = "cannot run " + command;
    return "";
  }
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int status = pclose(p);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  if (status != 0 || out.rfind("postgresql://", 0) != 0) {
    *error = command + ": " + out;
    return "";
  }
  return out;
}

}  // namespace cspace::testing
