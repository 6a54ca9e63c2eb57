#pragma once
// Request metrics in the Prometheus text exposition format.

#include <array>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace cspace::server {

class Metrics {
 public:
  // One finished request: its route template ("/v1/scenes/{id}"), status and duration.
  void Record(const std::string& route, int status, double seconds);
  // cspace_requests_total{route,status}, cspace_request_duration_seconds
  // (histogram per route), then the extra lines given (gauges of the caller).
  std::string Render(const std::string& extra) const;

  static constexpr std::array<double, 14> kBuckets = {
      0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10};

 private:
  struct Histogram {
    std::array<unsigned long long, kBuckets.size()> counts{};
    unsigned long long count = 0;
    double sum = 0;
  };
  mutable std::mutex mu_;
  std::map<std::pair<std::string, int>, unsigned long long> requests_;
  std::map<std::string, Histogram> latency_;
};

}  // namespace cspace::server
