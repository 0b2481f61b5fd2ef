// libFuzzer target for request framing: the input's bytes, then a well-formed
// victim request, on one stream (the transport's ServeStream over memory, as
// one keep-alive connection from a proxy). Two properties:
//  - the server never starts a request inside what a strict proxy frames as
//    one request (its body included): the request boundaries a proxy sees in
//    the input, up to the first it could not frame, are the only places the
//    server may start reading a request;
//  - a request the server starts where the victim's starts is answered with
//    the victim's answer, and with nothing after it.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/http/connections.h"
#include "server/http/routes/routes.h"
#include "server/http/server.h"

namespace {

const std::string kVictim = "GET /api/fuzz-victim HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nConnection: close\r\n\r\n";
const std::string kVictimBody = R"({"error":{"code":"not_found","field":null,"message":"no route for GET /api/fuzz-victim"}})";

/// The input as the server reads it; the offset at which each request began
/// (the first read after an answer) and each answer written.
class RecordingStream : public httplib::Stream {
 public:
  explicit RecordingStream(std::string in) : in_(std::move(in)) {}
  bool is_readable() const override { return pos_ < in_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* p, size_t n) override {
    if (pos_ >= in_.size()) return 0;
    if (answered_) {
      starts_.push_back(pos_);
      answered_ = false;
    }
    n = std::min(n, in_.size() - pos_);
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* p, size_t n) override {
    // An interim `100 Continue` is part of the request still being read.
    const bool interim = out_.size() == interim_end_ && n >= 13 && std::memcmp(p, "HTTP/1.1 100 ", 13) == 0;
    out_.append(p, n);
    if (interim) {
      interim_end_ = out_.size();
    } else {
      answered_ = true;
      interim_end_ = std::string::npos;
    }
    return static_cast<ssize_t>(n);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 40000; }
  void get_local_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 8080; }
  socket_t socket() const override { return -1; }

  const std::string& out() const { return out_; }
  const std::vector<size_t>& starts() const { return starts_; }

 private:
  std::string in_;
  size_t pos_{0};
  std::string out_;
  std::vector<size_t> starts_{0};
  bool answered_{false};
  size_t interim_end_{0};
};

[[noreturn]] void Fail(const std::string& why, const std::string& in, const std::string& out) {
  std::fprintf(stderr, "fuzz_framing: %s\n--- input (%zu bytes)\n%.3000s\n--- output\n%.3000s\n", why.c_str(),
               in.size(), in.c_str(), out.c_str());
  std::abort();
}

