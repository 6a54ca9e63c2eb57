// ParseDocument against nlohmann's own parser as the oracle: the same tree
// (compared through DumpDocument, which writes packed rings out again), the
// same parse errors, the same decoding errors at the same JSON Pointers;
// point lists packed bit-identically and in a fraction of the tree's memory.
#include <malloc.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cspace/server/json_codec.h"
#include "cspace/server/json_codec_3d.h"
#include "json_document.h"
#include "plain_cbor_reader.h"
#include "plain_json_reader.h"
#include "route_support.h"

namespace cspace::server {
namespace {

// ParseDocument gives nlohmann's tree or nlohmann's error message for
// bytes of the format. For CBOR and MessagePack, a DocumentRefused (a string
// not UTF-8, a number not finite: stricter than nlohmann) is accepted as the
// answer; JSON text can say neither, so there one fails the test.
void ExpectAnswersAsNlohmann(const std::string& bytes, BodyFormat format) {
  SCOPED_TRACE(::testing::PrintToString(bytes.substr(0, 100)));
  std::string want, got;
  Json want_tree, got_tree;
  try {
    const std::vector<std::uint8_t> raw(bytes.begin(), bytes.end());
    want_tree = format == BodyFormat::kJson   ? Json::parse(bytes)
                : format == BodyFormat::kCbor ? Json::from_cbor(raw)
                                              : Json::from_msgpack(raw);
  } catch (const Json::exception& e) {
    want = e.what();
  }
  try {
    got_tree = ParseDocument(bytes, format);
  } catch (const Json::exception& e) {
    got = e.what();
  } catch (const DocumentRefused&) {
    if (format != BodyFormat::kJson) return;
    throw;
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(DumpDocument(got_tree), DumpDocument(want_tree));
}

void ExpectSameDocument(const std::string& text) {
  SCOPED_TRACE(text.substr(0, 300));
  const Json oracle = Json::parse(text);
  const Json doc = ParseDocument(text);
  EXPECT_EQ(DumpDocument(doc), DumpDocument(oracle));
  // And the writer's text is the oracle's tree, read by the oracle's parser.
  EXPECT_EQ(Json::parse(DumpDocument(doc)), oracle);
}

TEST(JsonDocument, SameTreeAsNlohmannForRingsAndEverythingElse) {
  for (const char* text : {
           R"({"outer": [[0,0],[1,0],[0,1]]})",
           R"({"outer": [[0,0.5],[-1e300,2],[0.1,-0.0],[3,4e-7]], "holes": [[[1,1],[2,2],[1,2]]]})",
           R"({"outer": []})",
           R"({"outer": [[0,0],[1,0,5],[0,1]]})",         // a vertex of three numbers
           R"({"outer": [[0,0],[1],[0,1]]})",             // of one
           R"({"outer": [[0,0],[],[0,1]]})",              // of none
           R"({"outer": [[0,0],[1,"a"],[0,1]]})",         // a string coordinate
           R"({"outer": [[0,0],[[1,2]],[0,1]]})",         // a nested array
           R"({"outer": [[0,0],{"x":1},[0,1]]})",         // an object vertex
           R"({"outer": [[0,0],null,true,[0,1]]})",       // scalars
           R"({"outer": [[0,0],[1,2]], "outer": 5})",     // a duplicate key: the last wins
           R"({"outer": [[9007199254740993,0],[1,1]]})",  // an integer not exact as a double
           R"({"outer": [[18446744073709551615,1],[2,2]]})",
           R"({"outer": [[-9007199254740992,9007199254740992],[1,1]]})",
           R"({"outer": 7, "holes": [5, [[0,0],[1,1]], "x", [], [[1,2],[3]]]})",
           R"({"holes": {"outer": [[1,2]]}})",
           R"([[0,0],[1,1]])",  // not under "outer": as parsed
           R"({"a": {"outer": [[1,2],[3,4]], "holes": []}, "b": [{"outer": [[5,6]]}]})",
           R"({"grid": {"rows": ["..", "#."]}, "start": [0,0], "outer_x": [[1,2]]})",
           R"({"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "faces": [[0,1,2],[0,2,3]]})",
           R"({"vertices": [[0,0,0],[1,0],[0,1,0]]})",  // a 2D point in a 3D list
           R"({"points": [[0,0],[1,0],[0,1,2]]})",      // a 3D point in a 2D list
           R"({"points": [[1,2,3,4],[5,6,7,8]]})",      // 4D
           R"({"parts": [{"vertices": [[1,2,3]]}, {"vertices": [[4,5]]}]})",
           R"("just a string")",
           R"(42)",
       }) {
    ExpectSameDocument(text);
  }
}

TEST(JsonDocument, SameTreeOnRandomDocuments) {
  std::mt19937_64 rng(19);
  const std::vector<std::string> atoms = {"0",     "-3",       "2.5",    "1e5", "-0.0",
                                          "\"s\"", "null",     "true",   "[]",  "{}",
                                          "[1,2]", "[1.5,-2]", "[1,2,3]"};
  for (int trial = 0; trial < 2000; ++trial) {
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    std::string ring = "[";
    const std::size_t n = pick(6);
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) ring += ",";
      if (pick(4) == 0) {
        ring.append(atoms[pick(atoms.size())]);
        continue;
      }
      ring.append("[").append(std::to_string(static_cast<int>(pick(100)) - 50));
      ring.append(pick(2) ? ".25," : ",").append(std::to_string(pick(7)));
      ring.append(pick(3) == 0 ? ",1]" : "]");
    }
    ring.append("]");
    std::string text;
    if (pick(2)) {
      text.append(R"({"outer":)").append(ring).append(R"(,"holes":[)").append(ring);
      text.append(",").append(atoms[pick(atoms.size())]).append("]}");
    } else {
      const char* keys[] = {"outer", "points", "vertices", "faces"};
      text.append(R"({"b":{")").append(keys[pick(4)]).append(R"(":)").append(ring).append("}}");
    }
    ExpectSameDocument(text);
  }
}

