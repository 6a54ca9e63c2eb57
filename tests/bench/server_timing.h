#pragma once
// Shared by the benchmarks that talk to the real server (e2e, grid): the
// medians of Server-Timing and of the client's wall time over keep-alive
// requests.
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace cspace::bench {

inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// The metrics of a Server-Timing header ("name;dur=x, ...").
inline std::map<std::string, double> ServerTiming(const httplib::Result& r) {
  std::map<std::string, double> out;
  static const std::regex metric(R"(([a-z]+);dur=([0-9.]+))");
  const std::string h = r->get_header_value("Server-Timing");
  for (auto it = std::sregex_iterator(h.begin(), h.end(), metric); it != std::sregex_iterator();
       ++it) {
    out[(*it)[1]] = std::stod((*it)[2]);
  }
  return out;
}

struct Timing {
  double total_ms = NAN, compute_ms = NAN, wall_ms = NAN;
  std::string parts;  // the medians of parse/validate/compute/encode
  std::string body;   // the last answer
  int status = 0;
};

// `runs` requests after `warmup`, the medians of Server-Timing total and
// compute and of the wall time from sending to the whole answer read.
inline Timing Measure(httplib::Client& client, const std::string& path, const std::string& body,
                      const std::string& type, int warmup, int runs) {
  Timing out;
  std::vector<double> total, compute, wall, parse, validate, encode;
  const httplib::Headers accept = {{"Accept", type}};
  for (int i = 0; i < warmup + runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = client.Post(path, accept, body, type);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!r) return out;
    out.status = r->status;
    if (r->status != 200) {
      out.body = r->body;
      return out;
    }
    if (i < warmup) continue;
    const auto t = ServerTiming(r);
    auto at = [&](const char* name) { return t.count(name) ? t.at(name) : NAN; };
    total.push_back(at("total"));
    compute.push_back(at("compute"));
    parse.push_back(at("parse"));
    validate.push_back(at("validate"));
    encode.push_back(at("encode"));
    wall.push_back(ms);
    if (i + 1 == warmup + runs) out.body = r->body;
  }
  out.total_ms = Median(total);
  out.compute_ms = Median(compute);
  out.wall_ms = Median(wall);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f/%.2f/%.2f/%.2f", Median(parse), Median(validate),
                Median(compute), Median(encode));
  out.parts = buf;
  return out;
}

}  // namespace cspace::bench
