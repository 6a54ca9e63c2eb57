#include "cspace/server/metrics.h"

#include <cstdio>

namespace cspace::server {

void Metrics::Record(const std::string& route, int status, double seconds) {
  std::lock_guard lock(mu_);
  ++requests_[{route, status}];
  Histogram& h = latency_[route];
  for (std::size_t b = 0; b < kBuckets.size(); ++b) {
    if (seconds <= kBuckets[b]) ++h.counts[b];
  }
  ++h.count;
  h.sum += seconds;
}

std::string Metrics::Render(const std::string& extra) const {
  std::lock_guard lock(mu_);
  std::string out =
      "# HELP cspace_requests_total Requests answered, by route template and status.\n"
      "# TYPE cspace_requests_total counter\n";
  char line[512];
  for (const auto& [key, n] : requests_) {
    std::snprintf(line, sizeof line, "cspace_requests_total{route=\"%s\",status=\"%d\"} %llu\n",
                  key.first.c_str(), key.second, n);
    out += line;
  }
  out +=
      "# HELP cspace_request_duration_seconds Time from the parsed request to the response.\n"
      "# TYPE cspace_request_duration_seconds histogram\n";
  for (const auto& [route, h] : latency_) {
    for (std::size_t b = 0; b < kBuckets.size(); ++b) {
      std::snprintf(line, sizeof line,
                    "cspace_request_duration_seconds_bucket{route=\"%s\",le=\"%g\"} %llu\n",
                    route.c_str(), kBuckets[b], h.counts[b]);
      out += line;
    }
    std::snprintf(line, sizeof line,
                  "cspace_request_duration_seconds_bucket{route=\"%s\",le=\"+Inf\"} %llu\n"
                  "cspace_request_duration_seconds_sum{route=\"%s\"} %.9g\n"
                  "cspace_request_duration_seconds_count{route=\"%s\"} %llu\n",
                  route.c_str(), h.count, route.c_str(), h.sum, route.c_str(), h.count);
    out += line;
  }
  return out + extra;
}

}  // namespace cspace::server