// CBOR and MessagePack (issue 14): the same documents as JSON through the
// same builder, against nlohmann's own readers as the oracle, on the same
// random documents.
// The plain reader (plain_json_reader.h) against nlohmann's parser, both
// through nlohmann's own DOM builder: on text it reads, the same tree, value
// type for value type; on any other, it says it stopped (and ParseDocument
// then gives nlohmann's tree or error, checked above and by fuzz_document).
Json ReadPlain(const std::string& text, bool* read) {
  Json tree;
  nlohmann::detail::json_sax_dom_parser<Json> sax(tree);
  *read = internal::PlainJsonReader<decltype(sax)>(text, &sax).Read();
  return tree;
}

TEST(JsonDocument, PlainReaderGivesNlohmannsTreeOrStops) {
  const std::vector<std::string> plain = {
      "0",
      "-0",
      "-0.0",
      "1E5",
      "1e-5",
      "2.5E+3",
      "[]",
      "{}",
      " [ ] ",
      "true",
      "null",
      "\t{\"a\" :\r\n[false, null, {} , [[]]]}\n",
      "[9223372036854775807, -9223372036854775808, 18446744073709551615]",
      "[18446744073709551616, -9223372036854775809]",  // floats, as nlohmann has them
      "[1.7976931348623157e308, 2.2250738585072014e-308, 0.1, 123456789012345678901234567890]",
      R"({"outer": [[0,0],[1,0.5],[0,1]], "holes": [], "name": "x y ~!"})",
      R"({"k": 1, "k": 2})"};
  for (const std::string& text : plain) {
    bool read = false;
    const Json tree = ReadPlain(text, &read);
    EXPECT_TRUE(read) << text;
    const Json want = Json::parse(text);
    EXPECT_EQ(tree, want) << text;
    EXPECT_EQ(tree.dump(), want.dump()) << text;  // and the same number types
  }
  // An escape, text past ASCII, a control character, what JSON does not
  // allow, a float that overflows or underflows.
  for (const std::string text :
       {R"("a\"b")", R"("\u00e9")", "\"\xc3\xa9\"", "\"a\tb\"",  "",        " ",
        "01",        "-",           "1.",           ".5",        "1e",      "+1",
        "[1,]",      "[1 2]",       "{\"a\":1,}",   "{\"a\" 1}", "{1:2}",   "[1]]",
        "[1] x",     "tru",         "nul",          "[",         "{\"a\":", "\xef\xbb\xbf[]",
        "1e400",     "1e-400",      "[1e999]"}) {
    bool read = true;
    ReadPlain(text, &read);
    EXPECT_FALSE(read) << text;
    ExpectAnswersAsNlohmann(text, BodyFormat::kJson);  // ParseDocument still does
  }
  // Random plain numbers: as nlohmann reads them, bit for bit.
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> exponent(-330, 330);
  for (int trial = 0; trial < 20000; ++trial) {
    char buf[64];
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    switch (trial % 4) {
      case 0:
        std::snprintf(buf, sizeof buf, "%.17g", v);
        break;
      case 1:
        std::snprintf(buf, sizeof buf, "%.*e", static_cast<int>(rng() % 20), v);
        break;
      case 2:
        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(bits));
        break;
      default:
        std::snprintf(buf, sizeof buf, "%llue%d", static_cast<unsigned long long>(bits % 100000),
                      exponent(rng));
        break;
    }
    const std::string text = std::string("[") + buf + "]";
    bool read = false;
    const Json tree = ReadPlain(text, &read);
    if (!read) continue;  // an underflow; nlohmann's then, as above
    const Json want = Json::parse(text);
    ASSERT_EQ(tree.dump(), want.dump()) << text;
    if (want[0].is_number_float()) {
      const double a = tree[0].get<double>(), b = want[0].get<double>();
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << text;
    }
  }
}

