// The golden corpus: every route's answers, byte for byte, recorded from the
// real server before the route table and C-space refactor (issue 10) and kept
// so that a reshaping of the code cannot change what a client sees.
//
// tests/data/golden/cases.json holds the requests (written by make_cases.py),
// responses.json what the server answered: status, Content-Type, Allow and
// Location headers and the body. Before comparing, a body is masked where it
// cannot repeat: "elapsed_ms" values, scene ids, creation and update times,
// and a case's own "mask" regexes (latency histograms in /metrics).
//
// Recording (only when an answer is meant to change, and then the diff of
// responses.json is part of the change):
//   CSPACE_GOLDEN_RECORD=1 build/bin/server_golden_test --gtest_filter='Record.*'
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

const std::string kDir = CSPACE_GOLDEN_DIR;

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return Json::parse(in);
}

std::string Substitute(std::string text, const std::string& scene) {
  for (auto at = text.find("{scene}"); at != std::string::npos; at = text.find("{scene}")) {
    text.replace(at, 7, scene);
  }
  return text;
}

httplib::Result Send(httplib::Client& client, const Json& request, const std::string& scene) {
  const std::string path = Substitute(request.at("path").get<std::string>(), scene);
  httplib::Headers headers;
  if (request.contains("headers")) {
    for (const auto& [k, v] : request["headers"].items()) headers.emplace(k, v.get<std::string>());
  }
  const std::string method = request.at("method").get<std::string>();
  const std::string body = request.contains("raw")    ? request["raw"].get<std::string>()
                           : request.contains("body") ? request["body"].dump()
                                                      : "";
  const char* type = "application/json";
  if (method == "GET") return client.Get(path, headers);
  if (method == "DELETE") return client.Delete(path, headers);
  if (method == "PUT") return client.Put(path, headers, body, type);
  if (method == "PATCH") return client.Patch(path, headers, body, type);
  return client.Post(path, headers, body, type);
}

std::string Mask(std::string body, const std::string& scene, const Json& masks) {
  for (auto at = scene.empty() ? std::string::npos : body.find(scene); at != std::string::npos;
       at = body.find(scene, at)) {
    body.replace(at, scene.size(), "{scene}");
  }
  // Ids of scenes the request itself created.
  body = std::regex_replace(body, std::regex(R"re("id":"[0-9a-f]{16}")re"), R"("id":"{scene}")");
  body = std::regex_replace(body, std::regex("^/v1/scenes/[0-9a-f]{16}$"), "/v1/scenes/{scene}");
  body =
      std::regex_replace(body, std::regex(R"("(elapsed|layers)_ms":[-0-9.eE+]+)"), R"("$1_ms":0)");
  body = std::regex_replace(body, std::regex(R"re("(created|updated)":"[^"]+")re"), R"("$1":"T")");
  for (const Json& m : masks) {
    body = std::regex_replace(body, std::regex(m[0].get<std::string>()), m[1].get<std::string>());
  }
  return body;
}

// Runs one case on a fresh server and returns its masked answer.
Json Answer(const Json& c) {
  const std::string name = c.at("name").get<std::string>();
  const std::string dir = ::testing::TempDir() + "/cspace-golden-" + name;
  fs::remove_all(dir);
  std::vector<std::string> args = {"--data-dir", dir, "--no-access-log", "--no-demo-scene"};
  for (const Json& a : c.value("server_args", Json::array())) args.push_back(a.get<std::string>());
  ServerProcess server(CSPACE_SERVER_BIN, args);
  if (!server.ok()) return {{"error", "the server did not start"}};
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(120, 0);
  std::string scene;
  for (const Json& step : c.value("setup", Json::array())) {
    const auto r = Send(client, step, scene);
    // A setup step succeeds unless it names the status it expects.
    if (!r || (step.contains("status") ? r->status != step["status"] : r->status >= 300)) {
      return {{"error", "setup request failed"}};
    }
    if (scene.empty()) scene = Json::parse(r->body).value("id", "");
  }
  const auto r = Send(client, c.at("request"), scene);
  if (!r) return {{"error", "no answer"}};
  const Json masks = c.value("mask", Json::array());
  Json out = {{"status", r->status}, {"content_type", r->get_header_value("Content-Type")}};
  for (const char* h : {"Allow", "Location"}) {
    if (r->has_header(h)) out[h] = Mask(r->get_header_value(h), scene, masks);
  }
  out["body"] = Mask(r->body, scene, masks);
  return out;
}

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  for (const Json& c : ReadJson(kDir + "/cases.json")) names.push_back(c["name"]);
  return names;
}

Json FindCase(const std::string& name) {
  for (const Json& c : ReadJson(kDir + "/cases.json")) {
    if (c["name"] == name) return c;
  }
  return {};
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, AnswersAsRecorded) {
  const Json responses = ReadJson(kDir + "/responses.json");
  ASSERT_TRUE(responses.contains(GetParam())) << "no recorded answer; record the corpus";
  const Json& want = responses[GetParam()];
  const Json got = Answer(FindCase(GetParam()));
  ASSERT_FALSE(got.contains("error")) << got["error"];
  EXPECT_EQ(got["status"], want["status"]);
  EXPECT_EQ(got["content_type"], want["content_type"]);
  EXPECT_EQ(got.value("Allow", ""), want.value("Allow", ""));
  EXPECT_EQ(got.value("Location", ""), want.value("Location", ""));
  // Byte for byte; the first difference is shown, not the whole body.
  const std::string& a = got["body"].get_ref<const std::string&>();
  const std::string& b = want["body"].get_ref<const std::string&>();
  if (a != b) {
    std::size_t i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
    const std::size_t from = i < 80 ? 0 : i - 80;
    ADD_FAILURE() << "body differs at byte " << i << " (sizes " << a.size() << " and " << b.size()
                  << ")\n  now:      ..." << a.substr(from, 200) << "\n  recorded: ..."
                  << b.substr(from, 200);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Golden, ::testing::ValuesIn(CaseNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Every case has a recorded answer and every recorded answer a case.
TEST(GoldenCorpus, CasesAndResponsesMatch) {
  const Json responses = ReadJson(kDir + "/responses.json");
  const std::vector<std::string> names = CaseNames();
  EXPECT_EQ(responses.size(), names.size());
  for (const std::string& n : names) EXPECT_TRUE(responses.contains(n)) << n;
}

TEST(Record, WritesResponses) {
  if (std::getenv("CSPACE_GOLDEN_RECORD") == nullptr) GTEST_SKIP() << "set CSPACE_GOLDEN_RECORD=1";
  Json responses = Json::object();
  for (const Json& c : ReadJson(kDir + "/cases.json")) {
    const Json got = Answer(c);
    ASSERT_FALSE(got.contains("error")) << c["name"] << ": " << got["error"];
    responses[c["name"].get<std::string>()] = got;
  }
  std::ofstream(kDir + "/responses.json") << responses.dump(1) << '\n';
}

}  // namespace
}  // namespace cspace::testing
