// The geometry internals through their own headers (geometry/src): the exact
// segment arrangement, winding-number trimming, the sphere predicates and the
// slope-diagram overlay. Each answer is small enough to count by hand, but
// for the interior pruning's, which is checked against no pruning.
#include <CGAL/Gmpq.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "convex_mesh.h"
#include "convolution_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "cspace/geometry/validate_2d.h"
#include "interior_prune_2d.h"
#include "random_polygons.h"
#include "random_polytopes.h"
#include "segment_arrangement_2d.h"
#include "slope_diagram_overlay.h"
#include "sphere_predicates.h"
#include "sum_point_2d.h"
#include "winding_trim.h"

namespace cspace::geometry {
namespace {

using internal::Arrangement;
using internal::ArrangementOptions;
using internal::OrientedSegment;

OrientedSegment Seg(Point2 a, Point2 b) { return {internal::FromPoint(a), internal::FromPoint(b)}; }

// The oriented boundary of the axis box, counter-clockwise.
std::vector<OrientedSegment> Square(double x0, double y0, double x1, double y1) {
  return {Seg({x0, y0}, {x1, y0}), Seg({x1, y0}, {x1, y1}), Seg({x1, y1}, {x0, y1}),
          Seg({x0, y1}, {x0, y0})};
}

Arrangement Build(const std::vector<OrientedSegment>& segs) {
  auto arr = internal::BuildArrangement(segs, ArrangementOptions{});
  EXPECT_TRUE(arr.ok());
  return arr.ok() ? std::move(arr).value() : Arrangement{};
}

TEST(SegmentArrangement, CrossingSplitsBothSegments) {
  const Arrangement arr = Build({Seg({0, 0}, {2, 2}), Seg({0, 2}, {2, 0})});
  EXPECT_EQ(arr.vertices.size(), 5u);
  EXPECT_EQ(arr.edges.size(), 4u);
  EXPECT_EQ(arr.crossings, 1u);
  // The crossing is not an input endpoint; it is the exact (1, 1).
  const auto it = std::find(arr.vertices.begin(), arr.vertices.end(), Point2{1, 1});
  ASSERT_NE(it, arr.vertices.end());
  EXPECT_FALSE(arr.exact[it - arr.vertices.begin()]);
}

TEST(SegmentArrangement, OverlapsMergeIntoWeightedEdges) {
  // Same direction over [1, 2]: weight 2 there; opposite direction: 0.
  const Arrangement same = Build({Seg({0, 0}, {2, 0}), Seg({1, 0}, {3, 0})});
  ASSERT_EQ(same.edges.size(), 3u);
  std::vector<int> weights;
  for (const auto& e : same.edges) weights.push_back(std::abs(e.weight()));
  std::sort(weights.begin(), weights.end());
  EXPECT_EQ(weights, (std::vector<int>{1, 1, 2}));

  const Arrangement opposite = Build({Seg({0, 0}, {2, 0}), Seg({2, 0}, {0, 0})});
  ASSERT_EQ(opposite.edges.size(), 1u);
  EXPECT_EQ(opposite.edges[0].forward, 1);
  EXPECT_EQ(opposite.edges[0].backward, 1);
  EXPECT_EQ(opposite.edges[0].weight(), 0);
}

TEST(SegmentArrangement, EndpointOnInteriorSplitsWithoutACrossingVertex) {
  const Arrangement arr = Build({Seg({0, 0}, {4, 0}), Seg({2, 0}, {2, 3})});
  EXPECT_EQ(arr.vertices.size(), 4u);
  EXPECT_EQ(arr.edges.size(), 3u);
  for (char exact : arr.exact) EXPECT_TRUE(exact);  // (2, 0) is an input endpoint
}

TEST(SegmentArrangement, CrossingBudgetIsItsOwnError) {
  std::vector<OrientedSegment> grid;
  for (int i = 0; i < 10; ++i) {
    grid.push_back(Seg({double(i), -1}, {double(i), 10}));
    grid.push_back(Seg({-1, double(i)}, {10, double(i)}));
  }
  ArrangementOptions options;
  options.max_crossings = 50;  // there are 100
  const auto refused = internal::BuildArrangement(grid, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().status, Status::kLimitExceeded);
  EXPECT_EQ(refused.error().limit, Limit::kCrossings);
}

// A memory grant waits for the sooner of its own wait and the computation's
// deadline; either one's cancellation flag stops it.
TEST(Deadline, SoonerIsTheEarlierAndKeepsACancelFlag) {
  using std::chrono::milliseconds;
  const Deadline never, past = Deadline::In(milliseconds(-1)),
                        later = Deadline::In(milliseconds(60000));
  EXPECT_FALSE(never.Sooner(never).Expired());
  EXPECT_TRUE(never.Sooner(past).Expired());
  EXPECT_TRUE(past.Sooner(never).Expired());
  EXPECT_TRUE(later.Sooner(past).Expired());
  EXPECT_TRUE(past.Sooner(later).Expired());
  EXPECT_FALSE(later.Sooner(never).Expired());
  std::atomic<bool> cancel{false};
  const Deadline flagged = never.WithCancel(&cancel);
  const Deadline a = later.Sooner(flagged), b = flagged.Sooner(later);
  EXPECT_FALSE(a.Expired());
  EXPECT_FALSE(b.Expired());
  cancel = true;
  EXPECT_TRUE(a.Expired());
  EXPECT_TRUE(b.Expired());
}

// A grant that records what it is asked for and refuses past `cap` bytes.
struct CappedGrant final : MemoryGrant {
  std::size_t cap = SIZE_MAX, taken = 0, asks = 0;
  bool Take(std::size_t bytes, const Deadline&) override {
    ++asks;
    if (bytes > cap - taken) return false;
    taken += bytes;
    return true;
  }
};

// 300 x 300 lines and 6000 short segments apart from them: 6600 segments
// (over a MiB) and 90 000 crossings, so the segments' bytes are asked for
// first and the crossings' in one chunk of 2^16.
TEST(SegmentArrangement, AsksForItsWorkingMemoryAndARefusalIsItsOwnError) {
  std::vector<OrientedSegment> grid;
  for (int i = 0; i < 300; ++i) {
    grid.push_back(Seg({double(i), -1}, {double(i), 300}));
    grid.push_back(Seg({-1, double(i)}, {300, double(i)}));
  }
  for (int i = 0; i < 6000; ++i) grid.push_back(Seg({400.0 + i, 0}, {400.5 + i, 1}));
  CappedGrant all;
  ArrangementOptions options;
  options.memory = &all;
  const auto arr = internal::BuildArrangement(grid, options);
  ASSERT_TRUE(arr.ok());
  EXPECT_EQ(arr.value().crossings, 90000u);
  EXPECT_EQ(all.asks, 2u);
  // At least the coordinates and exact values the vertices hold.
  EXPECT_GE(all.taken, arr.value().vertices.size() * (sizeof(Point2) + sizeof(internal::SumPoint)));
  CappedGrant segments_only;
  segments_only.cap = all.taken - 1;
  options.memory = &segments_only;
  const auto refused = internal::BuildArrangement(grid, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().status, Status::kLimitExceeded);
  EXPECT_EQ(refused.error().limit, Limit::kWorkingMemory);
  EXPECT_EQ(segments_only.asks, 2u);
}

TEST(WindingTrim, OverlappingSquaresByWinding) {
  std::vector<OrientedSegment> segs = Square(0, 0, 2, 2);
  const auto second = Square(1, 1, 3, 3);
  segs.insert(segs.end(), second.begin(), second.end());
  const Arrangement arr = Build(segs);
  internal::TrimStats stats;
  const auto union_region = internal::TrimByWinding(arr, segs, 1, {}, &stats);
  ASSERT_TRUE(union_region.ok());
  ASSERT_EQ(union_region.value().size(), 1u);
  EXPECT_DOUBLE_EQ(Area(union_region.value()), 7.0);
  EXPECT_EQ(union_region.value().at(0).outer.size(),
            8u);                    // an L-shaped octagon, no collinear vertices
  EXPECT_EQ(stats.components, 1u);  // the two boundaries cross: one component
  const auto both = internal::TrimByWinding(arr, segs, 2, {}, nullptr);
  ASSERT_TRUE(both.ok());
  ASSERT_EQ(both.value().size(), 1u);
  EXPECT_DOUBLE_EQ(Area(both.value()), 1.0);
}

TEST(WindingTrim, AClockwiseInnerSquareIsAHole) {
  std::vector<OrientedSegment> segs = Square(0, 0, 4, 4);
  for (const OrientedSegment& s : Square(1, 1, 3, 3)) segs.push_back({s.to, s.from});
  const auto region = internal::TrimByWinding(Build(segs), segs, 1, {}, nullptr);
  ASSERT_TRUE(region.ok());
  ASSERT_EQ(region.value().size(), 1u);
  ASSERT_EQ(region.value().at(0).holes.size(), 1u);
  EXPECT_DOUBLE_EQ(Area(region.value()), 12.0);
}

TEST(WindingTrim, WindingLeftOfCountsExactly) {
  const auto segs = Square(0, 0, 2, 2);
  EXPECT_EQ(internal::WindingLeftOf(internal::FromPoint({1, 1}), segs), 1);
  EXPECT_EQ(internal::WindingLeftOf(internal::FromPoint({3, 1}), segs), 0);
  // Just left of the right edge is inside; just left of the left edge is out.
  EXPECT_EQ(internal::WindingLeftOf(internal::FromPoint({2, 1}), segs), 1);
  EXPECT_EQ(internal::WindingLeftOf(internal::FromPoint({0, 1}), segs), 0);
}

// A normal direction from three points kept alive by the caller.
struct Dir {
  std::array<Point3, 3> p;
  detail::SphereDir d;
  explicit Dir(std::array<Point3, 3> pts) : p(pts), d(detail::MakeSphereDir(p.data())) {}
};

// The direction n as the normal of a right triangle at the origin.
std::array<Point3, 3> Along(Point3 n) {
  // (e1 x e2) = n for e1, e2 spanning the plane orthogonal to n, scaled.
  const Point3 a = std::fabs(n.x) < 0.9 ? Point3{1, 0, 0} : Point3{0, 1, 0};
  const Point3 e1{n.y * a.z - n.z * a.y, n.z * a.x - n.x * a.z, n.x * a.y - n.y * a.x};
  const Point3 e2{n.y * e1.z - n.z * e1.y, n.z * e1.x - n.x * e1.z, n.x * e1.y - n.y * e1.x};
  return {Point3{0, 0, 0}, e2, Point3{-e1.x, -e1.y, -e1.z}};
}

// The interior pruning on 1 to 7 bands of grid rows: the sum traced from the
// pruned reduced convolution is the one traced from all of it, vertex for
// vertex. The saw-toothed strip's teeth cross every seam between bands.
TEST(InteriorPrune, BandsChangeNoVertexOfTheSum) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PolygonWithHoles saw;
  for (int i = 0; i <= 120; ++i)
    saw.outer.push_back({0.02 * i, i % 2 ? 3.0 - u(rng) : 0.5 + u(rng)});
  saw.outer.push_back({2.4, 0.0});
  saw.outer.push_back({0.0, 0.0});
  std::reverse(saw.outer.begin(), saw.outer.end());  // counter-clockwise
  const struct {
    PolygonWithHoles a, b;
  } pairs[] = {{testing::RandomStar(rng, 200, 1.0, 0.5, {0, 0}),
                testing::RandomStar(rng, 50, 0.3, 0.4, {0, 0})},
               {saw, testing::RandomStar(rng, 40, 0.5, 0.3, {0, 0})}};
  for (const auto& pair : pairs) {
    auto a = ValidatePolygon(pair.a), b = ValidatePolygon(pair.b);
    ASSERT_TRUE(a.ok() && b.ok());
    const Ring &ra = a.value().outer, &rb = b.value().outer;
    std::vector<OrientedSegment> reduced;
    size_t count = 0;
    ASSERT_TRUE(internal::AppendReducedConvolution(ra, rb, SIZE_MAX, {}, count, &reduced));
    internal::FullConvolution full;
    full.AddRings(ra, rb);
    ASSERT_GE(reduced.size(), 1024u);  // below, nothing is pruned
    MinkowskiStats stats;
    auto all = internal::TrimSegments(reduced, &full, {}, &stats);
    ASSERT_TRUE(all.ok());
    const std::vector<Ring> expected = testing::CanonicalRings(all.value());
    for (const int bands : {1, 2, 3, 7}) {
      SCOPED_TRACE(bands);
      std::vector<OrientedSegment> pruned = reduced;
      const size_t removed =
          internal::PruneInteriorSegments({&ra}, {&rb}, SIZE_MAX, {}, pruned, bands);
      EXPECT_GT(removed, reduced.size() / 4);
      auto sum = internal::TrimSegments(pruned, &full, {}, &stats);
      ASSERT_TRUE(sum.ok());
      EXPECT_EQ(testing::CanonicalRings(sum.value()), expected);
    }
  }
}

// The sum-point cross and dot signs (filter, then expansions, then Mpzf out
// of their range) against Mpzf alone: sums of random doubles, translates of
// one edge (exactly parallel, as convolution segments are), edges an ulp
// off those, and scales from 2^-420 (past the expansions' range) to 2^300.
TEST(SumPointSigns, CrossAndDotAgreeWithMpzf) {
  using internal::SumPoint;
  auto mpzf_signs = [](const SumPoint& a, const SumPoint& b, const SumPoint& c, const SumPoint& d) {
    const CGAL::Mpzf ux = internal::ExactX(b) - internal::ExactX(a);
    const CGAL::Mpzf uy = internal::ExactY(b) - internal::ExactY(a);
    const CGAL::Mpzf vx = internal::ExactX(d) - internal::ExactX(c);
    const CGAL::Mpzf vy = internal::ExactY(d) - internal::ExactY(c);
    return std::pair<int, int>{CGAL::sign(ux * vy - uy * vx), CGAL::sign(ux * vx + uy * vy)};
  };
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int zero_cross = 0, zero_dot = 0;
  for (int i = 0; i < 40000; ++i) {
    const int scale = i % 8 == 7 ? -420 : static_cast<int>(rng() % 600) - 300;
    auto pt = [&] { return Point2{std::ldexp(u(rng), scale), std::ldexp(u(rng), scale)}; };
    const Point2 e0 = pt(), e1 = pt(), v1 = pt(), v2 = pt();
    Point2 f1 = e1;
    if (i % 3 == 1) f1.x = std::nextafter(f1.x, INFINITY);
    SumPoint c = internal::Sum(e0, v2), d = internal::Sum(f1, v2);
    if (i % 3 == 2) {  // perpendicular: (x, y) -> (-y, x), exactly
      c = internal::Sum({-e0.y, e0.x}, v2);
      d = internal::Sum({-e1.y, e1.x}, v2);
    }
    const SumPoint a = internal::Sum(e0, v1), b = internal::Sum(e1, v1);
    const auto [cross, dot] = mpzf_signs(a, b, c, d);
    ASSERT_EQ(internal::CrossSign(a, b, c, d), cross) << i;
    ASSERT_EQ(internal::DotSign(a, b, c, d), dot) << i;
    zero_cross += cross == 0;
    zero_dot += dot == 0;
  }
  EXPECT_GT(zero_cross, 10000);  // the exact translates
  EXPECT_GT(zero_dot, 10000);    // the exact perpendiculars
  // Sums of lattice points (multiples of 0.1 and 0.3, with tails), some an
  // ulp off: axis-parallel segments, equal rounded parts with different
  // tails, differences that vanish or share signs, where the signs of the
  // products decide without the expansions, and where they cancel.
  std::uniform_int_distribution<int> k(-1, 1);
  auto lattice = [&] {
    Point2 p{0.1 * k(rng), 0.3 * k(rng)};
    if (rng() % 4 == 0) p.x = std::nextafter(p.x, rng() % 2 ? INFINITY : -INFINITY);
    return p;
  };
  int zero_lattice = 0;
  for (int i = 0; i < 40000; ++i) {
    const SumPoint a = internal::Sum(lattice(), lattice()), b = internal::Sum(lattice(), lattice());
    const SumPoint c = internal::Sum(lattice(), lattice()), d = internal::Sum(lattice(), lattice());
    const auto [cross, dot] = mpzf_signs(a, b, c, d);
    ASSERT_EQ(internal::CrossSign(a, b, c, d), cross) << i;
    ASSERT_EQ(internal::DotSign(a, b, c, d), dot) << i;
    zero_lattice += cross == 0;
  }
  EXPECT_GT(zero_lattice, 1000) << zero_lattice;
}

// The nearest double to a quotient of Mpzf, checked in exact rationals: no
// neighbour of the answer is nearer, and at a tie the answer is the even
// one. Random quotients at many scales, both signs, and exact ties.
TEST(NearestQuotient, IsTheNearestDoubleTiesToEven) {
  auto is_nearest = [](const CGAL::Mpzf& num, const CGAL::Mpzf& den, double d) {
    const CGAL::Gmpq q = CGAL::Gmpq(num) / CGAL::Gmpq(den);
    auto distance = [&](double v) {
      const CGAL::Gmpq e = q - CGAL::Gmpq(v);
      return e < 0 ? -e : e;
    };
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    for (const double n : {std::nextafter(d, INFINITY), std::nextafter(d, -INFINITY)}) {
      if (distance(n) < distance(d)) return false;
      if (distance(n) == distance(d) && (bits & 1) != 0) return false;
    }
    return std::isfinite(d);
  };
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-300, 300);
  for (int i = 0; i < 20000; ++i) {
    // Sums and products of doubles: values with more bits than a double.
    const CGAL::Mpzf num =
        CGAL::Mpzf(std::ldexp(u(rng), e(rng))) * u(rng) + std::ldexp(u(rng), -60);
    const CGAL::Mpzf den = CGAL::Mpzf(u(rng)) * std::ldexp(u(rng), e(rng) / 4) + 1e-30;
    if (CGAL::sign(den) == 0) continue;
    ASSERT_TRUE(is_nearest(num, den, internal::NearestQuotient(num, den))) << i;
  }
  // 1 + 2^-53 lies halfway between 1 and 1 + 2^-52: 1 is even. 1 + 3 2^-53
  // lies halfway between 1 + 2^-52 and 1 + 2^-51: the latter is even.
  const CGAL::Mpzf half_ulp = CGAL::Mpzf(std::ldexp(1.0, -53));
  EXPECT_EQ(internal::NearestQuotient(CGAL::Mpzf(1.0) + half_ulp, CGAL::Mpzf(1.0)), 1.0);
  EXPECT_EQ(internal::NearestQuotient(CGAL::Mpzf(1.0) + half_ulp * 3.0, CGAL::Mpzf(1.0)),
            1.0 + std::ldexp(1.0, -51));
  EXPECT_EQ(internal::NearestQuotient(-(CGAL::Mpzf(3.0) + half_ulp * 9.0), CGAL::Mpzf(3.0)),
            -(1.0 + std::ldexp(1.0, -51)));
  EXPECT_EQ(internal::NearestQuotient(CGAL::Mpzf(1.0), CGAL::Mpzf(3.0)), 1.0 / 3.0);
}

