// vesseltune serve: the HTTP/JSON API and the dashboard; vesseltune health:
// the probe the Docker HEALTHCHECK runs (exit 0 when /api/health says ok).
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <pthread.h>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

#include "server/http/http_lib.h"

#include "server/cli/commands.h"
#include "server/cli/args.h"
#include "server/cli/common.h"
#include "server/cli/server_url.h"
#include "server/cli/transport_error.h"
#include "db/database.h"
#include "engine/config_error.h"
#include "server/http/admission.h"
#include "server/http/memory_budget.h"
#include "server/http/routes/routes.h"
#include "server/http/server.h"
#include "server/codec/json_io.h"

namespace vt {
namespace {

/// A stop that takes longer than this is a bug; the process exits anyway so
/// that an orchestrator's grace period (docker: 10 s) is never needed.
constexpr int kStopDeadlineMs = 4500;

std::vector<OptionSpec> ServeOptions() {
  return {
      {"host", true, false, "address to listen on (0.0.0.0 for every interface)", "127.0.0.1"},
      {"port", true, false, "TCP port (0 = any free port, printed on stdout)", "8080"},
      {"db", true, false, "SQLite database file (created if missing)",
       std::string("$VESSELTUNE_DB, else ") + db::kDefaultPath},
      {"web", true, false, "folder of the dashboard's static files", "none"},
      {"threads", true, false, "threads answering requests (event streams have threads of their own)",
       "4 per core, at least 8: " + std::to_string(DefaultThreads()) + " on this machine"},
      {"token", true, false, "bearer token required for writes", "$VESSELTUNE_TOKEN; none: open"},
      {"body-limit", true, false, "largest request body in bytes", "1048576"},
      {"max-steps", true, false, "step budget T/h of one POST /api/runs simulation", "1000000"},
      {"max-streams", true, false, "concurrent event streams, each on a thread of its own, 503 beyond", "8"},
      {"max-downloads", true, false,
       "CSV and large series downloads streaming at once, each on a request thread, 503 beyond", "4"},
      {"max-memory", true, false,
       "memory budget of simulations in progress, bytes or 512M/2G; a run or comparison beyond it is 503",
       "half the cgroup's memory.max if set, else half the RAM"},
      {"job-workers", true, false, "tuning jobs run at once", "1"},
      {"keep-alive", true, false, "seconds an idle keep-alive connection stays open", "3"},
      {"request-timeout", true, false, "seconds for a request's headers and body to arrive, else 408", "10"},
      {"max-connections", true, false, "open connections in all; beyond, the oldest idle one closes, else 503", "2048"},
      {"max-connections-per-address", true, false, "open connections from one client address; beyond, its oldest idle one closes, else 503", "512"},
      {"allowed-hosts", true, false, "Host names served besides IP literals and localhost, comma-separated; * for any",
       "none"},
      {"access-log", true, false, "access log: - for stderr, a file, or 'off'", "-"},
  };
}

ServerOptions ServerOptionsFromArgs(const Args& args) {
  ServerOptions o;
  o.host = args.Get("host", o.host);
  const long port = args.GetInteger("port", o.port);
  if (port < 0 || port > 65535) throw ConfigError("--port", "must be in [0, 65535]");
  o.port = static_cast<int>(port);
  o.db_path = db::ResolveDatabasePath(args.Get("db"));
  o.web_dir = args.Get("web");
  o.threads = static_cast<int>(args.GetInteger("threads", o.threads));
  o.token = TokenFromArgs(args);
  const long body_limit = args.GetInteger("body-limit", static_cast<long>(o.body_limit));
  if (body_limit < 1) throw ConfigError("--body-limit", "must be positive");
  o.body_limit = static_cast<size_t>(body_limit);
  o.max_steps = args.GetInteger("max-steps", o.max_steps);
  o.max_streams = static_cast<int>(args.GetInteger("max-streams", o.max_streams));
  o.max_downloads = static_cast<int>(args.GetInteger("max-downloads", o.max_downloads));
  if (args.Has("max-memory")) o.max_memory = ParseByteSize(args.Get("max-memory"), "--max-memory");
  o.job_workers = static_cast<int>(args.GetInteger("job-workers", o.job_workers));
  o.keep_alive_seconds = static_cast<int>(args.GetInteger("keep-alive", o.keep_alive_seconds));
  if (o.keep_alive_seconds < 1 || o.keep_alive_seconds > 60) throw ConfigError("--keep-alive", "must be in [1, 60]");
  o.request_timeout_seconds = static_cast<int>(args.GetInteger("request-timeout", o.request_timeout_seconds));
  o.max_connections = static_cast<int>(args.GetInteger("max-connections", o.max_connections));
  o.max_connections_per_address =
      static_cast<int>(args.GetInteger("max-connections-per-address", o.max_connections_per_address));
  o.allowed_hosts = ParseAllowedHosts(args.Get("allowed-hosts"));
  const std::string log = args.Get("access-log", "-");
  o.access_log = log == "off" ? "" : log;
  return o;
}

int RunServe(const Args& args) {
  const ServerOptions options = ServerOptionsFromArgs(args);
  // Every connection is a descriptor: the soft limit (often 1024) goes up to
  // the hard one so that --max-connections can be reached.
  rlimit files{};
  if (getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
    files.rlim_cur = files.rlim_max;
    setrlimit(RLIMIT_NOFILE, &files);
  }

  // SIGTERM/SIGINT are taken by one thread with sigwait: blocked here before
  // any other thread exists, so every thread inherits the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  ApiServer server(options, ApiRoutes());
  const int port = server.Bind();
  std::cerr << "vesseltune serve: database " << options.db_path << (options.web_dir.empty() ? "" : ", dashboard ")
            << options.web_dir << ", " << options.threads << " threads" << (options.token.empty() ? "" : ", token set")
            << "\n";
  std::cout << "listening on http://" << options.host << ":" << port << std::endl;

  std::thread signal_thread([&server, stop_signals] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    if (server.context().stopping) return;  // woken by the main thread: already stopped
    std::cerr << "vesseltune serve: " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << ", stopping\n";
    std::thread([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(kStopDeadlineMs));
      std::cerr << "vesseltune serve: stop took over " << kStopDeadlineMs << " ms, exiting anyway\n";
      std::_Exit(1);
    }).detach();
    server.Stop();
  });
  server.Listen();
  if (!server.context().stopping) {
    server.Stop();
    pthread_kill(signal_thread.native_handle(), SIGTERM);
  }
  signal_thread.join();
  std::cerr << "vesseltune serve: stopped\n";
  return 0;  // the server's destructor joins the job workers and closes the database
}

