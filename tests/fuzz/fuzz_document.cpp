// libFuzzer target: the request parser with packed rings (server/src/
// json_document.h) against nlohmann's own parser on the same bytes. The two
// must agree on whether the text parses and on its error, and the packed
// document must dump to the same text as nlohmann's tree.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "json_document.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using cspace::server::Json;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string want, got;
  Json oracle, doc;
  try {
    oracle = Json::parse(text);
  } catch (const Json::exception& e) {
    want = e.what();
  }
  try {
    doc = cspace::server::ParseDocument(text);
  } catch (const Json::exception& e) {
    got = e.what();
  }
  if (want != got) std::abort();
  if (want.empty() && cspace::server::DumpDocument(doc) != oracle.dump()) std::abort();
  return 0;
}
