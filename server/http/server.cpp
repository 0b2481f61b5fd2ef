#include "server/http/server.h"

#include <sys/socket.h>

#include <chrono>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "server/http/http_lib.h"

#include <nlohmann/json.hpp>

#include "db/errors.h"
#include "db/integrity.h"
#include "engine/config_error.h"
#include "server/http/admission.h"
#include "server/http/connections.h"
#include "server/http/errors.h"
#include "server/http/framing.h"
#include "server/http/request.h"
#include "server/jobs/job_error.h"
#include "server/store/scenario_storage.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

/// Per HTTP thread: the request in progress (cpp-httplib calls the pre-routing
/// hook, the handler and the logger on the same thread, in that order).
struct RequestTrace {
  std::chrono::steady_clock::time_point start;
  const char* route{"unmatched"};
  bool active{false};
};
thread_local RequestTrace t_trace;

/// One JSON object per line on stderr, like the access log: a request's path
/// can hold any byte, and a newline in it must not start a line of its own.
void LogServerError(const Request& req, const std::string& what) {
  const nlohmann::ordered_json line = {{"level", "error"}, {"method", req.method}, {"path", req.path}, {"error", what}};
  std::cerr << line.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n" << std::flush;
}

std::string DefaultMessage(int status, const Request& req, size_t body_limit) {
  switch (status) {
    case 404: return "no route for " + req.method + " " + req.path;
    case 413: return "the body is over the limit of " + std::to_string(body_limit) + " bytes";
    case 400: return "the request could not be parsed";
    case 414: return "the request line is over 8 KiB";
    case 416: return "the Range header cannot be parsed";
    default: return "HTTP error " + std::to_string(status);
  }
}

ErrorCode JobErrorCode(JobError::Kind kind) {
  switch (kind) {
    case JobError::Kind::kNotFound: return ErrorCode::kNotFound;
    case JobError::Kind::kConflict: return ErrorCode::kConflict;
    case JobError::Kind::kUnavailable: return ErrorCode::kUnavailable;
  }
  return ErrorCode::kInternal;
}

/// Runs a handler so that nothing it throws escapes: every error becomes its
/// status and the one error body; anything unexpected is a logged 500.
void Dispatch(ApiContext& ctx, const Route& route, const Request& req, Response& res) {
  t_trace.route = route.pattern;
  try {
    route.handler(ctx, req, res);
  } catch (const ApiError& e) {
    SendError(res, e.code(), e.what(), e.field());
  } catch (const ConfigError& e) {
    SendError(res, ErrorCode::kInvalidField, e.message(), e.field());
  } catch (const JobError& e) {
    SendError(res, JobErrorCode(e.kind()), e.what(), e.field());
  } catch (const db::FieldError& e) {
    SendError(res, ErrorCode::kBadRequest, e.message(), e.field());
  } catch (const db::Error& e) {
    LogServerError(req, std::string("database: ") + e.what());
    if (db::IsCorruption(e.code())) {
      // Retrying cannot help a damaged file: say so, here and in /api/health.
      ctx.db_corrupt = true;
      SendError(res, ErrorCode::kDatabaseCorrupt, kDatabaseCorruptMessage);
      return;
    }
    SendError(res, ErrorCode::kUnavailable, "the database is busy or failed; retry later");
  } catch (const nlohmann::json::exception& e) {
    // A JSON value of the wrong type or out of range where a handler reads one.
    SendError(res, ErrorCode::kInvalidField, std::string("a value of the body is invalid: ") + e.what());
  } catch (const std::out_of_range& e) {
    SendError(res, ErrorCode::kBadRequest, "a number is out of range");
  } catch (const std::invalid_argument& e) {
    SendError(res, ErrorCode::kBadRequest, "a value cannot be parsed");
  } catch (const std::exception& e) {
    LogServerError(req, e.what());
    SendError(res, ErrorCode::kInternal, "internal error (logged on the server)");
  }
}

void MethodNotAllowed(const std::string& allow, const Request& req, Response& res) {
  t_trace.route = "method_not_allowed";
  res.set_header("Allow", allow);
  SendError(res, ErrorCode::kMethodNotAllowed, req.method + " is not allowed here (allowed: " + allow + ")");
}

