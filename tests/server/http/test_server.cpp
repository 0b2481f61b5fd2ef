#include "test_server.h"

#include "server/codec/tuning_json.h"

#include <arpa/inet.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <netinet/in.h>
#include <signal.h>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vt::testing {
namespace {

std::string Base64(const std::string& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? abc[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

/// Every answer the API tests get, one JSON line each, appended to the file
/// $VESSELTUNE_RECORD_RESPONSES names (unset: nothing is kept); the contract
/// test (tests/api/server_tests_validated.mjs) validates them against
/// docs/openapi.yaml.
void Record(const std::string& method, const std::string& target, int status,
            const std::vector<std::pair<std::string, std::string>>& headers, const std::string& body) {
  static const char* path = std::getenv("VESSELTUNE_RECORD_RESPONSES");
  if (path == nullptr || *path == '\0') return;
  static std::mutex mutex;
  json h = json::object();
  for (const auto& [name, value] : headers) {
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    h[lower] = value;
  }
  // A compressed body is kept as base64 (the validator inflates it): its bytes are not text.
  json line = {{"method", method}, {"path", target}, {"status", status}, {"headers", h}, {"body", body}};
  if (h.contains("content-encoding")) line["body_base64"] = Base64(body), line["body"] = "";
  std::lock_guard<std::mutex> lock(mutex);
  std::ofstream out(path, std::ios::app);
  out << line.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
}

}  // namespace

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "vesseltune-server-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

TestServer::TestServer(ServerOptions options, const std::string& db_path) {
  options.host = "127.0.0.1";
  options.port = 0;
  db_path_ = db_path.empty() ? dir_.path() + "/test.db" : db_path;
  options.db_path = db_path_;
  options.access_log = "";
  server_ = std::make_unique<ApiServer>(options, ApiRoutes());
  port_ = server_->Bind();
  thread_ = std::thread([this] { server_->Listen(); });
  if (!server_->WaitUntilReady()) throw std::runtime_error("the test server did not start");
}

TestServer::~TestServer() { Stop(); }

void TestServer::Stop() {
  if (!server_) return;
  server_->Stop();
  thread_.join();
  server_.reset();
}

std::unique_ptr<httplib::Client> TestServer::Client(const std::string& token) const {
  auto client = std::make_unique<httplib::Client>("127.0.0.1", port_);
  client->set_read_timeout(60);
  client->set_write_timeout(60);
  if (!token.empty()) client->set_bearer_token_auth(token.c_str());
  client->set_logger([](const httplib::Request& req, const httplib::Response& res) {
    Record(req.method, req.path, res.status, {res.headers.begin(), res.headers.end()}, res.body);
  });
  return client;
}

RawResponse SendRaw(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    ::close(fd);
    throw std::runtime_error("connect failed");
  }
  size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += static_cast<size_t>(n);
  }
  std::string data;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    data.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  RawResponse out;
  const auto head_end = data.find("\r\n\r\n");
  if (data.rfind("HTTP/1.1 ", 0) != 0 || head_end == std::string::npos) return out;
  out.status = std::atoi(data.c_str() + 9);
  out.headers = data.substr(0, head_end);
  {
    std::vector<std::pair<std::string, std::string>> headers;
    size_t at = out.headers.find("\r\n");
    while (at != std::string::npos && at < out.headers.size()) {
      const size_t next = out.headers.find("\r\n", at + 2);
      const std::string line = out.headers.substr(at + 2, next == std::string::npos ? std::string::npos : next - at - 2);
      const size_t colon = line.find(':');
      const size_t value = line.find_first_not_of(' ', colon + 1);
      if (colon != std::string::npos) headers.emplace_back(line.substr(0, colon), value == std::string::npos ? "" : line.substr(value));
      at = next;
    }
    const std::string first = request.substr(0, request.find("\r\n"));
    const size_t sp1 = first.find(' '), sp2 = first.find(' ', sp1 + 1);
    const std::string method = first.substr(0, sp1);
    const std::string target = sp1 == std::string::npos ? "" : first.substr(sp1 + 1, sp2 - sp1 - 1);
    Record(method, target, out.status, headers, data.substr(head_end + 4));
  }
  for (char& c : out.headers) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  out.body = data.substr(head_end + 4);
  return out;
}

ChildServer::ChildServer(const std::vector<std::string>& args) {
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    std::vector<std::string> all = {VESSELTUNE_EXE, "serve", "--host", "127.0.0.1", "--port", "0", "--access-log", "off"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  ::close(out[1]);
  std::string line;
  char c = 0;
  while (::read(out[0], &c, 1) == 1 && c != '\n') line += c;
  ::close(out[0]);  // later output goes nowhere; the server ignores SIGPIPE
  const auto colon = line.rfind(':');
  if (line.rfind("listening on http://", 0) != 0 || colon == std::string::npos) {
    SignalAndWait(SIGKILL);
    throw std::runtime_error("the child server did not start: '" + line + "'");
  }
  port_ = std::atoi(line.c_str() + colon + 1);
}

ChildServer::~ChildServer() {
  if (pid_ > 0) SignalAndWait(SIGKILL);
}

int ChildServer::SignalAndWait(int sig, double* ms) {
  if (pid_ <= 0) return -1;
  const auto start = std::chrono::steady_clock::now();
  ::kill(pid_, sig);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (ms != nullptr) *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

json ParseJson(const std::string& text) { return json::parse(text); }

db::NewJob StoredJob(const std::string& label) {
  db::NewJob job;
  job.label = label;
  job.spec_json =
      TuningSpecToJson(TuningSpecFromJson({{"controller", "pid"}, {"scenarios", {"paper-case1"}}, {"max_evals", 3}}, ScenarioCatalog()))
          .dump();
  job.status = db::JobStatus::kQueued;
  return job;
}

}  // namespace vt::testing
