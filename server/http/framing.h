#pragma once
/// A request's framing read from its raw header block, before cpp-httplib
/// parses it. The library's parser is lenient where a proxy in front may read
/// the same bytes differently (it skips lines without CRLF and folded lines,
/// percent-decodes header values, takes `+5` and `0005` as lengths, reads the
/// first of two Content-Lengths, a C string up to a NUL, and no body at all on
/// GET, HEAD, OPTIONS, CONNECT and TRACE): every such disagreement is a way to
/// smuggle a request (RFC 9112 6.1, 6.3, 11.2). So the block is held to the
/// strict grammar and anything ambiguous is refused with 400, which closes the
/// connection:
///   - every line ends with CRLF; no folded (obs-fold) line; a field name is a
///     token immediately followed by ':';
///   - no control byte (other than tab) in the request line or in a header
///     value, also not percent-encoded (%00..%1F, %7F);
///   - at most one Content-Length, `0` or digits without a leading zero;
///   - Transfer-Encoding: not with Content-Length, not twice, nothing but
///     `chunked` (bodies are never chunked here: admission answers a chunked
///     write 411 and closes);
///   - a body (Content-Length > 0, or any Transfer-Encoding) only on POST, PUT
///     and PATCH: every other method takes none.
/// The verdict also gives the request's length on the wire (head + body), so
/// that the connection is closed whenever a request is answered without its
/// body having been read: unread bytes never become the next request.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "server/codec/error_json.h"

namespace vt {

struct FramingRefusal {
  ErrorCode code;
  std::string message;
  std::string field;  ///< the header at fault; empty for the request line
};

struct Framing {
  size_t head_bytes{0};   ///< the request line and headers up to the blank line's end
  uint64_t body_bytes{0};  ///< Content-Length (0 without one)
  std::optional<FramingRefusal> refusal;
};

/// The framing of the request at the start of `pending`, which holds its whole
/// header block (or `max_head_bytes` without its end: refused with 431).
Framing ReadFraming(std::string_view pending, size_t max_head_bytes);

/// The framing of the request being answered on this thread, for admission
/// (the pre-routing hook and the 100-continue gate): nullptr outside a request.
const Framing* CurrentFraming();

/// Sets CurrentFraming() for this thread while in scope.
class ScopedFraming {
 public:
  explicit ScopedFraming(const Framing& framing);
  ~ScopedFraming();
  ScopedFraming(const ScopedFraming&) = delete;
  ScopedFraming& operator=(const ScopedFraming&) = delete;

 private:
  const Framing* previous_;
};

}  // namespace vt
