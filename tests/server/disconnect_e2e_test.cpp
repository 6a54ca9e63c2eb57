// A client that hangs up mid-computation: the server notices the closed
// socket, stops the computation at its next deadline check and counts the
// request as 499 (client closed request) instead of finishing it.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "random_polygons.h"
#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;

Json Ring(const geometry::Ring& r) {
  Json out = Json::array();
  for (const auto& p : r) out.push_back({p.x, p.y});
  return out;
}

TEST(DisconnectE2e, WorkOfAClientThatHungUpIsAbandoned) {
  const std::string dir = ::testing::TempDir() + "/cspace-disconnect";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", dir, "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(server.ok());
  // Four sums of a 2000-vertex star with a 200-vertex star: seconds of work.
  std::mt19937_64 rng(11);
  Json obstacles = Json::array();
  for (int i = 0; i < 4; ++i) {
    obstacles.push_back({{"outer", Ring(RandomStar(rng, 2000, 1.0, 0.7, {3.0 * i, 0}).outer)}});
  }
  const Json body = {{"obstacles", obstacles},
                     {"robot", {{"outer", Ring(RandomStar(rng, 200, 0.3, 0.6, {0, 0}).outer)}}}};
  const std::string text = body.dump();
  const std::string request =
      "POST /v1/cspace/2d HTTP/1.1\r\nHost: 127.0.0.1\r\n"
      "Content-Type: application/json\r\nContent-Length: " +
      std::to_string(text.size()) + "\r\n\r\n" + text;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(server.port()));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  close(fd);

  httplib::Client c("127.0.0.1", server.port());
  const std::string abandoned = "route=\"/v1/cspace/2d\",status=\"499\"} 1";
  const std::string finished = "route=\"/v1/cspace/2d\",status=\"200\"";
  std::string metrics;
  for (int i = 0; i < 300; ++i) {
    metrics = c.Get("/metrics")->body;
    if (metrics.find(abandoned) != std::string::npos || metrics.find(finished) != std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_NE(metrics.find(abandoned), std::string::npos) << metrics;
  EXPECT_EQ(metrics.find(finished), std::string::npos) << "the computation ran to the end";
  EXPECT_TRUE(server.Alive());
}

}  // namespace
}  // namespace cspace::testing
