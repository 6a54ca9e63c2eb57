// cspace-server: the HTTP JSON API on the embedded defaults.
#include <cstdio>

#include "cspace/server/http_server.h"

int main(int argc, char** argv) {
  cspace::server::ServerOptions options;
  if (auto err = cspace::server::ParseServerFlags(argc, argv, 1, &options)) {
    std::fprintf(stderr,
                 "cspace-server: %s\nusage: cspace-server [--host H] [--port P] [--data-dir DIR] "
                 "[--store postgresql://...] [--read-only] [--threads N] [--max-body-mb M]\n",
                 err->c_str());
    return 2;
  }
  return cspace::server::RunServer(options);
}