void ValidateOptions(const ServerOptions& o) {
  if (o.port < 0 || o.port > 65535) throw ConfigError("--port", "must be in [0, 65535]");
  if (o.threads < 2 || o.threads > 1024) throw ConfigError("--threads", "must be in [2, 1024]");
  if (o.body_limit < 1024 || o.body_limit > (size_t{1} << 30)) throw ConfigError("--body-limit", "must be in [1 KiB, 1 GiB]");
  if (o.max_steps < 1 || o.max_steps > kMaxSteps) {
    throw ConfigError("--max-steps", "must be in [1, " + std::to_string(kMaxSteps) + "]");
  }
  if (o.max_streams < 1 || o.max_streams > 256) throw ConfigError("--max-streams", "must be in [1, 256]");
  if (o.request_timeout_seconds < 1 || o.request_timeout_seconds > 300) {
    throw ConfigError("--request-timeout", "must be in [1, 300] seconds");
  }
  if (o.max_connections < 16 || o.max_connections > 100'000) {
    throw ConfigError("--max-connections", "must be in [16, 100000]");
  }
  if (o.max_connections_per_address < 1 || o.max_connections_per_address > o.max_connections) {
    throw ConfigError("--max-connections-per-address", "must be in [1, --max-connections]");
  }
  if (o.max_downloads < 1 || o.max_downloads > 256) throw ConfigError("--max-downloads", "must be in [1, 256]");
  if (o.job_workers < 1 || o.job_workers > 64) throw ConfigError("--job-workers", "must be in [1, 64]");
}

ServerOptions Validated(ServerOptions o) {
  ValidateOptions(o);
  return o;
}

ConnectionLimits LimitsOf(const ServerOptions& o) {
  ConnectionLimits l;
  l.workers = o.threads;
  // Event streams hold a thread each for their whole life: they get threads
  // of their own (the stream slots cap them), so requests keep o.threads.
  l.stream_workers = o.max_streams;
  l.max_connections = o.max_connections;
  l.max_per_address = o.max_connections_per_address;
  l.max_idle = o.max_connections / 2;
  l.request_timeout_ms = o.request_timeout_seconds * 1000;
  l.keep_alive_ms = o.keep_alive_seconds * 1000;
  return l;
}

}  // namespace

ApiContext::ApiContext(ServerOptions o)
    : options(Validated(std::move(o))),
      step_budget(options.max_steps),
      db(options.db_path, WithRunText(options.db_options)),
      scenarios(StoredScenarioLookup([this]() -> db::Database& { return db.Get(); })),
      jobs(options.job_workers, options.max_queued_jobs),
      streams(options.max_streams),
      downloads(options.max_downloads),
      memory(options.max_memory != 0 ? options.max_memory : DefaultMemoryBudget()),
      access_log(options.access_log) {
  if (!options.web_dir.empty()) web = std::make_unique<StaticFiles>(options.web_dir);
  // Opens this thread's connection: the migration runs and a bad file fails here, before binding.
  db::Database& database = db.Get();
  // A damaged file still serves what can be read, and says it is damaged
  // (health, database_corrupt answers) instead of failing at random later.
  const std::vector<std::string> problems = db::CheckIntegrity(database.connection(), false);
  if (!problems.empty()) {
    db_corrupt = true;
    const nlohmann::json line = {{"level", "error"},
                                 {"error", "the database is damaged (PRAGMA quick_check): " + problems.front()},
                                 {"problems", problems.size()}};
    std::cerr << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n" << std::flush;
  }
  try {
    database.RecoverInterruptedJobs();
    // Jobs still queued were queued by a server that is gone (only the server
    // queues): they become interrupted too, so they can be resumed or cancelled.
    db::JobQuery queued;
    queued.status = db::JobStatus::kQueued;
    queued.limit = db::kMaxPageSize;
    const db::JobStatus from[] = {db::JobStatus::kQueued};
    for (const db::JobRow& job : database.ListJobs(queued).items) {
      database.SetJobStatus(job.id, db::JobStatus::kInterrupted, from);
    }
  } catch (const db::Error& e) {
    if (!db_corrupt || !db::IsCorruption(e.code())) throw;  // the jobs' pages are among the damaged ones
  }
  metrics.memory = [this] { return std::pair<size_t, size_t>(memory.in_use(), memory.limit()); };
  metrics.runs_stored = [this] { return static_cast<long>(db.Get().CountRuns()); };
  metrics.jobs_by_state = [this] {
    std::map<std::string, long> out;
    for (const auto& [state, n] : db.Get().CountJobsByStatus()) out[state] = static_cast<long>(n);
    return out;
  };
  metrics.downloads_in_progress = [this] { return static_cast<long>(downloads.open()); };
  metrics.event_streams_open = [this] { return static_cast<long>(streams.open()); };
}