// The plain CBOR reader (plain_cbor_reader.h) likewise: nlohmann's tree
// through nlohmann's DOM builder on the CBOR it reads (every document
// to_cbor writes: random trees of every value type and width), and a stop
// on any other, after which ParseDocument answers as nlohmann does.
TEST(JsonDocument, PlainCborReaderGivesNlohmannsTreeOrStops) {
  auto read = [](const std::string& bytes, bool* ok) {
    Json tree;
    nlohmann::detail::json_sax_dom_parser<Json> sax(tree);
    *ok = internal::PlainCborReader<decltype(sax)>(bytes, &sax).Read();
    return tree;
  };
  auto cbor = [](const Json& j) {
    const std::vector<std::uint8_t> v = Json::to_cbor(j);
    return std::string(v.begin(), v.end());
  };
  std::mt19937_64 rng(8);
  std::function<Json(int)> random_value = [&](int depth) -> Json {
    switch (rng() % (depth > 3 ? 6 : 8)) {
      case 0:
        return Json(static_cast<std::int64_t>(rng()) >> (rng() % 64));
      case 1:
        return Json(static_cast<std::uint64_t>(rng()) >> (rng() % 64));
      case 2: {
        double v;
        const std::uint64_t bits = rng();
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) return Json(0.5);
        // Half the time a float32 value (written as one), never one that overflows it.
        return rng() % 2 || std::fabs(v) > 1e38 ? Json(v)
                                                : Json(static_cast<double>(static_cast<float>(v)));
      }
      case 3:
        return Json(std::string(rng() % 40, static_cast<char>('a' + rng() % 26)));
      case 4:
        return Json(rng() % 2 == 0);
      case 5:
        return Json(nullptr);
      case 6: {
        Json a = Json::array();
        const int n = static_cast<int>(rng() % 30);
        for (int i = 0; i < n; ++i) a.push_back(random_value(depth + 1));
        return a;
      }
      default: {
        Json o = Json::object();
        const int n = static_cast<int>(rng() % 30);
        for (int i = 0; i < n; ++i) o["k" + std::to_string(rng() % 1000)] = random_value(depth + 1);
        return o;
      }
    }
  };
  for (int trial = 0; trial < 500; ++trial) {
    const Json doc = random_value(0);
    const std::string bytes = cbor(doc);
    bool ok = false;
    const Json tree = read(bytes, &ok);
    ASSERT_TRUE(ok) << doc.dump().substr(0, 200);
    const Json want = Json::from_cbor(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    ASSERT_EQ(tree, want);
    ASSERT_EQ(tree.dump(), want.dump());  // the same number types
  }
  // Long containers and strings: 16- and 32-bit lengths.
  for (const std::size_t n : {24u, 300u, 70000u}) {
    bool ok = false;
    const Json doc = {{"list", Json(std::vector<int>(n, 7))}, {"text", std::string(n, 'x')}};
    EXPECT_EQ(read(cbor(doc), &ok), doc);
    EXPECT_TRUE(ok);
  }
  using B = std::vector<std::uint8_t>;
  for (const B& bytes :
       {B{0x9F, 0x01, 0xFF}, B{0x41, 'a'}, B{0xC1, 0x00}, B{0xF9, 0x3C, 0x00}, B{0xF7},
        B{0x82, 0x01}, B{0x01, 0x01}, B{0xA1, 0x01, 0x02},
        B{0x3B, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}, B{0x1C}, B{},
        B{0x7F, 0x61, 'a', 0xFF}, B{0x62, 0xC3, 0x28}, B{0xFB, 0x7F, 0xF0, 0, 0, 0, 0, 0, 0}}) {
    const std::string text(bytes.begin(), bytes.end());
    bool ok = true;
    read(text, &ok);
    // 0x62 C3 28 (not UTF-8) and the infinity are read, and refused by
    // ParseDocument's builder as by nlohmann's path.
    if (bytes.empty() || (bytes[0] != 0x62 && bytes[0] != 0xFB)) {
      EXPECT_FALSE(ok) << ::testing::PrintToString(bytes);
    }
    ExpectAnswersAsNlohmann(text, BodyFormat::kCbor);
  }
}