TEST(SpherePredicates, OrientOfTheAxes) {
  const Dir x(Along({1, 0, 0})), y(Along({0, 1, 0})), z(Along({0, 0, 1}));
  detail::PredicateCounter counter;
  EXPECT_EQ(detail::Orient(x.d, y.d, z.d, counter), 1);
  EXPECT_EQ(detail::Orient(y.d, x.d, z.d, counter), -1);
  const Dir xy(Along({1, 1, 0}));
  EXPECT_EQ(detail::Orient(x.d, y.d, xy.d, counter), 0);  // on the great circle through x, y
  EXPECT_TRUE(detail::SameDirection(x.d, Dir(Along({3, 0, 0})).d, counter));
  EXPECT_FALSE(detail::SameDirection(x.d, Dir(Along({-1, 0, 0})).d, counter));
  EXPECT_EQ(detail::SideAlong(z.d, x.d, xy.d, counter), 1);
  EXPECT_EQ(detail::SideAlong(z.d, x.d, Dir(Along({-1, 0, 0})).d, counter), -1);
}

TEST(SpherePredicates, NearlyCoplanarNormalsFallBackToExact) {
  // c = x + y + (tiny z): the filter cannot certify the sign, the exact
  // evaluation finds it positive; with tiny = 0 it is exactly 0.
  const Dir x(Along({1, 0, 0})), y(Along({0, 1, 0}));
  const Dir tilted(Along({1, 1, 1e-300}));
  const Dir flat(Along({1, 1, 0}));
  detail::PredicateCounter counter;
  EXPECT_EQ(detail::Orient(x.d, y.d, tilted.d, counter), 1);
  EXPECT_GT(counter.exact, 0u);
  EXPECT_EQ(detail::Orient(x.d, y.d, flat.d, counter), 0);
}

