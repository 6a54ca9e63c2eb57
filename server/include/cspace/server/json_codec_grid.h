#pragma once
// JSON <-> implicit solids and grids (proto: grid.schema.json#/$defs/Solid,
// GridFrame; cspacegrid.request.schema.json), strict like json_codec.h.
//
// Solid, exactly one member:
//   {"sphere": {"center": P, "radius": r}}
//   {"box": {"min": P, "max": P}}
//   {"cylinder": {"center": [x, y], "radius": r, "z": [z0, z1]}}     (vertical axis)
//   {"half_space": {"normal": P, "offset": d}}                      (normal . r <= offset)
//   {"torus": {"center": P, "major": R, "minor": r}}                (vertical axis)
//   {"periodic": {"terms": [{"mu": m, "kappa": k, "p": [a, b, c, d]}, ...]}}
//   {"periodic": {"family": "P"|"D"|"G"|"I-WP"|"micelle"|"lamellae"|"rods",
//                 "period": T, "level": l, "scale": s}}              (defaults 1, 4, 3)
//   {"union": [Solid, ...]}, {"intersection": [Solid, ...]}, {"difference": [Solid, Solid]}
//   {"transform": {"matrix": [[3], [3], [3]], "translate": P, "solid": Solid}}
// P is [x, y] (z = 0) or [x, y, z].

#include <string>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/implicit_solid.h"
#include "cspace/server/json_codec.h"

namespace cspace::server {

// Throws 422 problems naming the offending member (pointer/...): a missing or
// unknown member, a non-finite or out-of-range number, more than max_nodes
// nodes and periodic terms in all, a singular transform.
geometry::ImplicitSolid DecodeSolid(const Json& j, const std::string& pointer,
                                    std::size_t max_nodes);

// {"origin": P, "cell": h, "size": [nx, ny] or [nx, ny, nz]}: a 2D or 3D frame.
// Throws 422 naming the member; the cell count is not checked here.
geometry::GridFrame DecodeGridFrame(const Json& j, const std::string& pointer);

// {"origin": [x, y(, z)], "cell": h, "size": [nx, ny(, nz)]}.
Json EncodeGridFrame(const geometry::GridFrame& frame);

}  // namespace cspace::server
