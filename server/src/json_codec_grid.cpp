#include "cspace/server/json_codec_grid.h"

#include <cmath>

#include "cspace/server/json_codec_3d.h"
#include "cspace/server/problem.h"

namespace cspace::server {

namespace {

namespace gm = cspace::geometry;

// Parameters of solids: finite and at most this in magnitude (a cosine's
// argument stays meaningful, products stay finite).
constexpr double kMaxParameter = 1e12;

double Parameter(const Json& j, const std::string& pointer) {
  const double v = DecodeNumber(j, pointer);
  if (std::abs(v) > kMaxParameter) throw SchemaViolation(pointer, "at most 1e12 in magnitude");
  return v;
}

double Positive(const Json& j, const std::string& pointer) {
  const double v = Parameter(j, pointer);
  if (!(v > 0)) throw SchemaViolation(pointer, "must be positive");
  return v;
}

// [x, y] (z = 0) or [x, y, z].
gm::Point3 Point(const Json& j, const std::string& pointer) {
  if (!j.is_array() || (j.size() != 2 && j.size() != 3)) {
    throw SchemaViolation(pointer, "expected a point [x, y] or [x, y, z]");
  }
  return {Parameter(j[0], pointer + "/0"), Parameter(j[1], pointer + "/1"),
          j.size() == 3 ? Parameter(j[2], pointer + "/2") : 0.0};
}

class SolidDecoder {
 public:
  explicit SolidDecoder(std::size_t max_nodes) : max_nodes_(max_nodes) {}
  gm::ImplicitSolid Decode(const Json& j, const std::string& pointer);

 private:
  void Count(std::size_t n, const std::string& pointer) {
    nodes_ += n;
    if (nodes_ > max_nodes_) {
      throw Problem(
          422, "limit-exceeded", "Request exceeds a limit",
          "the solid has more than " + std::to_string(max_nodes_) + " nodes and periodic terms",
          {{pointer, "too many nodes"}}, "too_many_nodes");
    }
  }
  gm::ImplicitSolid Primitive(const std::string& kind, const Json& j, const std::string& p);
  gm::ImplicitSolid Periodic(const Json& j, const std::string& p);
  gm::ImplicitSolid Combined(const std::string& kind, const Json& j, const std::string& p);
  gm::ImplicitSolid Transform(const Json& j, const std::string& p);