ApiServer::ApiServer(ServerOptions options, RouteTable routes)
    : options_(options), routes_(std::move(routes)), context_(std::make_unique<ApiContext>(std::move(options))),
      http_(std::make_unique<ConnectionServer>(LimitsOf(options_))) {
  http_->set_payload_max_length(options_.body_limit);
  http_->set_tcp_nodelay(true);
  InstallHooks();
  RegisterRoutes();
}

ApiServer::~ApiServer() {
  Stop();
  context_->jobs.Shutdown();
}

void ApiServer::RegisterRoutes() {
  ApiContext* ctx = context_.get();
  std::map<std::string, std::set<std::string>> methods_by_regex;
  std::vector<std::string> regex_order;
  for (const Route& r : routes_.routes) {
    auto handler = [ctx, &r](const Request& req, Response& res) { Dispatch(*ctx, r, req, res); };
    const std::string method = r.method;
    if (method == "GET") http_->Get(r.regex, handler);
    else if (method == "POST") http_->Post(r.regex, handler);
    else if (method == "PATCH") http_->Patch(r.regex, handler);
    else if (method == "DELETE") http_->Delete(r.regex, handler);
    else if (method == "PUT") http_->Put(r.regex, handler);
    if (!methods_by_regex.count(r.regex)) regex_order.push_back(r.regex);
    methods_by_regex[r.regex].insert(method);
  }
  // A known path with another method is 405 with Allow, not 404.
  for (const std::string& regex : regex_order) {
    const std::set<std::string>& have = methods_by_regex[regex];
    std::string allow;
    for (const std::string& m : have) allow += (allow.empty() ? "" : ", ") + m;
    auto not_allowed = [allow](const Request& req, Response& res) { MethodNotAllowed(allow, req, res); };
    if (!have.count("GET")) http_->Get(regex, not_allowed);
    if (!have.count("POST")) http_->Post(regex, not_allowed);
    if (!have.count("DELETE")) http_->Delete(regex, not_allowed);
    if (!have.count("PATCH")) http_->Patch(regex, not_allowed);
    if (!have.count("PUT")) http_->Put(regex, not_allowed);
  }
  const Route* fallback = &routes_.fallback;
  http_->Get(fallback->regex, [ctx, fallback](const Request& req, Response& res) { Dispatch(*ctx, *fallback, req, res); });
}

namespace {

/// Debian's libcpp-httplib 0.11.4 compresses with brotli at quality 11 whenever
/// the client accepts it, as every browser does: 6.4 s for a 1.4 MB series
/// where gzip takes 0.5 s (docs/dashboard.md). The library has no setting for
/// it, so "br" is taken out of Accept-Encoding before the library reads it and
/// responses fall back to gzip. The request is the library's own non-const
/// object, only handed to the hook as const.
void DropBrotli(Request& req) {
  for (auto [it, end] = req.headers.equal_range("Accept-Encoding"); it != end; ++it) {
    std::string kept;
    std::stringstream tokens(it->second);
    for (std::string token; std::getline(tokens, token, ',');) {
      const size_t start = token.find_first_not_of(' ');
      if (start == std::string::npos || token.compare(start, 2, "br") == 0) continue;
      kept += (kept.empty() ? "" : ", ") + token.substr(start);
    }
    it->second = kept;
  }
}

/// The request's metrics and access-log line (the logger hook runs on the
/// request's thread, after the answer).
void LogRequest(ApiContext& ctx, const Request& req, const Response& res) {
  using namespace std::chrono;
  const double seconds = t_trace.active ? duration<double>(steady_clock::now() - t_trace.start).count() : 0.0;
  const char* route = t_trace.active ? t_trace.route : "unparsed";
  t_trace.active = false;
  ctx.metrics.CountRequest(req.method, route, res.status, seconds);
  ctx.access_log.Write({req.method, req.path, route, res.status, seconds * 1e3, res.body.size()});
}

}  // namespace

