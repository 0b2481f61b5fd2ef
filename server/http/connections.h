#pragma once
/// The HTTP server's connections, held so that no client can keep a worker
/// thread while it is slow or idle. cpp-httplib 0.11.4 gives each connection a
/// pool thread for its whole life (slow headers and idle keep-alive included);
/// here the library still parses and answers each request, but a connection
/// only holds a worker while a complete header block is being answered:
///
///   accept (library) -> waiting room (one epoll thread, no worker held)
///     -> headers complete -> a worker: the library reads the body and answers
///     -> waiting room again (keep-alive), or closed.
///
/// The waiting room enforces the per-address and total connection caps, the
/// idle keep-alive timeout, the cap on idle connections, and the deadline of
/// a request's header block; the worker's stream enforces the same deadline
/// on the body. A refusal before the body is read (token, limits) closes the
/// connection so that the unread body is never parsed as a request.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/http/http_lib.h"

namespace vt {

struct ConnectionLimits {
  int workers{4};                ///< threads answering requests
  int stream_workers{4};         ///< extra threads only event streams may hold
  int max_connections{4096};     ///< open connections in all (503 and closed beyond)
  int max_per_address{512};      ///< open connections from one client address
  int max_idle{1024};            ///< idle keep-alive connections kept; beyond, the connection closes after its response
  int request_timeout_ms{10'000};  ///< from a request's first byte to its last body byte
  int keep_alive_ms{3'000};        ///< idle time allowed between two requests
  int write_timeout_ms{5'000};     ///< one send blocked for longer closes the connection
  int max_requests_per_connection{10'000};
};

/// Asks the connection loop to close after the response in progress (a
/// refusal sent before its body was read). Call from a handler or hook.
void CloseConnectionAfterResponse();

class ConnectionServer : public httplib::Server {
 public:
  explicit ConnectionServer(ConnectionLimits limits);
  ~ConnectionServer() override;

  /// The listen backlog: the library listens with 5; Linux takes a new value
  /// from a second listen() on the bound socket. Call after binding.
  void RaiseListenBacklog(int backlog);

  /// Answers the requests on `stream` one after another, as a connection
  /// does, until it ends or asks to close (at most 64): the in-process entry
  /// for the fuzz harness, which hands it memory.
  void ServeStream(httplib::Stream& stream);

  struct Connection;

 private:
  bool process_and_close_socket(socket_t sock) override;

  void Park(std::unique_ptr<Connection> c);
  void Serve(std::unique_ptr<Connection> c);
  void Close(std::unique_ptr<Connection> c);
  void WaitingRoomLoop();
  void Dispatch(std::unique_ptr<Connection> c);
  void StopWaitingRoom();

  class Pool;
  ConnectionLimits limits_;
  std::atomic<int> open_{0};
  std::mutex per_address_mutex_;
  std::map<std::string, int> per_address_;

  int epoll_fd_{-1};
  int wake_fd_{-1};
  std::mutex room_mutex_;
  std::map<int, std::unique_ptr<Connection>> room_;  ///< parked connections by fd
  std::atomic<int> idle_{0};
  std::atomic<bool> room_stopping_{false};
  std::thread room_thread_;
  std::atomic<Pool*> pool_{nullptr};  ///< owned by the library (new_task_queue), lives until listen returns
};

}  // namespace vt
