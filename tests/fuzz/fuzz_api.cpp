// libFuzzer target over the whole HTTP stack in process: each input becomes
// one request that the server parses, routes and answers exactly as on a
// socket (the transport's ServeStream over memory). The answer must not be a
// 5xx, and every 4xx must carry the documented error body with the code of
// its status. FUZZ_ENTRY picks which bytes the input is (see CMakeLists.txt).
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "db/cursor.h"
#include "db/errors.h"
#include "server/http/connections.h"
#include "server/http/routes/routes.h"
#include "server/http/server.h"

namespace {

/// The request as the server reads it from memory; what it writes is kept.
class MemoryStream : public httplib::Stream {
 public:
  explicit MemoryStream(std::string in) : in_(std::move(in)) {}
  bool is_readable() const override { return pos_ < in_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* p, size_t n) override {
    if (pos_ >= in_.size()) return 0;
    n = std::min(n, in_.size() - pos_);
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* p, size_t n) override {
    out_.append(p, n);
    return static_cast<ssize_t>(n);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 40000; }
  void get_local_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 8080; }
  socket_t socket() const override { return -1; }
  const std::string& out() const { return out_; }

 private:
  std::string in_;
  size_t pos_{0};
  std::string out_;
};

[[noreturn]] void Fail(const std::string& why, const std::string& request, const std::string& response) {
  std::fprintf(stderr, "fuzz_api: %s\n--- request (%zu bytes)\n%.2000s\n--- response\n%.2000s\n", why.c_str(),
               request.size(), request.c_str(), response.c_str());
  std::abort();
}

const char* CodeOfStatus(int status) {
  switch (status) {
    case 400: return "malformed_json|bad_request";
    case 401: return "unauthorized";
    case 403: return "forbidden";
    case 404: return "not_found";
    case 405: return "method_not_allowed";
    case 408: return "request_timeout";
    case 409: return "conflict";
    case 411: return "length_required";
    case 413: return "payload_too_large";
    case 414: return "uri_too_long";
    case 415: return "unsupported_media_type";
    case 416: return "range_not_satisfiable";
    case 422: return "invalid_field";
    case 431: return "header_too_large";
    default: return "";
  }
}

/// Every answer on the stream (a keep-alive input may hold several requests).
void CheckAnswers(const std::string& request, const std::string& out) {
  size_t at = 0;
  while (at < out.size()) {
    if (out.compare(at, 9, "HTTP/1.1 ") != 0) {
      // After a HEAD answer (a Content-Length and no body) the next one cannot
      // be framed without parsing the requests: only the first must be.
      if (at == 0) Fail("not an HTTP response", request, out.substr(at));
      return;
    }
    const int status = std::atoi(out.c_str() + at + 9);
    const size_t head_end = out.find("\r\n\r\n", at);
    if (head_end == std::string::npos) Fail("no end of headers", request, out.substr(at));
    const std::string head = out.substr(at, head_end - at);
    if (status >= 500) Fail("status " + std::to_string(status), request, out.substr(at));
    size_t length = 0;
    const size_t cl = head.find("\r\nContent-Length: ");
    if (cl != std::string::npos) length = std::strtoull(head.c_str() + cl + 18, nullptr, 10);
    const bool chunked = head.find("\r\nTransfer-Encoding: chunked") != std::string::npos;
    const std::string body = chunked ? std::string() : out.substr(head_end + 4, length);
    const bool head_request = request.compare(0, 5, "HEAD ") == 0;
    // The library takes a line's first four letters "HEAD" as the method
    // whatever follows them ("HEAD\r\n" too, on the first line or a later
    // one), and answers it without its body: nothing follows the head, or the
    // next answer starts where that body would. The answers cannot be framed
    // further without parsing the requests.
    const bool head_somewhere = request.compare(0, 4, "HEAD") == 0 || request.find("\nHEAD") != std::string::npos;
    if (head_somewhere &&
        (head_end + 4 == out.size() || out.compare(head_end + 4, 9, "HTTP/1.1 ") == 0)) {
      return;
    }
    if (status >= 400 && !head_request) {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(body);  // throws on invalid UTF-8 too
      } catch (const std::exception& e) {
        Fail(std::string("error body is not JSON: ") + e.what(), request, out.substr(at));
      }
      const std::string codes = CodeOfStatus(status);
      if (!j.is_object() || !j.contains("error") || !j["error"].is_object() || j["error"].size() != 3 ||
          !j["error"]["code"].is_string() || !j["error"]["message"].is_string() ||
          !(j["error"]["field"].is_null() || j["error"]["field"].is_string()) ||
          ("|" + codes + "|").find("|" + j["error"]["code"].get<std::string>() + "|") == std::string::npos) {
        Fail("not the documented error body for " + std::to_string(status), request, out.substr(at));
      }
    }
    if (chunked || head_request) return;  // a stream, or a HEAD answer: the last one checked
    at = head_end + 4 + length;
  }
}