TEST(JsonDocument, CborAndMessagePackGiveTheSameTreeAsTheirJson) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int trial = 0; trial < 300; ++trial) {
    Json doc = {{"name", std::to_string(trial)}, {"outer", Json::array()}};
    const int n = static_cast<int>(rng() % 7);
    for (int i = 0; i < n; ++i) {
      if (rng() % 5 == 0) {
        doc["outer"].push_back(static_cast<int>(rng() % 100) - 50);  // an integer vertex: kept
      } else {
        doc["outer"].push_back({u(rng), rng() % 2 ? Json(u(rng)) : Json(int(rng() % 9))});
      }
    }
    if (rng() % 2) doc["holes"] = {doc["outer"], Json::array()};
    if (rng() % 3 == 0) doc["vertices"] = {{1, 2, 3}, {4.5, 5, -6}};
    for (const BodyFormat format : {BodyFormat::kCbor, BodyFormat::kMessagePack}) {
      const std::string bytes = EncodeDocument(doc, format);
      const Json parsed = ParseDocument(bytes, format);
      EXPECT_EQ(DumpDocument(parsed), DumpDocument(doc)) << trial;
      const std::vector<std::uint8_t> raw(bytes.begin(), bytes.end());
      EXPECT_EQ(format == BodyFormat::kCbor ? Json::from_cbor(raw) : Json::from_msgpack(raw), doc);
    }
  }
}

// Hostile binary bodies: deep nesting is refused before the (recursive)
// reader goes deeper, a CBOR tag and truncated input are parse errors, and a
// MessagePack ext whose type would read as the packed-list subtype is a
// plain byte string, never taken for packed points.
TEST(JsonDocument, HostileBinaryBodies) {
  std::string deep_cbor(100000, '\x81');  // arrays of one element, 100 000 deep
  deep_cbor.push_back('\x01');
  EXPECT_THROW(ParseDocument(deep_cbor, BodyFormat::kCbor, 64), DocumentRefused);
  std::string deep_msgpack(100000, '\x91');
  deep_msgpack.push_back('\x01');
  EXPECT_THROW(ParseDocument(deep_msgpack, BodyFormat::kMessagePack, 64), DocumentRefused);
  EXPECT_THROW(ParseDocument(std::string(80, '['), BodyFormat::kJson, 64), DocumentRefused);
  EXPECT_NO_THROW(ParseDocument("[[[1]]]", BodyFormat::kJson, 3));
  EXPECT_THROW(ParseDocument("[[[[1]]]]", BodyFormat::kJson, 3), DocumentRefused);
  // An array stated larger than any can be (found by fuzz_document): the
  // same error as nlohmann's reader, not a later one.
  std::string huge(9, '\x9b');  // an array, its 8-byte length 0x9b9b...
  huge.push_back('\x01');
  try {
    ParseDocument(huge, BodyFormat::kCbor);
    ADD_FAILURE() << "parsed";
  } catch (const Json::exception& e) {
    try {
      const Json parsed = Json::from_cbor(std::vector<std::uint8_t>(huge.begin(), huge.end()));
      ADD_FAILURE() << "the oracle parsed " << parsed.dump();
    } catch (const Json::exception& oracle) {
      EXPECT_STREQ(e.what(), oracle.what());
    }
  }
  // A tagged CBOR value (tag 1, an epoch time) and a truncated map.
  EXPECT_THROW(ParseDocument(std::string("\xc1\x01", 2), BodyFormat::kCbor), Json::parse_error);
  EXPECT_THROW(ParseDocument(std::string("\xa1\x61", 2), BodyFormat::kCbor), Json::parse_error);
  // {"outer": fixext16 of type -59 (0xc5)}: a map of one pair, the key, the ext.
  const std::string ext =
      std::string("\x81\xa5outer", 7) + std::string("\xd8\xc5", 2) + std::string(16, '\xff');
  const Json forged = ParseDocument(ext, BodyFormat::kMessagePack);
  ASSERT_TRUE(forged.contains("outer"));
  EXPECT_TRUE(forged["outer"].is_binary());
  EXPECT_FALSE(IsPackedPoints(forged["outer"]));
  EXPECT_FALSE(IsList(forged["outer"]));
}

