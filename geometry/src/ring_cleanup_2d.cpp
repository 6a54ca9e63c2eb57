#include "cspace/geometry/ring_cleanup_2d.h"

#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry {

Ring RemoveDegeneracies(const Ring& ring) {
  // One pass with a stack pops every vertex that is repeated or in line with
  // its neighbours; the wrap-around is then settled by popping at both ends.
  Ring out;
  out.reserve(ring.size());
  auto degenerate = [](const Point2& a, const Point2& b, const Point2& c) {
    return a == b || b == c || Orientation(a, b, c) == 0;
  };
  for (const Point2& p : ring) {
    while (!out.empty() && out.back() == p) out.pop_back();
    while (out.size() >= 2 && degenerate(out[out.size() - 2], out.back(), p)) out.pop_back();
    out.push_back(p);
  }
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    const size_t n = out.size();
    if (degenerate(out[n - 2], out[n - 1], out[0])) {
      out.pop_back();
      changed = true;
    } else if (degenerate(out[n - 1], out[0], out[1])) {
      out.erase(out.begin());
      changed = true;
    }
  }
  if (out.size() < 3) out.clear();
  return out;
}

}  // namespace cspace::geometry