std::string PercentEncode(const uint8_t* data, size_t size) {
  static const char* hex = "0123456789ABCDEF";
  std::string s;
  for (size_t i = 0; i < size; ++i) {
    const uint8_t c = data[i];
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      s += static_cast<char>(c);
    } else {
      s += '%';
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  return s;
}

std::string JsonRequest(const char* method, const std::string& path, const std::string& body) {
  return std::string(method) + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nContent-Type: application/json\r\n" +
         "Content-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
}

std::string Get(const std::string& target) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nConnection: close\r\n\r\n";
}

/// The request FUZZ_ENTRY makes of the input.
std::string RequestOf(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string entry = FUZZ_ENTRY;
  if (entry == "http") return bytes;
  if (entry == "run") return JsonRequest("POST", "/api/runs", bytes);
  if (entry == "compare") return JsonRequest("POST", "/api/compare", bytes);
  if (entry == "tuning") return JsonRequest("POST", "/api/tunings", bytes);
  if (entry == "patch") return JsonRequest("PATCH", "/api/runs/1", bytes);
  if (entry == "stored_scenario") return JsonRequest("POST", "/api/scenarios", bytes);
  if (entry == "scenario") {
    return JsonRequest("POST", "/api/runs", R"({"controller":"pid","scenario":)" + bytes + "}");
  }
  if (entry == "query") {
    // The first byte picks the listing; the rest is the query string as sent.
    static const char* paths[] = {"/api/runs?", "/api/tunings?", "/api/runs/1/series?", "/api/tunings/1/evaluations?",
                                  "/api/runs/1.csv?", "/api/scenarios?"};
    const char* path = paths[size == 0 ? 0 : data[0] % 6];
    return Get(path + (size == 0 ? std::string() : bytes.substr(1)));
  }
  if (entry == "cursor") {
    static const char* sorts[] = {"", "&sort=itae_sum", "&sort=-id", "&sort=created", "&sort=-itae_psi"};
    const char* sort = sorts[size == 0 ? 0 : data[0] % 5];
    const std::string cursor = size == 0 ? std::string() : PercentEncode(data + 1, size - 1);
    if (size > 1) {
      // The decoder alone: a field error or a cursor, never anything else.
      try {
        (void)db::DecodeCursor(bytes.substr(1), "-created");
      } catch (const db::FieldError&) {
      }
    }
    return Get("/api/runs?cursor=" + cursor + sort);
  }
  std::fprintf(stderr, "fuzz_api: unknown FUZZ_ENTRY %s\n", FUZZ_ENTRY);
  std::abort();
}

struct Fixture {
  std::string dir;
  std::unique_ptr<vt::ApiServer> server;

  Fixture() {
    char tmpl[] = "/tmp/vesseltune-fuzz-XXXXXX";
    dir = mkdtemp(tmpl);
    vt::ServerOptions o;
    o.db_path = dir + "/fuzz.db";
    o.port = 0;
    o.access_log = "";
    o.max_steps = 2000;  // every accepted simulation stays fast
    o.max_queued_jobs = 1000;
    server = std::make_unique<vt::ApiServer>(o, vt::ApiRoutes());
    // One run to PATCH and read: id 1.
    MemoryStream s(JsonRequest("POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"T":2}})"));
    server->transport().ServeStream(s);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Fixture* fixture = new Fixture();  // lives for the process: the server is reused across inputs
  const std::string request = RequestOf(data, size);
  MemoryStream stream(request);
  fixture->server->transport().ServeStream(stream);
  CheckAnswers(request, stream.out());
  // A tuning job a spec started must not outlive its input.
  fixture->server->context().jobs.InterruptAll();
  return 0;
}