bool IEquals(const std::string& a, const char* b) {
  return a.size() == std::strlen(b) && std::equal(a.begin(), a.end(), b, [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

/// The end of a strictly framed chunked body starting at `at`, or nullopt.
std::optional<size_t> ChunkedEnd(const std::string& s, size_t at) {
  for (;;) {
    const size_t eol = s.find("\r\n", at);
    if (eol == std::string::npos || eol == at || eol - at > 8) return std::nullopt;
    size_t size = 0;
    for (size_t i = at; i < eol; ++i) {
      const char c = s[i];
      if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
      size = size * 16 + static_cast<size_t>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (c | 32) - 'a' + 10);
    }
    at = eol + 2;
    if (size == 0) return s.compare(at, 2, "\r\n") == 0 ? std::optional<size_t>(at + 2) : std::nullopt;
    if (at + size + 2 > s.size() || s.compare(at + size, 2, "\r\n") != 0) return std::nullopt;
    at += size + 2;
  }
}

/// Where a strict proxy sees requests begin in `s`, up to the first request
/// it cannot frame (which it would refuse rather than pass on). The last
/// element is the end of the last request it frames.
std::vector<size_t> ProxyBoundaries(const std::string& s) {
  std::vector<size_t> out{0};
  size_t at = 0;
  while (at < s.size()) {
    const size_t end = s.find("\r\n\r\n", at);
    if (end == std::string::npos) break;
    const std::string head = s.substr(at, end + 2 - at);
    // Every line ends with CRLF and holds no other CR or LF.
    bool clean = true;
    for (size_t i = 0; i < head.size(); ++i) {
      if ((head[i] == '\n' && (i == 0 || head[i - 1] != '\r')) ||
          (head[i] == '\r' && (i + 1 >= head.size() || head[i + 1] != '\n'))) {
        clean = false;
      }
    }
    if (!clean) break;
    int lengths = 0, encodings = 0;
    std::string length, encoding;
    bool framed = true;
    size_t line = head.find("\r\n") + 2;
    while (line < head.size()) {
      const size_t eol = head.find("\r\n", line);
      const std::string text = head.substr(line, eol - line);
      line = eol + 2;
      const size_t colon = text.find(':');
      if (colon == std::string::npos || colon == 0 || text[0] == ' ' || text[0] == '\t' ||
          text.find_first_of(" \t") < colon || text.find('\0') != std::string::npos) {
        framed = false;
        break;
      }
      std::string value = text.substr(colon + 1);
      value.erase(0, value.find_first_not_of(" \t"));
      value.erase(value.find_last_not_of(" \t") + 1);
      if (IEquals(text.substr(0, colon), "Content-Length")) ++lengths, length = value;
      if (IEquals(text.substr(0, colon), "Transfer-Encoding")) ++encodings, encoding = value;
    }
    if (!framed || lengths > 1 || encodings > 1 || (lengths && encodings)) break;
    size_t next = end + 4;
    if (encodings) {
      if (!IEquals(encoding, "chunked")) break;
      const auto body_end = ChunkedEnd(s, next);
      if (!body_end) break;
      next = *body_end;
    } else if (lengths) {
      if (length.empty() || length.size() > 9 || length.find_first_not_of("0123456789") != std::string::npos) break;
      next += std::stoul(length);
      if (next > s.size()) break;
    }
    out.push_back(next);
    at = next;
  }
  return out;
}

struct Fixture {
  std::unique_ptr<vt::ApiServer> server;

  Fixture() {
    char tmpl[] = "/tmp/vesseltune-fuzz-framing-XXXXXX";
    const std::string dir = mkdtemp(tmpl);
    vt::ServerOptions o;
    o.db_path = dir + "/fuzz.db";
    o.port = 0;
    o.access_log = "";
    o.max_steps = 2000;
    o.max_queued_jobs = 1000;
    server = std::make_unique<vt::ApiServer>(o, vt::ApiRoutes());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Fixture* fixture = new Fixture();  // lives for the process: the server is reused across inputs
  const std::string attacker(reinterpret_cast<const char*>(data), size);
  const std::string in = attacker + kVictim;
  RecordingStream stream(in);
  fixture->server->transport().ServeStream(stream);
  fixture->server->context().jobs.InterruptAll();

  const std::vector<size_t> proxy = ProxyBoundaries(in);
  for (size_t start : stream.starts()) {
    if (start < proxy.back() && !std::binary_search(proxy.begin(), proxy.end(), start)) {
      Fail("the server began a request at byte " + std::to_string(start) +
               ", inside a request a proxy passes on whole (a smuggled request)",
           in, stream.out());
    }
  }
  const auto& starts = stream.starts();
  if (std::find(starts.begin(), starts.end(), attacker.size()) != starts.end()) {
    // The victim's request was read as a request: its answer ends the output.
    const std::string& out = stream.out();
    const size_t at = out.rfind("HTTP/1.1 ");
    if (at == std::string::npos || out.compare(at, 13, "HTTP/1.1 404 ") != 0 ||
        out.size() < kVictimBody.size() || out.compare(out.size() - kVictimBody.size(), kVictimBody.size(), kVictimBody) != 0) {
      Fail("the victim's request did not get the victim's answer, last", in, out);
    }
  }
  return 0;
}