TEST(SlopeDiagramOverlay, CubeAndCubeShareEveryNode) {
  const Polytope3 cube = ConvexHull3(testing::BoxPoints({0, 0, 0}, {1, 1, 1})).value();
  const detail::ConvexMesh a = detail::BuildConvexMesh(cube), b = detail::BuildConvexMesh(cube);
  const auto overlay = detail::OverlaySlopeDiagrams(a, b, {});
  ASSERT_TRUE(overlay.ok());
  // Parallel faces coincide: the overlay is the cube's own diagram, 12 edges.
  EXPECT_EQ(overlay.value().stats.coincident_nodes, 6u);
  EXPECT_EQ(overlay.value().he.size(), 2u * 12u);
  EXPECT_EQ(overlay.value().stats.crossings, 0u);
}

TEST(SlopeDiagramOverlay, TurnedCubeCrossesTheCubesArcs) {
  // A cube turned about z and then about x: no normal of one is parallel to
  // a normal of the other, so arcs meet in proper crossings (each splits two
  // arcs) or at a node of one on an arc of the other (which splits that arc).
  // The overlay is the dual of the sum: its vertices are the sum's faces, its
  // faces the sum's vertices, V - E + F = 2.
  // Rotations by Pythagorean triples (3, 4, 5) about z and (5, 12, 13) about
  // x, scaled to integers: the turned cube's faces are exactly planar.
  std::vector<Point3> turned;
  for (Point3 p : testing::BoxPoints({-1, -1, -1}, {1, 1, 1})) {
    const Point3 q{3 * p.x - 4 * p.y, 4 * p.x + 3 * p.y, 5 * p.z};
    turned.push_back({13 * q.x, 12 * q.y - 5 * q.z, 5 * q.y + 12 * q.z});
  }
  const Polytope3 cube = ConvexHull3(testing::BoxPoints({-1, -1, -1}, {1, 1, 1})).value();
  const Polytope3 rotated = ConvexHull3(turned).value();
  const detail::ConvexMesh a = detail::BuildConvexMesh(cube), b = detail::BuildConvexMesh(rotated);
  const auto overlay = detail::OverlaySlopeDiagrams(a, b, {});
  ASSERT_TRUE(overlay.ok());
  const auto& o = overlay.value();
  EXPECT_EQ(o.stats.coincident_nodes, 0u);
  EXPECT_GT(o.stats.crossings, 0u);
  std::vector<int> origins;
  for (const auto& h : o.he) origins.push_back(h.origin);
  std::sort(origins.begin(), origins.end());
  const long v = std::unique(origins.begin(), origins.end()) - origins.begin();
  const long e = static_cast<long>(o.he.size() / 2);
  EXPECT_EQ(v, 6 + 6 + static_cast<long>(o.stats.crossings));
  EXPECT_EQ(e, 12 + 12 + 2 * static_cast<long>(o.stats.crossings) +
                   static_cast<long>(o.stats.nodes_on_arcs));
  const auto sum = ConvexMinkowskiSum3(cube, rotated);
  ASSERT_TRUE(sum.ok());
  EXPECT_EQ(static_cast<long>(sum.value().polytope.faces.size()), v);
  EXPECT_EQ(v - e + static_cast<long>(sum.value().polytope.vertices.size()), 2);

  Minkowski3Options tight;
  tight.max_overlay_edges = static_cast<std::size_t>(e) - 1;
  const auto refused = detail::OverlaySlopeDiagrams(a, b, tight);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().limit, Limit::kOverlayEdges3d);
}

}  // namespace
}  // namespace cspace::geometry
