// cspace: the same requests as the HTTP API, offline.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>

#include "cspace/server/api.h"
#include "cspace/server/http_server.h"

namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  cspace minkowski2d --in FILE|-   POST /v1/minkowski/2d with the body from FILE (- = stdin)\n"
    "  cspace cspace2d --in FILE|-      POST /v1/cspace/2d\n"
    "  cspace serve [server flags]      start the HTTP server (see cspace-server)\n"
    "  cspace version\n";

struct Command {
  const char* name;
  const char* method;
  const char* path;
};

constexpr Command kCommands[] = {
    {"minkowski2d", "POST", "/v1/minkowski/2d"},
    {"cspace2d", "POST", "/v1/cspace/2d"},
};

bool ReadInput(const std::string& name, std::string* out) {
  if (name == "-") {
    out->assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return true;
  }
  std::ifstream in(name, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

// Prints the response body exactly as the server would send it. Exit code 0
// for a 2xx status, 1 otherwise (the body then holds the problem+json).
int RunRequest(const Command& cmd, int argc, char** argv) {
  std::string input;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--in") == 0 && i + 1 < argc) {
      input = argv[++i];
    } else {
      std::fprintf(stderr, "cspace %s: unknown argument %s\n%s", cmd.name, argv[i], kUsage);
      return 2;
    }
  }
  if (input.empty()) {
    std::fprintf(stderr, "cspace %s: --in FILE is required\n%s", cmd.name, kUsage);
    return 2;
  }
  std::string body;
  if (!ReadInput(input, &body)) {
    std::fprintf(stderr, "cspace %s: cannot read %s: %s\n", cmd.name, input.c_str(),
                 std::strerror(errno));
    return 2;
  }
  const cspace::server::Api api;
  const cspace::server::ApiResponse res = api.Handle({cmd.method, cmd.path, std::move(body)});
  std::fwrite(res.body.data(), 1, res.body.size(), stdout);
  std::fputc('\n', stdout);
  return res.status >= 200 && res.status < 300 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string sub = argv[1];
  if (sub == "serve") {
    cspace::server::ServerOptions options;
    if (auto err = cspace::server::ParseServerFlags(argc, argv, 2, &options)) {
      std::fprintf(stderr, "cspace serve: %s\n", err->c_str());
      return 2;
    }
    return cspace::server::RunServer(options);
  }
  if (sub == "version" || sub == "--version") {
    std::printf("cspace %s\n", cspace::server::Version());
    return 0;
  }
  for (const Command& cmd : kCommands) {
    if (sub == cmd.name) return RunRequest(cmd, argc, argv);
  }
  std::fprintf(stderr, "cspace: unknown command %s\n%s", sub.c_str(), kUsage);
  return 2;
}
