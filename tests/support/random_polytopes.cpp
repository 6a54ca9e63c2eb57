#include "random_polytopes.h"

#include <array>
#include <cmath>
#include <numbers>

namespace cspace::testing {
namespace {

using geometry::Point3;
using Matrix = std::array<std::array<double, 3>, 3>;

// A uniformly random rotation from a random unit quaternion.
Matrix RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n, x /= n, y /= n, z /= n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

Point3 Apply(const Matrix& m, const Point3& p) {
  return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z,
          m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z,
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z};
}

}  // namespace

std::vector<Point3> EllipsoidPoints(std::mt19937_64& rng, int n, double rx, double ry, double rz,
                                    Point3 center) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Matrix m = RandomRotation(rng);
  std::vector<Point3> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double x = g(rng), y = g(rng), z = g(rng);
    const double len = std::sqrt(x * x + y * y + z * z);
    const Point3 p = Apply(m, {rx * x / len, ry * y / len, rz * z / len});
    points.push_back({p.x + center.x, p.y + center.y, p.z + center.z});
  }
  return points;
}

std::vector<Point3> BoxPoints(Point3 lo, Point3 hi) {
  std::vector<Point3> points;
  for (int i = 0; i < 8; ++i) {
    points.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  }
  return points;
}

std::vector<Point3> PrismPoints(int n, double r, double h, double phase) {
  std::vector<Point3> points;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2.0 * std::numbers::pi * i / n;
    points.push_back({r * std::cos(t), r * std::sin(t), 0.0});
    points.push_back({r * std::cos(t), r * std::sin(t), h});
  }
  return points;
}

std::pair<std::vector<Point3>, std::vector<Point3>> CrossedPrismPoints(int n) {
  std::vector<Point3> a, b;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n, c = std::cos(t), s = std::sin(t);
    for (const double h : {-1.0, 1.0}) {
      a.push_back({c, s, h});
      b.push_back({c, h, s});
    }
  }
  return {std::move(a), std::move(b)};
}

std::vector<Point3> OctahedronPoints(double r) {
  return {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
}

std::vector<Point3> TetrahedronPoints() {
  return {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
}

geometry::Polytope3 CubeWithFaces(Point3 lo, Point3 hi, bool triangulated) {
  geometry::Polytope3 cube;
  cube.vertices = BoxPoints(lo, hi);  // index bits: 1 = x, 2 = y, 4 = z
  const std::vector<std::vector<int>> quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    if (triangulated) {
      cube.faces.push_back({q[0], q[1], q[2]});
      cube.faces.push_back({q[0], q[2], q[3]});
    } else {
      cube.faces.push_back(q);
    }
  }
  return cube;
}

std::vector<Point3> RandomlyRotated(std::mt19937_64& rng, std::vector<Point3> points) {
  const Matrix m = RandomRotation(rng);
  for (Point3& p : points) p = Apply(m, p);
  return points;
}

}  // namespace cspace::testing
