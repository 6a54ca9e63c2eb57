// libFuzzer target: the request parser with packed rings (server/src/
// json_document.h) against nlohmann's own readers on the same bytes, read
// as JSON, as CBOR and as MessagePack. Each pair must agree on whether the
// bytes parse and on the error, and the packed document must dump to the
// same text as nlohmann's tree (binary values compared without subtypes,
// which the parser clears). A binary document nested deeper than 64 levels,
// or with a string that is not UTF-8, must be refused (the readers recurse,
// and nlohmann cannot write such a string, so the oracle is not asked).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "json_document.h"

namespace {

using cspace::server::BodyFormat;
using cspace::server::Json;

void ClearSubtypes(Json& j) {
  if (j.is_binary()) j.get_binary().clear_subtype();
  if (!j.is_structured()) return;
  for (Json& e : j) ClearSubtypes(e);
}

// JSON without a depth limit (nlohmann's JSON parser does not recurse),
// the binary formats with one of 64 levels.
void Check(std::string_view bytes, BodyFormat format) {
  std::string want, got;
  Json oracle, doc;
  try {
    doc = cspace::server::ParseDocument(bytes, format, format == BodyFormat::kJson ? SIZE_MAX : 64);
  } catch (const cspace::server::DocumentRefused&) {
    // Too deep or not UTF-8; JSON text is neither here (no depth limit, and
    // its lexer checks UTF-8 first).
    if (format == BodyFormat::kJson) std::abort();
    return;
  } catch (const Json::exception& e) {
    got = e.what();
  }
  try {
    const std::vector<std::uint8_t> raw(bytes.begin(), bytes.end());
    switch (format) {
      case BodyFormat::kJson:
        oracle = Json::parse(bytes);
        break;
      case BodyFormat::kCbor:
        oracle = Json::from_cbor(raw);
        break;
      case BodyFormat::kMessagePack:
        oracle = Json::from_msgpack(raw);
        break;
    }
  } catch (const Json::exception& e) {
    want = e.what();
  }
  if (want != got) std::abort();
  if (!want.empty()) return;
  ClearSubtypes(oracle);
  if (cspace::server::DumpDocument(doc) != cspace::server::DumpDocument(oracle)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Check(bytes, BodyFormat::kJson);
  Check(bytes, BodyFormat::kCbor);
  Check(bytes, BodyFormat::kMessagePack);
  return 0;
}
