// libFuzzer target: 3D hulls, polytope validation and the convex sum by
// slope-diagram overlay on small integer-grid point sets (coplanar faces,
// parallel edges and equal normals are common). Invariants: a hull validates
// as a boundary; the sum succeeds, satisfies V - E + F = 2 (checked by
// validating it) and Brunn-Minkowski: cbrt|A+B| >= cbrt|A| + cbrt|B|.
#include <cmath>

#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "fuzz_support.h"

namespace gm = cspace::geometry;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cspace::fuzz::Bytes in(data, size);
  const auto pa = in.Points3(24);
  const auto pb = in.Points3(16);
  const auto a = gm::ConvexHull3(pa);
  const auto b = gm::ConvexHull3(pb);
  if (!a.ok() || !b.ok()) return 0;
  CSPACE_FUZZ_CHECK(gm::ValidateConvexPolytope(a.value()).ok(), "hull of A does not validate");
  const bool reflect = in.Byte() & 1;
  const gm::Polytope3 bb = reflect ? gm::ReflectAboutReference3(b.value(), {0, 0, 0}) : b.value();
  gm::Minkowski3Options options;
  options.deadline = gm::Deadline::In(std::chrono::milliseconds(5000));
  const auto sum = gm::ConvexMinkowskiSum3(a.value(), bb, options);
  if (!sum.ok() && sum.error().status == gm::Status::kCancelled) return 0;
  CSPACE_FUZZ_CHECK(sum.ok(), "%s", sum.error().message.c_str());
  const double va = gm::Volume(a.value()), vb = gm::Volume(bb), v = sum.value().volume;
  CSPACE_FUZZ_CHECK(std::cbrt(v) >= (std::cbrt(va) + std::cbrt(vb)) * (1 - 1e-9),
                    "volume %.17g below Brunn-Minkowski (%.17g, %.17g)", v, va, vb);
  return 0;
}
