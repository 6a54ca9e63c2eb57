#include "render_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cspace::server::internal {
namespace {

using geometry::Point2;

struct Frame {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void Add(const Point2& p, double r = 0) {
    x0 = std::min(x0, p.x - r), y0 = std::min(y0, p.y - r);
    x1 = std::max(x1, p.x + r), y1 = std::max(y1, p.y + r);
  }
};

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string RingPath(const geometry::Ring& ring) {
  std::string d;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    d += i ? " L" : "M";
    d += Num(ring[i].x);
    d += ',';
    d += Num(-ring[i].y);
  }
  return d + " Z";
}

std::string PolygonPath(const geometry::PolygonWithHoles& p) {
  std::string d = RingPath(p.outer);
  for (const auto& h : p.holes) {
    d += ' ';
    d += RingPath(h);
  }
  return d;
}

std::string Pt(Point2 p) { return Num(p.x) + "," + Num(-p.y); }

Point2 OnArc(const geometry::CurvePiece& arc, double angle) {
  return {arc.center.x + arc.radius * std::cos(angle), arc.center.y + arc.radius * std::sin(angle)};
}

// A ring of pieces as an SVG path drawn exactly: lines as L, arcs as A (a
// full circle as two halves; y is flipped, so counter-clockwise is SVG's
// sweep flag 0), polynomial Bezier segments of degree 2 and 3 as Q and C.
// Rational and higher-degree segments, which SVG has no command for, as 16
// chords each (a picture only; the C-obstacles drawn beside are computed).
std::string CurvedRingPath(const geometry::CurvedRing& ring) {
  using Kind = geometry::CurvePiece::Kind;
  std::string d;
  auto to = [&](char command, Point2 p) {
    d += d.empty() ? 'M' : command;
    d += Pt(p);
    d += ' ';
  };
  for (const geometry::CurvePiece& piece : ring) {
    if (piece.kind == Kind::kLine) {
      if (d.empty()) to('M', piece.a);
      // A last line back to the start is the Z that closes the path.
      const bool closes = &piece == &ring.back() && ring.size() > 1 &&
                          ring.front().kind == Kind::kLine && piece.b == ring.front().a;
      if (!closes) to('L', piece.b);
      continue;
    }
    if (piece.kind == Kind::kArc) {
      const int halves = std::abs(piece.sweep) > std::numbers::pi ? 2 : 1;
      if (d.empty()) to('M', geometry::PieceStart(piece));
      const std::string radius = Num(piece.radius);
      for (int k = 1; k <= halves; ++k) {
        d += "A" + radius + "," + radius + " 0 0 " + (piece.sweep > 0 ? "0 " : "1 ");
        d += Pt(OnArc(piece, piece.start + piece.sweep * k / halves)) + ' ';
      }
      continue;
    }
    for (const geometry::Bezier2& seg : geometry::PieceSegments(piece)) {
      if (d.empty()) to('M', seg.points.front());
      const int degree = seg.degree();
      if (seg.rational() || degree > 3) {
        for (int k = 1; k <= 16; ++k) to('L', geometry::Evaluate(seg, k / 16.0));
        continue;
      }
      d += degree == 1 ? 'L' : degree == 2 ? 'Q' : 'C';
      for (int i = 1; i <= degree; ++i) d += Pt(seg.points[i]) + ' ';
    }
  }
  return d + "Z";
}

std::string CurvedPolygonPath(const geometry::CurvedPolygon2& c) {
  std::string d = CurvedRingPath(c.outer);
  for (const geometry::CurvedRing& h : c.holes) d += ' ' + CurvedRingPath(h);
  return d;
}