// Strings of a binary body must be UTF-8 and its numbers finite, as JSON's
// are: the lexer checks JSON text, nothing checks CBOR or MessagePack.
TEST(JsonDocument, BinaryStringsMustBeUtf8AndNumbersFinite) {
  auto cbor_text = [](const std::string& s) {
    return std::string(1, static_cast<char>(0x60 + s.size())) + s;  // a short text string
  };
  for (const std::string ok : {"", "abc", "\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80",
                               "\xed\x9f\xbf", "\xf4\x8f\xbf\xbf"}) {
    EXPECT_EQ(ParseDocument(cbor_text(ok), BodyFormat::kCbor), Json(ok)) << ok;
    EXPECT_NO_THROW(Json(ok).dump());
  }
  for (const std::string bad : {"\xff", "\xc0\x80", "\xc3", "\xe0\x80\x80", "\xed\xa0\x80",
                                "\xf4\x90\x80\x80", "\xf5\x80\x80\x80", "a\x80"}) {
    EXPECT_THROW(ParseDocument(cbor_text(bad), BodyFormat::kCbor), DocumentRefused) << bad;
    // The JSON lexer refuses the same bytes.
    EXPECT_THROW(Json::parse("\"" + bad + "\""), Json::parse_error) << bad;
  }
  // Nor NaN or infinity, which JSON text cannot say (1e999 overflows).
  for (const double v : {std::nan(""), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    const std::string doc = EncodeDocument(Json{{"outer", {{v, 0}, {1, 0}}}}, BodyFormat::kCbor);
    EXPECT_THROW(ParseDocument(doc, BodyFormat::kCbor), DocumentRefused) << v;
    const std::string mp = EncodeDocument(Json::array({v}), BodyFormat::kMessagePack);
    EXPECT_THROW(ParseDocument(mp, BodyFormat::kMessagePack), DocumentRefused) << v;
  }
  EXPECT_THROW({ const Json j = Json::parse("[1e999]"); }, Json::out_of_range);
  // A key too: {"\xff": 1} in MessagePack.
  EXPECT_THROW(ParseDocument(std::string("\x81\xa1\xff\x01", 4), BodyFormat::kMessagePack),
               DocumentRefused);
}

TEST(JsonDocument, FormatsFromContentTypeAndAccept) {
  EXPECT_EQ(FormatOfContentType("application/cbor"), BodyFormat::kCbor);
  EXPECT_EQ(FormatOfContentType("Application/CBOR; charset=binary"), BodyFormat::kCbor);
  EXPECT_EQ(FormatOfContentType("application/msgpack"), BodyFormat::kMessagePack);
  EXPECT_EQ(FormatOfContentType("application/x-msgpack"), BodyFormat::kMessagePack);
  EXPECT_EQ(FormatOfContentType("application/vnd.msgpack"), BodyFormat::kMessagePack);
  for (const char* json :
       {"", "application/json", "text/plain", "application/x-www-form-urlencoded"})
    EXPECT_EQ(FormatOfContentType(json), BodyFormat::kJson) << json;
  EXPECT_EQ(FormatOfAccept(""), BodyFormat::kJson);
  EXPECT_EQ(FormatOfAccept("*/*"), BodyFormat::kJson);
  EXPECT_EQ(FormatOfAccept("application/cbor"), BodyFormat::kCbor);
  EXPECT_EQ(FormatOfAccept("text/html, application/msgpack;q=0.9, */*;q=0.1"),
            BodyFormat::kMessagePack);
  EXPECT_EQ(FormatOfAccept("application/json, application/cbor"), BodyFormat::kJson);
  EXPECT_STREQ(MediaType(BodyFormat::kCbor), "application/cbor");
  EXPECT_STREQ(MediaType(BodyFormat::kMessagePack), "application/msgpack");
  EXPECT_STREQ(MediaType(BodyFormat::kJson), "application/json");
  EXPECT_STREQ(FormatName(BodyFormat::kMessagePack), "MessagePack");
}

// Every double written as JSON reads back bit-identical, and as short as
// it can be: no longer than the fewest significant digits in exponent form
// (found by rounding with printf to 1, 2, ... 17 digits until strtod reads
// the value back), and in those fewest digits unless it is an integer
// written out in full (std::to_chars picks the shorter of the two forms;
// "87888002481077984" beats "8.788800248107798e+16"). nlohmann's Grisu2 is
// not always the fewest: 628 of 1 M random doubles come out a digit longer
// from Json::dump. Random bit patterns over the whole range, subnormals, the
// extremes and -0, as a float of the tree and in a packed point list.
TEST(JsonDocument, EveryWrittenDoubleReadsBackBitIdenticalInTheFewestDigits) {
  std::mt19937_64 rng(1414);
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                0.1,
                                1.0 / 3,
                                9007199254740993.0,
                                5e-324,
                                1e21,
                                123456789012345680.0,
                                2.0};
  while (values.size() < 100000) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  int shorter_than_nlohmann = 0;
  for (const double v : values) {
    const std::string text = EncodeDocument(Json(v), BodyFormat::kJson);
    const double back = std::strtod(text.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << text;
    ASSERT_TRUE(Json::parse(text).is_number_float()) << text;  // "2.0", not "2"
    std::string exponent_form;
    for (int n = 1; n <= 17; ++n) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.*e", n - 1, v);
      const double rounded = std::strtod(buf, nullptr);
      if (std::memcmp(&rounded, &v, sizeof v) == 0) {
        exponent_form = buf;
        break;
      }
    }
    ASSERT_FALSE(exponent_form.empty()) << text;
    // The text without an integral value's ".0", and its significant
    // digits (without the sign, the point, leading and trailing zeros).
    const bool integral = text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0;
    const std::string bare = integral ? text.substr(0, text.size() - 2) : text;
    EXPECT_LE(bare.size(), exponent_form.size()) << text << " is longer than " << exponent_form;
    auto digits = [](const std::string& t) {
      std::string d;
      for (const char c : t.substr(0, t.find('e'))) {
        if (c >= '0' && c <= '9') d.push_back(c);
      }
      d.erase(0, d.find_first_not_of('0'));
      if (!d.empty()) d.erase(d.find_last_not_of('0') + 1);
      return d.empty() ? std::string("0") : d;
    };
    if (!integral) {
      ASSERT_EQ(digits(bare).size(), digits(exponent_form).size())
          << text << " has more digits than " << exponent_form;
    }
    if (text.size() < Json(v).dump().size()) ++shorter_than_nlohmann;
    const Json doc = {{"outer", {{v, -v}}}};
    const Json parsed = ParseDocument(EncodeDocument(doc, BodyFormat::kJson));
    const double x = PackedCoordinate(parsed["outer"], 0, 0),
                 y = PackedCoordinate(parsed["outer"], 0, 1);
    ASSERT_EQ(std::memcmp(&x, &v, sizeof v), 0) << EncodeDocument(doc, BodyFormat::kJson);
    const double mv = -v;
    ASSERT_EQ(std::memcmp(&y, &mv, sizeof v), 0);
    ASSERT_EQ(DumpDocument(parsed), EncodeDocument(doc, BodyFormat::kJson));
  }
  EXPECT_GT(shorter_than_nlohmann, 0);
}

