#pragma once
// The HTTP front of Api, on cpp-httplib. httplib stays out of this header.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cspace/server/api.h"

namespace cspace::server {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0 picks a free port
  std::string data_dir = "./data";
  // --store: a postgresql:// URI (replicas sharing one store), or empty for
  // the SQLite file in data_dir.
  std::string store;
  int threads = 4096;      // at most this many requests are served at once (a worker each)
  int compute_slots = 0;   // computations running at once; 0: one per core
  int compute_queue = 64;  // computations waiting for a slot; more get 503 + Retry-After
  int read_timeout_s = 5;  // idle or stalled connections are closed after this
  // Connections one client address may keep open; past it the idlest are
  // shut down (0: no cap).
  int max_connections_per_client = 256;
  // Working memory the running computations may hold together (estimated
  // from their bodies, Admission::EstimateBytes); more wait or get 503.
  std::size_t memory_mb = 4096;
  ApiLimits limits;
  std::size_t cache_mb = 256;  // C-space cache budget
  std::string token;           // --token or CSPACE_TOKEN: bearer token for mutating scene routes
  bool access_log = true;      // one JSON line per request on stderr
  bool demo_scene = true;      // store a demo scene when the store is empty
  bool read_only = false;      // serve an existing store without writing it
  // Origins (e.g. "http://localhost:3000") whose pages may call the API
  // (CORS); requests from any other site's page are refused with 403.
  std::vector<std::string> allow_origins;
};

// Reads --host, --port, --data-dir, --store, --threads, --max-body-mb, --max-vertices,
// --max-cells, --max-timeout-ms, --cache-mb, --token, --no-access-log and
// --no-demo-scene from argv[first..]; CSPACE_TOKEN is the token's default.
// Returns an error message for an unknown flag or a bad value.
std::optional<std::string> ParseServerFlags(int argc, char** argv, int first,
                                            ServerOptions* options);

class HttpServer {
 public:
  // Opens the scene store (options.store, or SQLite in options.data_dir);
  // Bind() fails when it could not.
  explicit HttpServer(ServerOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds the socket; returns the bound port, or with a message on stderr -2
  // when the scene store could not be opened and -1 when the port could not
  // be bound.
  int Bind();
  // Serves until Stop(); returns false when the socket failed.
  bool Serve();
  // Thread-safe; Serve() returns soon after.
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `cspace-server` and `cspace serve`: binds, prints the URL on stdout, serves
// until SIGINT or SIGTERM. Returns the process exit code.
int RunServer(const ServerOptions& options);

}  // namespace cspace::server