// The shape in `colour` (a fill, and for curved shapes a stroke as wide as
// its diameter), with `extra` attributes (opacity) on the element.
std::string ShapeElement(const geometry::RoundedShape2& o, const std::string& colour = "#888",
                         const std::string& extra = "") {
  using Core = geometry::RoundedShape2::Core;
  const std::string width = Num(2 * o.radius);
  switch (o.core) {
    case Core::kPoint:
      return "<circle fill=\"" + colour + "\"" + extra + " cx=\"" + Num(o.a.x) + "\" cy=\"" +
             Num(-o.a.y) + "\" r=\"" + Num(o.radius) + "\"/>\n";
    case Core::kSegment:
      return "<path fill=\"none\" stroke=\"" + colour + "\"" + extra +
             " stroke-linecap=\"round\" stroke-width=\"" + width + "\" d=\"M" + Num(o.a.x) + "," +
             Num(-o.a.y) + " L" + Num(o.b.x) + "," + Num(-o.b.y) + "\"/>\n";
    case Core::kPolygon:
    case Core::kCurved:
      break;
  }
  const std::string d =
      o.core == Core::kCurved ? CurvedPolygonPath(o.curved_core) : PolygonPath(o.polygon);
  if (o.radius == 0) {
    return "<path fill=\"" + colour + "\"" + extra + " fill-rule=\"evenodd\" d=\"" + d + "\"/>\n";
  }
  return "<path fill=\"" + colour + "\"" + extra + " fill-rule=\"evenodd\" stroke=\"" + colour +
         "\" stroke-linejoin=\"round\" stroke-width=\"" + width + "\" d=\"" + d + "\"/>\n";
}

// The frame grown by a ring of lines and arcs (arcs by their whole circle:
// a margin, not a tight box).
void AddRing(Frame& f, const geometry::CurvedRing& ring) {
  for (const geometry::CurvePiece& piece : ring) {
    if (piece.kind == geometry::CurvePiece::Kind::kArc) {
      f.Add(piece.center, piece.radius);
    } else if (piece.kind == geometry::CurvePiece::Kind::kLine) {
      f.Add(piece.a);
      f.Add(piece.b);
    } else {
      for (const Point2& p : piece.spline.points) f.Add(p);
    }
  }
}

void AddShape(Frame& f, const geometry::RoundedShape2& o) {
  if (o.core == geometry::RoundedShape2::Core::kPolygon) {
    for (const Point2& p : o.polygon.outer) f.Add(p, o.radius);
  } else if (o.core == geometry::RoundedShape2::Core::kCurved) {
    for (const Point2& p : geometry::CurvedHullPoints(o.curved_core)) f.Add(p, o.radius);
  } else {
    f.Add(o.a, o.radius);
    f.Add(o.b, o.radius);
  }
}

}  // namespace

