// ReadFraming on raw header blocks: what is refused (with its status code and
// the header named), and the wire length of what is let through.
#include "server/http/framing.h"

#include <gtest/gtest.h>

#include <string>

namespace vt {
namespace {

using namespace std::string_literals;

constexpr size_t kLimit = 16 * 1024;

Framing Read(const std::string& head) { return ReadFraming(head, kLimit); }

void ExpectRefused(const std::string& head, ErrorCode code, const std::string& field) {
  const Framing f = Read(head);
  ASSERT_TRUE(f.refusal.has_value()) << head;
  EXPECT_EQ(f.refusal->code, code) << head;
  EXPECT_EQ(f.refusal->field, field) << head;
}

TEST(Framing, WellFormedRequestsPassWithTheirLength) {
  const std::string get = "GET /api/health HTTP/1.1\r\nHost: a\r\n\r\n";
  Framing f = Read(get + "GET /next");
  EXPECT_FALSE(f.refusal);
  EXPECT_EQ(f.head_bytes, get.size());
  EXPECT_EQ(f.body_bytes, 0u);

  f = Read("GET / HTTP/1.1\r\nContent-Length: 0\r\nUser-Agent: caf\xc3\xa9\t x\r\n\r\n");
  EXPECT_FALSE(f.refusal);

  const std::string post = "POST /api/runs HTTP/1.1\r\ncontent-length:  12 \r\nContent-Type: application/json\r\n\r\n";
  f = Read(post + "{}");
  EXPECT_FALSE(f.refusal);
  EXPECT_EQ(f.head_bytes, post.size());
  EXPECT_EQ(f.body_bytes, 12u);

  // A chunked write is let through to admission, which answers 411.
  f = Read("POST /api/runs HTTP/1.1\r\nTransfer-Encoding: Chunked\r\n\r\n");
  EXPECT_FALSE(f.refusal);
  EXPECT_EQ(f.body_bytes, 0u);
}

TEST(Framing, BodiesOnMethodsThatTakeNoneAreRefused) {
  for (const char* method : {"GET", "HEAD", "DELETE", "OPTIONS", "TRACE", "CONNECT"}) {
    const std::string line = std::string(method) + " /api/health HTTP/1.1\r\n";
    ExpectRefused(line + "Content-Length: 5\r\n\r\n", ErrorCode::kBadRequest, "Content-Length");
    ExpectRefused(line + "Transfer-Encoding: chunked\r\n\r\n", ErrorCode::kBadRequest, "Transfer-Encoding");
  }
}

TEST(Framing, AmbiguousLengthsAreRefused) {
  const std::string post = "POST /api/runs HTTP/1.1\r\n";
  ExpectRefused(post + "Content-Length: 5\r\nTransfer-Encoding: chunked\r\n\r\n", ErrorCode::kBadRequest,
                "Transfer-Encoding");
  ExpectRefused(post + "Transfer-Encoding: chunked\r\nContent-Length: 5\r\n\r\n", ErrorCode::kBadRequest,
                "Transfer-Encoding");
  for (const char* value : {"xchunked", "chunked, identity", "identity", "chunked;x"}) {
    ExpectRefused(post + "Transfer-Encoding: " + value + "\r\n\r\n", ErrorCode::kBadRequest, "Transfer-Encoding");
  }
  ExpectRefused(post + "Transfer-Encoding: chunked\r\nTransfer-Encoding: chunked\r\n\r\n", ErrorCode::kBadRequest,
                "Transfer-Encoding");
  ExpectRefused(post + "Content-Length: 5\r\nContent-Length: 5\r\n\r\n", ErrorCode::kBadRequest, "Content-Length");
  for (const char* value : {"+5", "05", "00", "5, 5", "5 5", "-1", "0x5", "", "1234567890123456789"}) {
    ExpectRefused(post + "Content-Length: " + value + "\r\n\r\n", ErrorCode::kBadRequest, "Content-Length");
  }
}

TEST(Framing, MalformedLinesAreRefused) {
  const std::string get = "GET / HTTP/1.1\r\n";
  ExpectRefused(get + "Transfer-Encoding: identity\r\n chunked\r\n\r\n", ErrorCode::kBadRequest, "");
  ExpectRefused(get + "\tX: y\r\n\r\n", ErrorCode::kBadRequest, "");
  ExpectRefused(get + "Transfer-Encoding : chunked\r\n\r\n", ErrorCode::kBadRequest, "Transfer-Encoding ");
  ExpectRefused(get + "no colon\r\n\r\n", ErrorCode::kBadRequest, "no colon");
  ExpectRefused(get + "Host: a\nX: b\r\n\r\n", ErrorCode::kBadRequest, "");
  ExpectRefused(get + "Host: a\n\n", ErrorCode::kBadRequest, "");
  ExpectRefused(get + "Host: a\rX: b\r\n\r\n", ErrorCode::kBadRequest, "");
  ExpectRefused("GET /\x01 HTTP/1.1\r\n\r\n", ErrorCode::kBadRequest, "");
}

TEST(Framing, ControlBytesInValuesAreRefusedRawOrEncoded) {
  const std::string del = "DELETE /api/runs/1 HTTP/1.1\r\n";
  ExpectRefused(del + "Authorization: Bearer SECRET\0junk\r\n\r\n"s, ErrorCode::kBadRequest, "Authorization");
  ExpectRefused(del + "Authorization: Bearer SECRET%00junk\r\n\r\n", ErrorCode::kBadRequest, "Authorization");
  ExpectRefused(del + "X-A: a%1Fb\r\n\r\n", ErrorCode::kBadRequest, "X-A");
  ExpectRefused(del + "X-A: a\x7f\r\n\r\n", ErrorCode::kBadRequest, "X-A");
  EXPECT_FALSE(Read(del + "Referer: http://a/b%20c%zz%4\r\n\r\n").refusal);
}

TEST(Framing, AnUnendedHeaderBlockIsRefused) {
  ExpectRefused("GET / HTTP/1.1\r\nHost: a\r\n", ErrorCode::kBadRequest, "");
  ExpectRefused("GET / HTTP/1.1\r\nX: " + std::string(kLimit, 'a'), ErrorCode::kHeaderTooLarge, "");
  // The end just past the limit is not looked for.
  ExpectRefused("GET / HTTP/1.1\r\nX: " + std::string(kLimit - 20, 'a') + "\r\n\r\n", ErrorCode::kHeaderTooLarge, "");
}

TEST(Framing, CurrentFramingIsScoped) {
  EXPECT_EQ(CurrentFraming(), nullptr);
  const Framing f = Read("GET / HTTP/1.1\r\n\r\n");
  {
    ScopedFraming scope(f);
    EXPECT_EQ(CurrentFraming(), &f);
  }
  EXPECT_EQ(CurrentFraming(), nullptr);
}

}  // namespace
}  // namespace vt