// Text that needs escaping is escaped as Json::dump escapes it; text that
// is not UTF-8 is refused as Json::dump refuses it.
TEST(JsonDocument, StringsAreEscapedAsNlohmannDoes) {
  const Json doc = {{"a\"b", "line\nbreak\ttab\x01"}, {"ümlaut", "\\"}, {"plain", "x"}};
  EXPECT_EQ(EncodeDocument(doc, BodyFormat::kJson), doc.dump());
  EXPECT_THROW(EncodeDocument(Json("\xff"), BodyFormat::kJson), Json::type_error);
  EXPECT_EQ(
      EncodeDocument(Json{{"n", nullptr}, {"t", true}, {"i", -3}, {"u", 18446744073709551615u}},
                     BodyFormat::kJson),
      R"({"i":-3,"n":null,"t":true,"u":18446744073709551615})");
}

// Answers with packed lists (route_support.h) encode to the bytes of the
// same answer as a plain tree: JSON text as our writer writes the tree, CBOR
// and MessagePack as nlohmann's to_cbor and to_msgpack, byte for byte, at
// every width of their array, map and string headers (lists and strings of
// 0 to 70 000 items).
TEST(JsonDocument, PackedAnswersEncodeAsTheirPlainTrees) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (const std::size_t n : {0u, 3u, 15u, 16u, 23u, 24u, 255u, 256u, 65535u, 65536u, 70000u}) {
    geometry::PolygonWithHoles p;
    for (std::size_t i = 0; i < n; ++i) {
      // Integral values too: written 2.0, and as CBOR's shortest float.
      p.outer.push_back({i % 3 == 0 ? std::round(u(rng)) : u(rng), i % 5 == 0 ? 0.5 : u(rng)});
    }
    p.holes = {p.outer, {}};
    const geometry::PolygonSet set = {p, p};
    geometry::Polytope3 poly;
    for (std::size_t i = 0; i < std::min<std::size_t>(n, 3000); ++i) {
      poly.vertices.push_back({u(rng), u(rng), 1.0});
    }
    for (std::size_t f = 0; f < std::min<std::size_t>(n, 300); ++f) {
      poly.faces.push_back(std::vector<int>(f % 40, static_cast<int>(f)));
    }
    Json packed = {{"polygons", internal::EncodePolygonSetPacked(set)},
                   {"polytope", internal::EncodePolytope3Packed(poly, 2.5)},
                   {"stats", {{"n", n}, {std::string(n % 300, 'k'), std::string(n, 's')}}}};
    Json plain = {{"polygons", EncodePolygonSet(set)},
                  {"polytope", EncodePolytope3(poly, 2.5)},
                  {"stats", {{"n", n}, {std::string(n % 300, 'k'), std::string(n, 's')}}}};
    SCOPED_TRACE(n);
    EXPECT_EQ(EncodeDocument(packed, BodyFormat::kJson), EncodeDocument(plain, BodyFormat::kJson));
    EXPECT_EQ(DumpDocument(packed), EncodeDocument(plain, BodyFormat::kJson));
    const std::vector<std::uint8_t> cbor = Json::to_cbor(plain), msgpack = Json::to_msgpack(plain);
    EXPECT_TRUE(EncodeDocument(packed, BodyFormat::kCbor) == std::string(cbor.begin(), cbor.end()));
    EXPECT_TRUE(EncodeDocument(packed, BodyFormat::kMessagePack) ==
                std::string(msgpack.begin(), msgpack.end()));
    EXPECT_TRUE(IsPackedIndexLists(packed["polytope"]["faces"]));
    EXPECT_FALSE(IsPackedPoints(packed["polytope"]["faces"]));
  }
}

