#pragma once
/// The HTTP transport of `vesseltune serve` over cpp-httplib 0.11.4: serves
/// the route table it is given (ApiRoutes() in server/http/routes/routes.h),
/// with the token check, the error mapping, /metrics counters, the access log
/// and the worker pool for tuning jobs.
///
/// Lifecycle: construct (opens the database, marks jobs left `running` as
/// `interrupted`), Bind() (port 0 = any free port; the socket listens from
/// here on, so clients may connect at once), Listen() on some thread, Stop()
/// from any thread (a signal handler thread in `serve`): no new connections,
/// running jobs interrupted with their evaluations kept, streams ended,
/// workers joined; then Listen() returns and the destructor closes the database.
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>

#include "db/database.h"
#include "server/http/context.h"
#include "server/http/route.h"

namespace vt {

class ConnectionServer;

class ApiServer {
 public:
  /// Throws ConfigError naming the option (--web, --threads, ...) or a db error.
  ApiServer(ServerOptions options, RouteTable routes);
  ~ApiServer();
  ApiServer(const ApiServer&) = delete;
  ApiServer& operator=(const ApiServer&) = delete;

  /// Binds options.host:options.port; returns the bound port. Throws on failure.
  int Bind();
  /// Serves until Stop(). Call after Bind().
  void Listen();
  /// Blocks until Listen() accepts connections (or `timeout_ms` passed).
  bool WaitUntilReady(int timeout_ms = 5000) const;
  /// Idempotent and thread-safe.
  void Stop();

  int port() const { return port_; }
  ApiContext& context() { return *context_; }
  /// The transport: requests can be answered from any stream (the fuzz harness).
  ConnectionServer& transport() { return *http_; }

 private:
  void RegisterRoutes();
  void InstallHooks();

  ServerOptions options_;
  RouteTable routes_;
  std::unique_ptr<ApiContext> context_;
  std::unique_ptr<ConnectionServer> http_;
  std::atomic<bool> listening_{false};
  int port_{-1};
};

}  // namespace vt