int RunHealth(const Args& args) {
  const std::string url = args.Get("url", "http://127.0.0.1:8080");
  const long timeout = args.GetInteger("timeout", 5);
  if (timeout < 1 || timeout > 300) throw ConfigError("--timeout", "must be in [1, 300] seconds");
  const ServerUrl parsed = ParseServerUrl(url, "--url");
  httplib::Client client(parsed.origin);
  if (!client.is_valid()) throw ConfigError("--url", "not a server address: '" + url + "'");
  client.set_connection_timeout(static_cast<time_t>(timeout));
  client.set_read_timeout(static_cast<time_t>(timeout));
  const auto res = client.Get(HealthPath(parsed));
  if (!res) {
    std::cerr << "vesseltune health: " << url << " did not answer: " << TransportErrorReason(res.error()) << "\n";
    return 1;
  }
  const json body = json::parse(res->body, nullptr, false);
  const bool ok = res->status == 200 && body.is_object() && body.value("status", "") == "ok";
  std::cout << res->body << "\n";
  if (!ok) std::cerr << "vesseltune health: " << url << " answered " << res->status << "\n";
  return ok ? 0 : 1;
}

}  // namespace

Command ServeCommand() {
  return {"serve",
          "serve the HTTP/JSON API and the dashboard",
          "serve [options]",
          "Serves the HTTP/JSON API (docs/api.md) and the dashboard until SIGTERM or SIGINT.",
          ServeOptions(),
          {"vesseltune serve --host 127.0.0.1 --port 8080 --db data/vesseltune.db --web web"},
          false,
          RunServe};
}

Command HealthCommand() {
  return {"health",
          "probe a server's /api/health (exit 0 when ok)",
          "health [--url URL] [--timeout S]",
          "Exits 0 when the server's /api/health answers status ok (a HEALTHCHECK probe); prints its body.",
          {
              {"url", true, false, "the server", "http://127.0.0.1:8080"},
              {"timeout", true, false, "seconds to wait for the answer", "5"},
          },
          {"vesseltune health --url http://127.0.0.1:8080"},
          false,
          RunHealth};
}

}  // namespace vt
