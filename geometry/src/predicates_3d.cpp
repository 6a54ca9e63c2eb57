#include "cspace/geometry/predicates_3d.h"

#include <CGAL/Mpzf.h>

#include "expansion.h"

namespace cspace::geometry::detail {

// First as an expansion when the nine differences are doubles in range
// (lattice points, and neighbouring vertices, mostly are): the 2 x 2 minors
// exact through fma, scaled by the first row and summed (expansion.h);
// otherwise CGAL::Mpzf, exact for every double.
int DetOfDifferencesExact(const Point3& a0, const Point3& a1, const Point3& b0, const Point3& b1,
                          const Point3& c0, const Point3& c1) {
  const double d[9] = {a1.x - a0.x, a1.y - a0.y, a1.z - a0.z, b1.x - b0.x, b1.y - b0.y,
                       b1.z - b0.z, c1.x - c0.x, c1.y - c0.y, c1.z - c0.z};
  const double from[9] = {a0.x, a0.y, a0.z, b0.x, b0.y, b0.z, c0.x, c0.y, c0.z};
  const double to[9] = {a1.x, a1.y, a1.z, b1.x, b1.y, b1.z, c1.x, c1.y, c1.z};
  bool exact = true;
  for (int i = 0; i < 9 && exact; ++i)
    exact = ExactDifference(to[i], from[i]) && ExactRange(d[i], 3);
  if (exact) {
    const double ax = d[0], ay = d[1], az = d[2], bx = d[3], by = d[4], bz = d[5], cx = d[6],
                 cy = d[7], cz = d[8];
    double m[4], t1[8], t2[8], t3[8], s12[16], s[24], scratch[24];
    const int n1 = Scale(m, TwoByTwo(by, cz, bz, cy, m), ax, t1);
    const int n2 = Scale(m, TwoByTwo(bz, cx, bx, cz, m), ay, t2);
    const int n3 = Scale(m, TwoByTwo(bx, cy, by, cx, m), az, t3);
    const int n12 = Sum(t1, n1, t2, n2, s12, scratch);
    return Sign(s, Sum(s12, n12, t3, n3, s, scratch));
  }
  using E = CGAL::Mpzf;
  const E ax = E(a1.x) - a0.x, ay = E(a1.y) - a0.y, az = E(a1.z) - a0.z;
  const E bx = E(b1.x) - b0.x, by = E(b1.y) - b0.y, bz = E(b1.z) - b0.z;
  const E cx = E(c1.x) - c0.x, cy = E(c1.y) - c0.y, cz = E(c1.z) - c0.z;
  return CGAL::sign(ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx));
}

}  // namespace cspace::geometry::detail
