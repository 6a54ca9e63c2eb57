#pragma once
// The request/response core shared by the HTTP server and the offline CLI:
// one Api object maps (method, path, body) to a status and a JSON body. It
// knows nothing of sockets, so `cspace minkowski2d` answers exactly what
// POST /v1/minkowski/2d answers.

#include <cstddef>
#include <string>

namespace cspace::server {

struct ApiLimits {
  std::size_t max_body_bytes = 16u << 20;              // 16 MiB
  std::size_t max_vertices_per_polygon = 250000;       // per polygon, all rings
  std::size_t max_vertices_per_request = 500000;       // all polygons of a request
  int max_json_depth = 64;                             // nesting of arrays and objects
  std::size_t max_grid_cells = std::size_t{64} << 20;  // planning grids, 64 M cells
  double default_timeout_ms = 60000;  // a request's deadline unless it sets timeout_ms
  double max_timeout_ms = 600000;     // ceiling of timeout_ms
};

struct ApiRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // "/v1/minkowski/2d"
  std::string body;
  std::string format = {};  // the ?format= query parameter: "", "json" or "obj"
};

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string allow;  // for 405: the methods the path accepts
};

class Api {
 public:
  explicit Api(ApiLimits limits = {});

  // Never throws: every failure becomes an RFC 9457 problem+json response.
  ApiResponse Handle(const ApiRequest& request) const;

  const ApiLimits& limits() const { return limits_; }

 private:
  ApiLimits limits_;
};

// The semantic version of this build, e.g. "0.1.0".
const char* Version();

}  // namespace cspace::server