TEST(JsonDocument, PointListsArePackedBitIdentically) {
  const std::string text =
      R"({"outer": [[0.1,-2.5e-300],[1.7976931348623157e308,3],[-0.0,5e-324]],
          "holes": [[[1,1],[2,2],[1,2]]], "vertices": [[1,2,3.5],[4,5,6]], "points": [[7,8]]})";
  const Json oracle = Json::parse(text);
  const Json doc = ParseDocument(text);
  for (const char* key : {"outer", "vertices", "points"}) {
    const Json& list = doc[key];
    ASSERT_TRUE(IsPackedPoints(list)) << key;
    ASSERT_EQ(PackedPointCount(list), oracle[key].size()) << key;
    ASSERT_EQ(PackedPointDimension(list), static_cast<int>(oracle[key][0].size())) << key;
    for (std::size_t i = 0; i < PackedPointCount(list); ++i) {
      for (int k = 0; k < PackedPointDimension(list); ++k) {
        const double got = PackedCoordinate(list, i, k), want = oracle[key][i][k].get<double>();
        EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << key << " " << i << " " << k;
        EXPECT_EQ(PackedIsInteger(list, i, k), oracle[key][i][k].is_number_integer());
      }
      EXPECT_EQ(PackedPoint(list, i), oracle[key][i]);
    }
  }
  EXPECT_TRUE(IsPackedPoints(doc["holes"][0]));
  // Lists of mixed or other dimensions, and arrays under other keys, stay parsed.
  for (const char* other : {R"({"outer": [[0,0],[1,0,5]]})", R"({"vertices": [[1,2,3,4]]})",
                            R"({"points": [[1]]})", R"({"faces": [[0,1,2]]})"}) {
    const Json d = ParseDocument(other);
    EXPECT_FALSE(IsPackedPoints(d.begin().value())) << other;
  }
}

