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
  int threads = 64;  // httplib holds one worker per keep-alive connection
  ApiLimits limits;
};

// Reads --host, --port, --data-dir, --threads, --max-body-mb from argv[first..].
// Returns an error message for an unknown flag or a bad value.
std::optional<std::string> ParseServerFlags(int argc, char** argv, int first,
                                            ServerOptions* options);

class HttpServer {
 public:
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
