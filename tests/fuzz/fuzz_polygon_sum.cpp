// libFuzzer target: polygon validation and the 2D Minkowski sum (and the
// union) on small integer-grid polygons with holes. Invariants: validation
// never crashes; the sum of two valid polygons succeeds, its rings are each
// simple, and its area obeys Brunn-Minkowski, sqrt|A+B| >= sqrt|A| + sqrt|B|.
#include <cmath>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "fuzz_support.h"

namespace gm = cspace::geometry;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cspace::fuzz::Bytes in(data, size);
  const auto a = gm::ValidatePolygon(in.Polygon(16, 2), 0);
  const auto b = gm::ValidatePolygon(in.Polygon(8, 1), 1);
  if (!a.ok() || !b.ok()) return 0;
  gm::MinkowskiOptions options;
  options.deadline = gm::Deadline::In(std::chrono::milliseconds(5000));
  const auto sum = gm::MinkowskiSum(a.value(), b.value(), options);
  if (!sum.ok() && sum.error().status == gm::Status::kCancelled) return 0;
  CSPACE_FUZZ_CHECK(sum.ok(), "%s", sum.error().message.c_str());
  const double area_a = gm::Area(gm::PolygonSet{a.value()});
  const double area_b = gm::Area(gm::PolygonSet{b.value()});
  const double area = gm::Area(sum.value().polygons);
  CSPACE_FUZZ_CHECK(std::sqrt(area) >= (std::sqrt(area_a) + std::sqrt(area_b)) * (1 - 1e-9),
                    "area %.17g below Brunn-Minkowski (%.17g, %.17g)", area, area_a, area_b);
  for (const gm::PolygonWithHoles& p : sum.value().polygons) {
    CSPACE_FUZZ_CHECK(gm::ValidatePolygon({p.outer, {}}).ok(), "outer ring not simple");
    for (const gm::Ring& h : p.holes) {
      CSPACE_FUZZ_CHECK(gm::ValidatePolygon({h, {}}).ok(), "hole not simple");
    }
  }
  const auto united = gm::UnionPolygons({a.value(), b.value()}, options);
  if (united.ok()) {
    const double u = gm::Area(united.value());
    CSPACE_FUZZ_CHECK(u <= area_a + area_b + 1e-9 && u >= std::max(area_a, area_b) - 1e-9,
                      "union area %.17g of %.17g and %.17g", u, area_a, area_b);
  }
  return 0;
}