  std::size_t max_nodes_, nodes_ = 0;
};

gm::ImplicitSolid SolidDecoder::Decode(const Json& j, const std::string& pointer) {
  if (!j.is_object() || j.size() != 1) {
    throw SchemaViolation(pointer,
                          "a solid is an object with one member: sphere, box, cylinder, "
                          "half_space, torus, periodic, union, intersection, difference or "
                          "transform");
  }
  Count(1, pointer);
  const std::string kind = j.begin().key();
  const std::string p = pointer + "/" + kind;
  const Json& v = j.begin().value();
  if (kind == "periodic") return Periodic(v, p);
  if (kind == "union" || kind == "intersection" || kind == "difference") {
    return Combined(kind, v, p);
  }
  if (kind == "transform") return Transform(v, p);
  return Primitive(kind, v, p);
}

gm::ImplicitSolid SolidDecoder::Primitive(const std::string& kind, const Json& j,
                                          const std::string& p) {
  ObjectReader r(j, p);
  if (kind == "sphere") {
    const gm::Point3 c = Point(r.Required("center"), p + "/center");
    const double radius = Positive(r.Required("radius"), p + "/radius");
    r.Finish();
    return gm::ImplicitSolid::Sphere(c, radius);
  }
  if (kind == "box") {
    const gm::Point3 lo = Point(r.Required("min"), p + "/min");
    const gm::Point3 hi = Point(r.Required("max"), p + "/max");
    r.Finish();
    const bool flat = r.Required("min").size() == 2 && r.Required("max").size() == 2;
    if (!(hi.x > lo.x && hi.y > lo.y && (flat || hi.z > lo.z))) {
      throw SchemaViolation(p + "/max", "max must exceed min on every axis");
    }
    // A 2D box is a prism through z = 0.
    return flat ? gm::ImplicitSolid::Box({lo.x, lo.y, -1}, {hi.x, hi.y, 1})
                : gm::ImplicitSolid::Box(lo, hi);
  }
  if (kind == "cylinder") {
    const gm::Point3 c = Point(r.Required("center"), p + "/center");
    const double radius = Positive(r.Required("radius"), p + "/radius");
    const Json& z = r.Required("z");
    r.Finish();
    if (!z.is_array() || z.size() != 2) throw SchemaViolation(p + "/z", "expected [z0, z1]");
    const double z0 = Parameter(z[0], p + "/z/0"), z1 = Parameter(z[1], p + "/z/1");
    if (!(z1 > z0)) throw SchemaViolation(p + "/z", "z1 must exceed z0");
    return gm::ImplicitSolid::Cylinder(c.x, c.y, radius, z0, z1);
  }
  if (kind == "half_space") {
    const gm::Point3 n = Point(r.Required("normal"), p + "/normal");
    const double offset = Parameter(r.Required("offset"), p + "/offset");
    r.Finish();
    if (n.x == 0 && n.y == 0 && n.z == 0) throw SchemaViolation(p + "/normal", "must not be 0");
    return gm::ImplicitSolid::HalfSpace(n, offset);
  }
  if (kind == "torus") {
    const gm::Point3 c = Point(r.Required("center"), p + "/center");
    const double major = Positive(r.Required("major"), p + "/major");
    const double minor = Positive(r.Required("minor"), p + "/minor");
    r.Finish();
    if (!(minor < major)) throw SchemaViolation(p + "/minor", "minor must be below major");
    return gm::ImplicitSolid::Torus(c, major, minor);
  }
  throw SchemaViolation(p, "unknown solid \"" + kind + "\"");
}

gm::ImplicitSolid SolidDecoder::Periodic(const Json& j, const std::string& p) {
  ObjectReader r(j, p);
  if (const Json* family = r.Optional("family")) {
    const auto f =
        family->is_string() ? gm::PeriodicFamilyByName(family->get<std::string>()) : std::nullopt;
    if (!f) {
      throw SchemaViolation(p + "/family",
                            "expected \"P\", \"D\", \"G\", \"I-WP\", \"micelle\", \"lamellae\" "
                            "or \"rods\"");
    }
    const Json* period = r.Optional("period");
    const Json* level = r.Optional("level");
    const Json* scale = r.Optional("scale");
    r.Finish();
    return gm::ImplicitSolid::Periodic(
        gm::PeriodicFamilyTerms(*f, period ? Positive(*period, p + "/period") : 1.0,
                                level ? Parameter(*level, p + "/level") : 4.0,
                                scale ? Parameter(*scale, p + "/scale") : 3.0));
  }
  const Json& terms = r.Required("terms");
  r.Finish();
  if (!terms.is_array() || terms.empty()) {
    throw SchemaViolation(p + "/terms", "expected a non-empty array of terms");
  }
  Count(terms.size(), p + "/terms");
  std::vector<gm::PeriodicTerm> out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const std::string tp = p + "/terms/" + std::to_string(i);
    ObjectReader t(terms[i], tp);
    gm::PeriodicTerm term;
    term.mu = Parameter(t.Required("mu"), tp + "/mu");
    if (const Json* k = t.Optional("kappa")) term.kappa = Parameter(*k, tp + "/kappa");
    const Json& basis = t.Required("p");
    t.Finish();
    if (!basis.is_array() || basis.size() != 4) {
      throw SchemaViolation(tp + "/p", "expected the basis vector [a, b, c, d]");
    }
    term.a = Parameter(basis[0], tp + "/p/0");
    term.b = Parameter(basis[1], tp + "/p/1");
    term.c = Parameter(basis[2], tp + "/p/2");
    term.d = Parameter(basis[3], tp + "/p/3");
    out.push_back(term);
  }
  return gm::ImplicitSolid::Periodic(std::move(out));
}

gm::ImplicitSolid SolidDecoder::Combined(const std::string& kind, const Json& j,
                                         const std::string& p) {
  const bool difference = kind == "difference";
  if (!j.is_array() || j.empty() || (difference && j.size() != 2)) {
    throw SchemaViolation(
        p, difference ? "expected [solid, solid]" : "expected a non-empty array of solids");
  }
  std::vector<gm::ImplicitSolid> parts;
  for (std::size_t i = 0; i < j.size(); ++i)
    parts.push_back(Decode(j[i], p + "/" + std::to_string(i)));
  if (difference) return gm::ImplicitSolid::Difference(parts[0], parts[1]);
  // Pairwise, so that a long list is a balanced tree (depth log2 n, not n:
  // evaluation recurses through it).
  while (parts.size() > 1) {
    std::vector<gm::ImplicitSolid> next;
    for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
      next.push_back(kind == "union" ? gm::ImplicitSolid::Union(parts[i], parts[i + 1])
                                     : gm::ImplicitSolid::Intersection(parts[i], parts[i + 1]));
    }
    if (parts.size() % 2 == 1) next.push_back(parts.back());
    parts = std::move(next);
  }
  return parts[0];
}

