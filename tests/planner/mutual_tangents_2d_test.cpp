// MutualTangentCodes (planner/src) against the tangent test written here on
// the exact Orientation: a decided code is always the exact answer, on
// random corners, lattice corners with collinear vertices, an ulp off them,
// and magnitudes from 2^-600 to 2^600; what the filter cannot decide is
// left undecided, which is rare on general corners within 2^+-400.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cspace/geometry/predicates_2d.h"
#include "mutual_tangents_2d.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

struct TestCorner {
  Point2 at, prev, next;
  bool usable;
};

bool ExactTangent(const TestCorner& c, const Point2& p) {
  return geometry::Orientation(p, c.at, c.prev) * geometry::Orientation(p, c.at, c.next) >= 0;
}

// The codes of every corner against each, checked; returns how many were
// left undecided.
std::size_t CheckAll(const std::vector<TestCorner>& corners, const std::string& what) {
  std::vector<double> x, y, ux, uy, vx, vy;
  std::vector<std::uint8_t> usable;
  for (const TestCorner& c : corners) {
    x.push_back(c.at.x);
    y.push_back(c.at.y);
    ux.push_back(c.prev.x - c.at.x);
    uy.push_back(c.prev.y - c.at.y);
    vx.push_back(c.next.x - c.at.x);
    vy.push_back(c.next.y - c.at.y);
    usable.push_back(c.usable ? 1 : 0);
  }
  const internal::CornerColumns columns{x.data(),  y.data(),  ux.data(),     uy.data(),
                                        vx.data(), vy.data(), usable.data(), corners.size()};
  std::vector<std::uint8_t> code(corners.size()), narrower(corners.size());
  std::size_t undecided = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    internal::MutualTangentCodes(columns, i, code.data());
    // Every narrower width the machine has gives the same codes.
    for (const internal::Lanes lanes : {internal::Lanes::kOne, internal::Lanes::kTwo}) {
      if (lanes >= internal::WidestLanes()) continue;
      internal::MutualTangentCodes(columns, i, narrower.data(), lanes);
      EXPECT_EQ(narrower, code) << what << ": corner " << i << " at " << int(lanes);
    }
    for (std::size_t j = 0; j < corners.size(); ++j) {
      if (code[j] == internal::kUndecided) {
        ++undecided;
        continue;
      }
      const bool exact = corners[j].usable && ExactTangent(corners[i], corners[j].at) &&
                         ExactTangent(corners[j], corners[i].at);
      EXPECT_EQ(code[j] == internal::kMutual, exact) << what << ": corner " << i << " with " << j;
      EXPECT_LE(code[j], internal::kUndecided);
    }
    EXPECT_EQ(code[i], internal::kUndecided) << what << ": a corner with itself";
  }
  return undecided;
}

TEST(MutualTangentCodes, DecidedCodesAreTheExactAnswer) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double scale : {0x1p-600, 0x1p-400, 1e-9, 1.0, 1e9, 0x1p+400, 0x1p+600}) {
    std::vector<TestCorner> corners;
    for (int k = 0; k < 301; ++k) {  // odd: the vector loop's tail runs too
      const Point2 at{scale * u(rng), scale * u(rng)};
      corners.push_back({at,
                         {at.x + 0.1 * scale * u(rng), at.y + 0.1 * scale * u(rng)},
                         {at.x + 0.1 * scale * u(rng), at.y + 0.1 * scale * u(rng)},
                         rng() % 8 != 0});
    }
    const std::size_t undecided = CheckAll(corners, "random at scale " + std::to_string(scale));
    if (std::fabs(std::log2(scale)) <= 400) {
      // Itself for each corner, and at most a handful of near-degenerate pairs.
      EXPECT_LE(undecided, corners.size() + 20) << scale;
    } else {
      // Products past 2^-900 or 2^1000, where the filter's bound is not
      // claimed: all go to the exact test.
      EXPECT_EQ(undecided, corners.size() * corners.size()) << scale;
    }
  }
}

TEST(MutualTangentCodes, CollinearAndAnUlpOffAreDecidedExactlyOrLeftUndecided) {
  // Corners on a small lattice: many vertices lie exactly on other corners'
  // edge lines (orientation zero), and copies moved by one ulp lie just off.
  std::vector<TestCorner> corners;
  std::mt19937_64 rng(23);
  for (int k = 0; k < 200; ++k) {
    auto lattice = [&] { return Point2{double(rng() % 7) - 3, double(rng() % 7) - 3}; };
    TestCorner c{lattice(), lattice(), lattice(), true};
    if (c.prev == c.at || c.next == c.at) continue;
    corners.push_back(c);
    TestCorner off = c;
    off.at.x = std::nextafter(off.at.x, 10.0);
    corners.push_back(off);
  }
  const std::size_t undecided = CheckAll(corners, "lattice");
  EXPECT_GT(undecided, corners.size()) << "the lattice has exact zeros the filter must not decide";
}

TEST(MutualTangentCodes, VerticesRoundedOntoAnotherCornersEdgeLineAreDecidedExactly) {
  // Each second corner's vertex is the first's vertex plus a rounded
  // multiple of one of its edges, moved by a few ulps: its orientation to
  // that edge is tiny and its rounded determinant often has the wrong sign,
  // which the filter's bound must catch.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<TestCorner> corners;
  for (int k = 0; k < 400; ++k) {
    const Point2 at{u(rng), u(rng)};
    const TestCorner c{at, {at.x + u(rng), at.y + u(rng)}, {at.x + u(rng), at.y + u(rng)}, true};
    const Point2& along = rng() % 2 ? c.prev : c.next;
    const double t = 3 * u(rng);
    Point2 p{at.x + t * (along.x - at.x), at.y + t * (along.y - at.y)};
    for (int ulps = static_cast<int>(rng() % 5); ulps > 0; --ulps) {
      p.y = std::nextafter(p.y, rng() % 2 ? 2.0 : -2.0);
    }
    corners.push_back(c);
    corners.push_back({p, {p.x + u(rng), p.y + u(rng)}, {p.x + u(rng), p.y + u(rng)}, true});
  }
  CheckAll(corners, "rounded onto edge lines");
}

}  // namespace
}  // namespace cspace::planner
