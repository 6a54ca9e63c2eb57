#pragma once
// The HTTP front of Api, on cpp-httplib. httplib stays out of this header.

#include <memory>
#include <optional>
#include <string>

#include "cspace/server/api.h"

namespace cspace::server {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0 picks a free port
  std::string data_dir = "./data";
  int threads = 4096;      // at most this many connections are served at once (a worker each)
  int compute_slots = 0;   // computations running at once; 0: one per core
  int compute_queue = 64;  // computations waiting for a slot; more get 503 + Retry-After
  int read_timeout_s = 5;  // idle or stalled connections are closed after this
  ApiLimits limits;
  std::size_t cache_mb = 256;  // C-space cache budget
  std::string token;           // --token or CSPACE_TOKEN: bearer token for mutating scene routes
  bool access_log = true;      // one JSON line per request on stderr
  bool demo_scene = true;      // store a demo scene when the store is empty
};

// Reads --host, --port, --data-dir, --threads, --max-body-mb, --max-vertices,
// --max-cells, --max-timeout-ms, --cache-mb, --token, --no-access-log and
// --no-demo-scene from argv[first..]; CSPACE_TOKEN is the token's default.
// Returns an error message for an unknown flag or a bad value.
std::optional<std::string> ParseServerFlags(int argc, char** argv, int first,
                                            ServerOptions* options);

class HttpServer {
 public:
  // Opens the scene store in options.data_dir; Bind() fails when it could not.
  explicit HttpServer(ServerOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds the socket; returns the bound port, or -1 with a message on stderr.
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
