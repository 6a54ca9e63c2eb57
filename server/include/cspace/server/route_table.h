#pragma once
// The routes the API answers, as one table: the HTTP server dispatches on it,
// the metrics label requests with its templates, the offline CLI takes its
// subcommands from it and proto/openapi.yaml lists exactly its routes (a test
// checks). Adding a route is one entry in route_table.cpp plus its use case.

#include <string>
#include <string_view>
#include <vector>

namespace cspace::server {

struct RouteInfo {
  std::string_view method;   // "GET", "POST", ...
  std::string_view path;     // template; "{...}" segments match any segment: "/v1/scenes/{id}"
  std::string_view summary;  // one line, for the CLI's usage
  std::string_view command;  // the offline CLI's subcommand; empty: the route needs a server
  bool obj = false;          // answers Wavefront OBJ with ?format=obj or "format": "obj"
};

// Every route, in table order (the order of a 405's Allow header).
const std::vector<RouteInfo>& Routes();

// The template of the route `path` belongs to, whatever the method, for
// metrics labels: "/v1/scenes/{id}" for "/v1/scenes/ab12"; "/" for
// "/index.html"; empty when no route has the path.
std::string RouteLabel(std::string_view path);

}  // namespace cspace::server
