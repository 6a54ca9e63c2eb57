#include <cstdio>
#include <cstring>

#include "bench.h"

int main(int argc, char** argv) {
  const char* which = argc > 1 ? argv[1] : "all";
  struct Entry {
    const char* name;
    int (*run)();
  };
  const Entry entries[] = {
      {"minkowski2d-convex", &cspace::bench::RunMinkowski2dConvex},
      {"minkowski2d", &cspace::bench::RunMinkowski2d},
      {"minkowski3d", &cspace::bench::RunMinkowski3d},
      {"plan", &cspace::bench::RunPlan},
      {"query", &cspace::bench::RunQuery},
      {"e2e", &cspace::bench::RunE2e},
      {"curved", &cspace::bench::RunCurved},
      {"curve-methods", &cspace::bench::RunCurveMethods},
      {"grid", &cspace::bench::RunGrid},
      {"grid-exact", &cspace::bench::RunGridExact},
#ifdef CSPACE_BENCH_OMPL
      {"plan2d-exact", &cspace::bench::RunPlan2dExact},
      {"se2", &cspace::bench::RunSe2},
#endif
  };
  int status = 0;
  bool found = false;
  for (const Entry& e : entries) {
    if (std::strcmp(which, "all") == 0 || std::strcmp(which, e.name) == 0) {
      found = true;
      status |= e.run();
    }
  }
  if (!found) {
    std::fprintf(stderr, "usage: cspace-bench [all");
    for (const Entry& e : entries) std::fprintf(stderr, "|%s", e.name);
    std::fprintf(stderr, "]\n");
    return 2;
  }
  return status;
}