TEST(JsonDocument, ParseErrorsAreNlohmanns) {
  for (const char* text : {"", "{", R"({"outer": [[0,0],[1,)", R"({"outer": [[0,0]]]})",
                           R"({"outer": [[1e999,0]]})", "[1,2] x", R"({"outer": [[0,0],[1,0)"}) {
    std::string want, got;
    try {
      const Json j = Json::parse(text);
    } catch (const Json::exception& e) {
      want = e.what();
    }
    try {
      const Json j = ParseDocument(text);
    } catch (const Json::exception& e) {
      got = e.what();
    }
    EXPECT_FALSE(want.empty()) << text;
    EXPECT_EQ(got, want) << text;
  }
}

TEST(JsonDocument, DecodingErrorsNameTheSamePointers) {
  for (const char* text : {
           R"({"outer": [[0,0],[1,0]]})", R"({"outer": [[0,0],[1,0],[1,"x"]]})",
           R"({"outer": [[0,0],[1,0],[1,1,1]]})",
           R"({"outer": [[0,0],[1,0],[1,1]], "holes": [[[0,0],[1]]]})",
           R"({"outer": [[0,0],[1,0],[1,1]], "holes": [5]})",
           R"({"outer": [[0,0],[1,0],[1,1],[2,2],[3,3]]})",  // over the vertex limit below
           R"({"outer": 3})",
           R"({"outer": [[0,0,1],[1,0,1],[1,1,1]]})",  // 3D points in a ring
       }) {
    std::string want, got;
    try {
      (void)DecodePolygon(Json::parse(text), "/a", 4);
    } catch (const Problem& p) {
      want = p.Body();
    }
    try {
      (void)DecodePolygon(ParseDocument(text), "/a", 4);
    } catch (const Problem& p) {
      got = p.Body();
    }
    EXPECT_FALSE(want.empty()) << text;
    EXPECT_EQ(got, want) << text;
  }
  for (const char* text : {R"({"points": [[0,0],[1,0]]})", R"({"points": [[0,0,0],[1,0,1]]})"}) {
    for (bool three : {false, true}) {
      std::string want, got;
      auto decode = [&](const Json& doc) {
        try {
          if (three) {
            (void)DecodePoints3(doc["points"], "/points");
          } else {
            (void)DecodePoints2(doc["points"], "/points");
          }
        } catch (const Problem& p) {
          return p.Body();
        }
        return std::string("ok");
      };
      EXPECT_EQ(decode(ParseDocument(text)), decode(Json::parse(text))) << text << three;
    }
  }
  const std::string ok = R"({"outer": [[0,0],[1,0.5],[1,1]], "holes": []})";
  EXPECT_EQ(DecodePolygon(ParseDocument(ok), "/a", 10).outer,
            DecodePolygon(Json::parse(ok), "/a", 10).outer);
}

#if !defined(__SANITIZE_ADDRESS__)
std::size_t HeapInUse() { return mallinfo2().uordblks; }

// The figure the packing exists for: a ring's memory per vertex.
TEST(JsonDocument, ARingCostsAboutSixteenBytesAVertex) {
  constexpr int kVertices = 200000;
  std::string text = R"({"outer": [)";
  for (int i = 0; i < kVertices; ++i) {
    text.append(i ? ",[" : "[").append(std::to_string(i)).append(".125,");
    text.append(std::to_string(i % 977)).append(".5]");
  }
  text += "]}";
  const std::size_t before = HeapInUse();
  const Json doc = ParseDocument(text);
  const double packed = double(HeapInUse() - before) / kVertices;
  const std::size_t middle = HeapInUse();
  const Json tree = Json::parse(text);
  const double parsed = double(HeapInUse() - middle) / kVertices;
  // 16.25 bytes a vertex, and at most as much again of the buffer's growth.
  EXPECT_LE(packed, 2 * 16.25 + 1) << "nlohmann's tree: " << parsed;
  EXPECT_GT(parsed, 2 * packed);
}
#endif

}  // namespace
}  // namespace cspace::server
