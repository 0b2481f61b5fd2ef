#include "server/http/framing.h"

#include <cctype>

namespace vt {
namespace {

thread_local const Framing* t_current = nullptr;

bool IsTokenChar(unsigned char c) {
  return std::isalnum(c) || std::string_view("!#$%&'*+-.^_`|~").find(static_cast<char>(c)) != std::string_view::npos;
}

/// A byte no header value or request line may hold: controls other than tab.
bool IsControl(unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7f; }

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// True when `text` holds a control byte, raw or as %XX (the library
/// percent-decodes header values, so `%00` reaches a handler as a NUL).
bool HoldsControl(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (IsControl(c)) return true;
    if (c == '%' && i + 2 < text.size() && HexValue(text[i + 1]) >= 0 && HexValue(text[i + 2]) >= 0 &&
        IsControl(static_cast<unsigned char>(HexValue(text[i + 1]) * 16 + HexValue(text[i + 2])))) {
      return true;
    }
  }
  return false;
}

bool SameName(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

std::string_view TrimSpaceAndTab(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// `0`, or 1 to 18 digits without a leading zero (no sign, no list, no spaces inside).
std::optional<uint64_t> ParseLength(std::string_view text) {
  if (text.empty() || text.size() > 18 || (text.size() > 1 && text[0] == '0')) return std::nullopt;
  uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<uint64_t>(c - '0');
  }
  return v;
}

bool TakesBody(std::string_view method) { return method == "POST" || method == "PUT" || method == "PATCH"; }

Framing Refused(ErrorCode code, std::string message, std::string field = "") {
  Framing f;
  f.refusal = FramingRefusal{code, std::move(message), std::move(field)};
  return f;
}

}  // namespace

Framing ReadFraming(std::string_view pending, size_t max_head_bytes) {
  const size_t end = pending.substr(0, max_head_bytes).find("\r\n\r\n");
  if (end == std::string_view::npos) {
    // No blank line within the limit: a block over it, or one that ends with
    // a bare LF (which the library would read on past), or none at all.
    if (pending.size() >= max_head_bytes) {
      return Refused(ErrorCode::kHeaderTooLarge,
                     "the header block is over " + std::to_string(max_head_bytes / 1024) + " KiB");
    }
    if (pending.find("\n\n") != std::string_view::npos || pending.find("\n\r\n") != std::string_view::npos) {
      return Refused(ErrorCode::kBadRequest, "request lines must end with CRLF");
    }
    return Refused(ErrorCode::kBadRequest, "the header block has no end");
  }
  const std::string_view head = pending.substr(0, end + 2);  // every line with its CRLF
  Framing framing;
  framing.head_bytes = end + 4;

  size_t line_start = 0;
  std::string_view method;
  int lengths = 0, encodings = 0;
  std::string_view encoding;
  while (line_start < head.size()) {
    const size_t lf = head.find('\n', line_start);
    if (lf == std::string_view::npos || lf == line_start || head[lf - 1] != '\r') {
      return Refused(ErrorCode::kBadRequest, "request lines must end with CRLF");
    }
    const std::string_view line = head.substr(line_start, lf - 1 - line_start);
    const bool request_line = line_start == 0;
    line_start = lf + 1;
    if (line.find('\r') != std::string_view::npos) {
      return Refused(ErrorCode::kBadRequest, "a bare CR in the request head");
    }
    if (request_line) {
      if (HoldsControl(line)) return Refused(ErrorCode::kBadRequest, "the request line holds a control byte");
      method = line.substr(0, line.find(' '));
      continue;
    }
    if (line.empty() || line[0] == ' ' || line[0] == '\t') {
      return Refused(ErrorCode::kBadRequest, "folded header lines (obs-fold) are refused");
    }
    const size_t colon = line.find(':');
    const std::string_view name = line.substr(0, colon);
    bool token = colon != std::string_view::npos && !name.empty();
    for (char c : name) token = token && IsTokenChar(static_cast<unsigned char>(c));
    if (!token) {
      return Refused(ErrorCode::kBadRequest, "not a header line (a token, then ':' at once)",
                     std::string(name.substr(0, 64)));
    }
    const std::string_view value = TrimSpaceAndTab(line.substr(colon + 1));
    if (HoldsControl(value)) {
      return Refused(ErrorCode::kBadRequest, "the header value holds a control byte", std::string(name));
    }
    if (SameName(name, "Content-Length")) {
      const auto length = ParseLength(value);
      if (++lengths > 1) return Refused(ErrorCode::kBadRequest, "more than one Content-Length", "Content-Length");
      if (!length) {
        return Refused(ErrorCode::kBadRequest, "Content-Length must be 0 or digits without a leading zero",
                       "Content-Length");
      }
      framing.body_bytes = *length;
    } else if (SameName(name, "Transfer-Encoding")) {
      ++encodings;
      encoding = value;
    }
  }

  if (encodings > 0) {
    if (lengths > 0) {
      return Refused(ErrorCode::kBadRequest, "Content-Length and Transfer-Encoding together", "Transfer-Encoding");
    }
    if (encodings > 1 || !SameName(encoding, "chunked")) {
      return Refused(ErrorCode::kBadRequest, "the only Transfer-Encoding understood is one 'chunked'",
                     "Transfer-Encoding");
    }
  }
  if (!TakesBody(method) && (encodings > 0 || framing.body_bytes > 0)) {
    return Refused(ErrorCode::kBadRequest, std::string(method.substr(0, 16)) + " takes no request body",
                   encodings > 0 ? "Transfer-Encoding" : "Content-Length");
  }
  return framing;
}

const Framing* CurrentFraming() { return t_current; }

ScopedFraming::ScopedFraming(const Framing& framing) : previous_(t_current) { t_current = &framing; }
ScopedFraming::~ScopedFraming() { t_current = previous_; }

}  // namespace vt