std::string RenderSvg(const std::vector<geometry::RoundedShape2>& obstacles,
                      const std::vector<geometry::CurvedPolygon2>* c_obstacles,
                      const std::vector<Point2>& path,
                      const std::vector<geometry::RoundedShape2>& footprints) {
  Frame f;
  for (const auto& o : obstacles) AddShape(f, o);
  for (const auto& o : footprints) AddShape(f, o);
  if (c_obstacles) {
    for (const auto& o : *c_obstacles) AddRing(f, o.outer);
  }
  for (const Point2& p : path) f.Add(p);
  if (!(f.x1 >= f.x0)) f = {0, 0, 1, 1};
  const double w = std::max(f.x1 - f.x0, 1e-9), h = std::max(f.y1 - f.y0, 1e-9);
  const double m = 0.03 * std::max(w, h), stroke = 0.004 * std::max(w, h);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + Num(f.x0 - m) + " " +
                  Num(-f.y1 - m) + " " + Num(w + 2 * m) + " " + Num(h + 2 * m) +
                  "\" width=\"800\" height=\"" + Num(800 * (h + 2 * m) / (w + 2 * m)) + "\">\n";
  s += "<rect x=\"" + Num(f.x0 - m) + "\" y=\"" + Num(-f.y1 - m) + "\" width=\"" + Num(w + 2 * m) +
       "\" height=\"" + Num(h + 2 * m) + "\" fill=\"white\"/>\n<g id=\"obstacles\">\n";
  for (const auto& o : obstacles) s += ShapeElement(o);
  s += "</g>\n";
  if (c_obstacles) {
    s += "<g id=\"c-obstacles\">\n";
    for (const auto& o : *c_obstacles) {
      s += "<path fill=\"#d33\" fill-opacity=\"0.15\" stroke=\"#d33\" stroke-width=\"" +
           Num(stroke) + "\" fill-rule=\"evenodd\" d=\"" + CurvedPolygonPath(o) + "\"/>\n";
    }
    s += "</g>\n";
  }
  if (!footprints.empty()) {
    s += "<g id=\"footprints\">\n";
    for (const auto& o : footprints) s += ShapeElement(o, "#13c", " fill-opacity=\"0.15\"");
    s += "</g>\n";
  }
  if (!path.empty()) {
    std::string pts;
    for (const Point2& p : path) pts += Num(p.x) + "," + Num(-p.y) + " ";
    s += "<polyline id=\"path\" fill=\"none\" stroke=\"#13c\" stroke-width=\"" + Num(2 * stroke) +
         "\" points=\"" + pts + "\"/>\n";
    for (const Point2* p : {&path.front(), &path.back()}) {
      s += "<circle cx=\"" + Num(p->x) + "\" cy=\"" + Num(-p->y) + "\" r=\"" + Num(4 * stroke) +
           "\" fill=\"#13c\"/>\n";
    }
  }
  return s + "</svg>\n";
}

namespace {

// One rectangle per run of set cells of each row of layer k.
std::string SliceRuns(const geometry::BitGrid& g, int k, const char* id, const char* style) {
  const geometry::GridFrame& f = g.frame();
  std::string s =
      std::string("<g id=\"") + id + "\" shape-rendering=\"crispEdges\" " + style + ">\n";
  for (int j = 0; j < f.ny; ++j) {
    for (int i = 0; i < f.nx;) {
      if (!g.Get(i, j, k)) {
        ++i;
        continue;
      }
      int e = i;
      while (e < f.nx && g.Get(e, j, k)) ++e;
      s += "<rect x=\"" + Num(f.X(i)) + "\" y=\"" + Num(-f.Y(j + 1)) + "\" width=\"" +
           Num((e - i) * f.cell) + "\" height=\"" + Num(f.cell) + "\"/>\n";
      i = e;
    }
  }
  return s + "</g>\n";
}

}  // namespace

std::string RenderGridSliceSvg(const geometry::BitGrid& cspace, int k,
                               const geometry::BitGrid* obstacle) {
  const geometry::GridFrame& f = cspace.frame();
  const double x0 = f.X(0), y1 = f.Y(f.ny), w = f.nx * f.cell, h = f.ny * f.cell;
  const double m = 0.02 * std::max(w, h);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + Num(x0 - m) + " " +
                  Num(-y1 - m) + " " + Num(w + 2 * m) + " " + Num(h + 2 * m) +
                  "\" width=\"800\" height=\"" + Num(800 * (h + 2 * m) / (w + 2 * m)) + "\">\n";
  s += "<title>slice " + std::to_string(k) + " of " + std::to_string(f.nz) + "</title>\n";
  s += "<rect x=\"" + Num(x0) + "\" y=\"" + Num(-y1) + "\" width=\"" + Num(w) + "\" height=\"" +
       Num(h) + "\" fill=\"white\" stroke=\"#444\" stroke-width=\"" + Num(0.003 * std::max(w, h)) +
       "\"/>\n";
  if (obstacle) s += SliceRuns(*obstacle, k, "obstacle", "fill=\"#888\"");
  s += SliceRuns(cspace, k, "cspace", "fill=\"#d33\" fill-opacity=\"0.35\"");
  return s + "</svg>\n";
}

}  // namespace cspace::server::internal
