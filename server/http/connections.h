#pragma once
/// The HTTP server's connections, held so that no client can keep a worker
/// thread while it is slow or idle. cpp-httplib 0.11.4 gives each connection a
/// pool thread for its whole life (slow headers and idle keep-alive included);
/// here the library still parses and answers each request, but a connection
/// only holds a worker while a complete header block is being answered:
///
///   accept (library) -> waiting room (one epoll thread, no worker held)
///     -> headers complete -> a worker: the library reads the body and answers
///     -> the rest of an answer the client does not read yet is written by
///        the waiting room -> waiting room again (keep-alive), or closed.
///
/// The waiting room enforces the per-address and total connection caps, the
/// idle keep-alive timeout, the cap on idle connections, the size and the
/// deadline of a request's header block (414, 431, 408 without a worker);
/// the worker's stream enforces the same deadline on the body. A cap reached
/// closes the oldest idle connection (of the address holding the most idle
/// ones) rather than refuse a newcomer. A refusal before the body is read
/// (token, limits) closes the connection so that the unread body is never
/// parsed as a request.
///
/// Why answers are finished by the room: the library writes a response from
/// its handler's thread through Stream::write and has no way to suspend it,
/// so a client that does not read would hold that worker for the write
/// timeout. The stream sends what the socket takes and keeps the rest in the
/// connection's outbox (bounded per connection and in all); the room sends it
/// as the socket drains (epoll EPOLLOUT). Beyond the bounds the worker waits
/// as before, each send up to the write timeout. An answer the client does
/// not read is then made at full speed: while answers past 1 MiB are being
/// made, a request that finds no free thread gets one more (at most
/// `workers` more), so cheap requests never wait for large answers.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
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
  int max_connections{4096};     ///< open connections in all (beyond: an idle one closes, else 503 and closed)
  int max_per_address{512};      ///< open connections from one client address (likewise, its own idle ones)
  int max_idle{1024};            ///< idle connections kept; beyond, the oldest of the address holding the most closes
  int request_timeout_ms{10'000};  ///< from a request's first byte to its last body byte
  int keep_alive_ms{3'000};        ///< idle time allowed between two requests
  int write_timeout_ms{5'000};     ///< one send blocked for longer closes the connection
  int max_requests_per_connection{10'000};
  size_t max_outbox_per_connection{32u << 20};  ///< answer bytes one connection may leave to the room
  size_t max_outbox_total{256u << 20};          ///< answer bytes all connections may leave to the room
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
  void AfterResponse(std::unique_ptr<Connection> c);
  void Refuse(std::unique_ptr<Connection> c, int status);
  void Drain(std::unique_ptr<Connection> c);
  void Close(std::unique_ptr<Connection> c);
  void WaitingRoomLoop();
  void OnReadable(std::unique_ptr<Connection> c);
  void OnWritable(std::unique_ptr<Connection> c);
  void Dispatch(std::unique_ptr<Connection> c);
  void StopWaitingRoom();

  // The idle connections by address, oldest first (room_mutex_ held).
  void AddIdleLocked(Connection& c);
  void RemoveIdleLocked(Connection& c);
  std::unique_ptr<Connection> TakeLocked(int fd);
  /// Takes the oldest idle connection of `address`, or with an empty address
  /// of the address holding the most idle ones; null when none is idle.
  std::unique_ptr<Connection> EvictIdleLocked(const std::string& address);
  bool EvictIdle(const std::string& address);

  class Pool;
  ConnectionLimits limits_;
  std::atomic<int> open_{0};
  std::mutex per_address_mutex_;
  std::map<std::string, int> per_address_;

  int epoll_fd_{-1};
  int wake_fd_{-1};
  std::mutex room_mutex_;
  std::map<int, std::unique_ptr<Connection>> room_;  ///< parked connections by fd
  std::map<std::string, std::map<uint64_t, int>> idle_by_address_;  ///< fds by the order they became idle
  uint64_t idle_order_{0};
  std::atomic<int> idle_{0};
  std::atomic<size_t> outbox_bytes_{0};  ///< answer bytes held for the room to send
  std::atomic<int> large_answers_{0};    ///< answers past 1 MiB being made now
  std::atomic<bool> room_stopping_{false};
  std::thread room_thread_;
  std::atomic<Pool*> pool_{nullptr};  ///< owned by the library (new_task_queue), lives until listen returns
};

}  // namespace vt
