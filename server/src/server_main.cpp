// cspace-server: the HTTP JSON API on the embedded defaults.
#include <malloc.h>

#include <cstdio>

#include "cspace/server/http_server.h"

int main(int argc, char** argv) {
  // Keep freed memory for the next request instead of giving it back: by
  // default glibc serves blocks above a sliding threshold (from 128 KiB) by
  // mmap and unmaps them on free, so every large request faulted its pages
  // in afresh, which on this project's machines cost more than the
  // computation (convex 4096 x 4096 over CBOR: 1.8 -> 0.65 ms Server-Timing
  // total; 3D spheres 1000 x 1000: 8.6 -> 4.1 ms). Blocks below 32 MiB now
  // come from the heaps, and a heap keeps up to 64 MiB free at its top.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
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