void ApiServer::InstallHooks() {
  ApiContext* ctx = context_.get();
  // The library runs the hooks below outside its own try block (and the
  // pre-routing hook before the body is read): each is its own barrier, so
  // nothing a request holds can end the process.
  const AdmissionRules rules{ctx->options.token, ctx->options.body_limit, ctx->options.allowed_hosts};
  http_->set_pre_routing_handler([rules](const Request& req, Response& res) {
    t_trace = {std::chrono::steady_clock::now(), "unmatched", true};
    try {
      // The request is the library's own non-const object, only handed to the hook as const.
      Request& mutable_req = const_cast<Request&>(req);
      DropBrotli(mutable_req);
      if (AdmitRequest(rules, mutable_req, res)) return httplib::Server::HandlerResponse::Unhandled;
      t_trace.route = "refused";
    } catch (const std::exception& e) {
      LogServerError(req, e.what());
      SendError(res, ErrorCode::kInternal, "internal error (logged on the server)");
    }
    return httplib::Server::HandlerResponse::Handled;
  });
  // The library sends `100 Continue` before routing, so before the hook above:
  // the same admission decides first, and a refused client gets the refusal
  // (and the close) instead of an invitation to send its body.
  http_->set_expect_100_continue_handler([rules](const Request& req, Response& res) {
    try {
      Request copy = req;  // admission adjusts the request; the hook runs it again on the original
      if (AdmitRequest(rules, copy, res)) return 100;
    } catch (const std::exception& e) {
      LogServerError(req, e.what());
      SendError(res, ErrorCode::kInternal, "internal error (logged on the server)");
    }
    return res.status;
  });
  // Responses the library makes itself (404 without a route, 413, 400) get the
  // same JSON error body as ours; bodies already set are left alone.
  // The library's own statuses (414, 416, 400, 404 without a route) keep
  // their code; SendError would set the status of the error code, which for a
  // status without its own code is not the same.
  http_->set_error_handler(httplib::Server::HandlerWithResponse([ctx](const Request& req, Response& res) {
    // An error answer is never cut into the ranges a client asked for.
    const_cast<Request&>(req).ranges.clear();
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    // The library answers these (400, 414, 416) before reading a body: the
    // connection closes, and says so, so that a proxy does not send the next
    // request after the unread bytes (the transport closes it in any case).
    if (const Framing* framing = CurrentFraming(); framing != nullptr && (framing->refusal || framing->body_bytes > 0)) {
      res.set_header("Connection", "close");
      CloseConnectionAfterResponse();
    }
    const int status = res.status;
    try {
      SendError(res, CodeForStatus(status), DefaultMessage(status, req, ctx->options.body_limit));
    } catch (const std::exception&) {
      res.set_content(R"({"error":{"code":"internal","message":"internal error","field":null}})", "application/json");
    }
    res.status = status;
    return httplib::Server::HandlerResponse::Handled;
  }));
  http_->set_exception_handler([](const Request& req, Response& res, std::exception_ptr) {
    LogServerError(req, "uncaught exception");
    SendError(res, ErrorCode::kInternal, "internal error (logged on the server)");
  });
  // httplib's default sets SO_REUSEPORT, so a second server on a taken port
  // binds too and the kernel splits the clients between the two. SO_REUSEADDR
  // alone still allows a restart while old connections sit in TIME_WAIT.
  http_->set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  http_->set_logger([ctx](const Request& req, const Response& res) {
    try {
      LogRequest(*ctx, req, res);
    } catch (const std::exception&) {
      // The answer is already sent; a log line that cannot be made is dropped.
    }
  });
}

int ApiServer::Bind() {
  const std::string where = options_.host + ":" + std::to_string(options_.port);
  if (options_.port == 0) {
    port_ = http_->bind_to_any_port(options_.host);
  } else {
    port_ = http_->bind_to_port(options_.host, options_.port) ? options_.port : -1;
  }
  if (port_ <= 0) throw ConfigError("--port", "cannot listen on " + where + " (in use, or not an address of this host)");
  http_->RaiseListenBacklog(1024);
  return port_;
}

void ApiServer::Listen() {
  // listening_ before the check, stopping before Stop() reads listening_
  // (both seq_cst): a Stop() racing with this either makes Listen() return
  // here or waits in Stop() until httplib's loop runs, then stops it.
  listening_ = true;
  if (!context_->stopping) http_->listen_after_bind();
  listening_ = false;
  // No HTTP thread is left: let the running jobs record their interruption.
  context_->jobs.Shutdown();
}

bool ApiServer::WaitUntilReady(int timeout_ms) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!http_->is_running()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

void ApiServer::Stop() {
  context_->stopping = true;
  context_->jobs.InterruptAll();
  // httplib's stop() is a no-op until its accept loop runs: wait for it while
  // Listen() is starting, so a stop right after start is not lost.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (listening_ && !http_->is_running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  http_->stop();
}

}  // namespace vt