gm::ImplicitSolid SolidDecoder::Transform(const Json& j, const std::string& p) {
  ObjectReader r(j, p);
  gm::Affine3 f;
  if (const Json* m = r.Optional("matrix")) {
    const std::vector<gm::Point3> rows = DecodePoints3(*m, p + "/matrix");
    if (rows.size() != 3) throw SchemaViolation(p + "/matrix", "expected three rows of three");
    for (int i = 0; i < 3; ++i) {
      const gm::Point3& row = rows[static_cast<std::size_t>(i)];
      f.m[i][0] = row.x, f.m[i][1] = row.y, f.m[i][2] = row.z;
      for (const double v : {row.x, row.y, row.z}) {
        if (std::abs(v) > kMaxParameter) {
          throw SchemaViolation(p + "/matrix/" + std::to_string(i), "at most 1e12 in magnitude");
        }
      }
    }
  }
  if (const Json* t = r.Optional("translate")) {
    const gm::Point3 v = Point(*t, p + "/translate");
    f.t[0] = v.x, f.t[1] = v.y, f.t[2] = v.z;
  }
  const Json& inner = r.Required("solid");
  r.Finish();
  auto moved = gm::ImplicitSolid::Transformed(Decode(inner, p + "/solid"), f);
  if (!moved.ok()) {
    throw Problem(422, "invalid-geometry", "Invalid geometry", moved.error().message,
                  {{p + "/matrix", "singular"}}, "zero_volume");
  }
  return moved.value();
}

}  // namespace

gm::ImplicitSolid DecodeSolid(const Json& j, const std::string& pointer, std::size_t max_nodes) {
  return SolidDecoder(max_nodes).Decode(j, pointer);
}

gm::GridFrame DecodeGridFrame(const Json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  const Json& size = r.Required("size");
  const gm::Point3 origin = Point(r.Required("origin"), pointer + "/origin");
  const double cell = Positive(r.Required("cell"), pointer + "/cell");
  r.Finish();
  if (!size.is_array() || (size.size() != 2 && size.size() != 3)) {
    throw SchemaViolation(pointer + "/size", "expected [nx, ny] or [nx, ny, nz]");
  }
  int n[3] = {1, 1, 1};
  for (std::size_t i = 0; i < size.size(); ++i) {
    const std::string sp = pointer + "/size/" + std::to_string(i);
    const double v = DecodeNumber(size[i], sp);
    if (!(v >= 1 && v <= 1e6 && v == std::floor(v))) {
      throw SchemaViolation(sp, "expected a whole number of cells from 1 to 1000000");
    }
    n[i] = static_cast<int>(v);
  }
  if (size.size() == 3 && r.Required("origin").size() != 3) {
    throw SchemaViolation(pointer + "/origin", "a 3D frame's origin is [x, y, z]");
  }
  if (size.size() == 3 && n[2] == 1) {
    throw SchemaViolation(pointer + "/size/2", "a 3D frame has nz >= 2 (a 2D frame: [nx, ny])");
  }
  return {{origin.x, origin.y, size.size() == 3 ? origin.z : 0.0}, cell, n[0], n[1], n[2]};
}

Json EncodeGridFrame(const gm::GridFrame& f) {
  const bool flat = f.Dimension() == 2;
  Json origin = flat ? Json::array({f.origin.x, f.origin.y})
                     : Json::array({f.origin.x, f.origin.y, f.origin.z});
  Json size = flat ? Json::array({f.nx, f.ny}) : Json::array({f.nx, f.ny, f.nz});
  return {{"origin", std::move(origin)}, {"cell", f.cell}, {"size", std::move(size)}};
}

}  // namespace cspace::server
