#pragma once
/// Test helpers: a server in this process on a free loopback port with a
/// database in a fresh temp folder (started in the constructor, stopped at
/// scope exit, as cpp-httplib's own tests do), a client for it, raw requests
/// for paths a client library would tidy up, and a child `vesseltune serve`.
#include <memory>
#include <string>
#include <thread>

#include "db/database.h"
#include "server/http/http_lib.h"
#include "server/http/routes/routes.h"
#include "server/http/server.h"
#include "server/codec/json_io.h"

namespace vt::testing {

/// A fresh folder under the temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

class TestServer {
 public:
  /// host, port, db_path and access_log of `options` are set here; the
  /// database is `db_path` when given (to restart on the same file), else a fresh one.
  explicit TestServer(ServerOptions options = {}, const std::string& db_path = "");
  ~TestServer();

  int port() const { return port_; }
  ApiContext& context() { return server_->context(); }
  const std::string& db_path() const { return db_path_; }
  /// A client with generous timeouts; `token` set as the bearer when non-empty.
  std::unique_ptr<httplib::Client> Client(const std::string& token = "") const;
  void Stop();

 private:
  TempDir dir_;
  std::string db_path_;
  std::unique_ptr<ApiServer> server_;
  std::thread thread_;
  int port_{0};
};

struct RawResponse {
  int status{0};
  std::string headers;  ///< the header block, lower-cased names
  std::string body;
};

/// Sends `request` bytes as they are (no normalisation) and reads until the
/// server closes (the request should say Connection: close).
RawResponse SendRaw(int port, const std::string& request);

/// Runs `vesseltune serve --host 127.0.0.1 --port 0 ARGS...` and reads the
/// bound port from its first stdout line.
class ChildServer {
 public:
  explicit ChildServer(const std::vector<std::string>& args);
  ~ChildServer();
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  /// Sends the signal and waits; returns the exit status (or 128 + signal) and
  /// the milliseconds it took.
  int SignalAndWait(int sig, double* ms = nullptr);

 private:
  pid_t pid_{-1};
  int port_{0};
};

json ParseJson(const std::string& text);

/// A queued job row as the server creates it (its spec with every field filled
/// in), for tests that put jobs straight into the database.
db::NewJob StoredJob(const std::string& label = "");

}  // namespace vt::testing
