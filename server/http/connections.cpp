#include "server/http/connections.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "server/http/framing.h"

namespace vt {

using Clock = std::chrono::steady_clock;

namespace {

/// A header block longer than this goes to the library anyway, which answers
/// 414 (request line over 8 KiB) or 400 (too many or too long header lines).
constexpr size_t kMaxHeaderBytes = 16 * 1024;
/// How long a refused connection's unread body is drained before the close, so
/// that the client reads the refusal instead of a reset.
constexpr auto kDrainTime = std::chrono::milliseconds(500);

thread_local bool t_close_after_response = false;

bool HeaderComplete(const std::string& buffer) {
  return buffer.find("\r\n\r\n") != std::string::npos || buffer.find("\n\n") != std::string::npos;
}

/// Best effort, never blocks: the answer to a connection refused before any
/// worker takes it (caps, deadline). The body is the API's error body.
void SendRefusal(int fd, int status, const char* reason, const char* code, const char* message) {
  const std::string body =
      std::string(R"({"error":{"code":")") + code + R"(","message":")" + message + R"(","field":null}})";
  const std::string text = "HTTP/1.1 " + std::to_string(status) + " " + reason +
                           "\r\nContent-Type: application/json\r\nConnection: close\r\nContent-Length: " +
                           std::to_string(body.size()) + "\r\n\r\n" + body;
  (void)::send(fd, text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
}

int RemainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : static_cast<int>(left);
}

bool WaitFor(int fd, short events, int timeout_ms) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int n = ::poll(&p, 1, timeout_ms);
    if (n < 0 && errno == EINTR) continue;
    return n > 0 && (p.revents & (events | POLLHUP | POLLERR)) != 0;
  }
}

void Endpoint(const sockaddr_storage& addr, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    inet_ntop(AF_INET, &a->sin_addr, text, sizeof(text));
    port = ntohs(a->sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof(text));
    port = ntohs(a->sin6_port);
  }
  ip = text;
}

}  // namespace

void CloseConnectionAfterResponse() { t_close_after_response = true; }

struct ConnectionServer::Connection {
  int fd{-1};
  std::string remote_ip, local_ip;
  int remote_port{0}, local_port{0};
  std::string buffer;            ///< bytes read from the socket that the library has not consumed
  size_t consumed{0};
  bool request_started{false};   ///< a byte of the next request arrived
  bool draining{false};          ///< refused: reading and dropping until EOF or the drain deadline
  bool registered{false};        ///< known to the epoll set
  Clock::time_point deadline;    ///< request: its whole-request deadline; idle: when it closes
  int served{0};
};

namespace {

/// The library's view of one request on a connection: buffered bytes first,
/// then the socket, every wait bounded by the request's deadline (reads) or
/// the write timeout (each send).
class ConnectionStream : public httplib::Stream {
 public:
  ConnectionStream(ConnectionServer::Connection& c, Clock::time_point deadline, int write_timeout_ms)
      : c_(c), deadline_(deadline), write_timeout_ms_(write_timeout_ms) {}

  bool failed() const { return failed_; }
  /// Bytes the library has read of this request (buffered or from the socket).
  uint64_t bytes_read() const { return bytes_read_; }

  bool is_readable() const override {
    return c_.consumed < c_.buffer.size() || WaitFor(c_.fd, POLLIN, RemainingMs(deadline_));
  }
  bool is_writable() const override { return WaitFor(c_.fd, POLLOUT, write_timeout_ms_); }

  ssize_t read(char* ptr, size_t size) override {
    if (c_.consumed < c_.buffer.size()) {
      const size_t n = std::min(size, c_.buffer.size() - c_.consumed);
      std::memcpy(ptr, c_.buffer.data() + c_.consumed, n);
      c_.consumed += n;
      bytes_read_ += n;
      return static_cast<ssize_t>(n);
    }
    for (;;) {
      const ssize_t n = ::recv(c_.fd, ptr, size, MSG_DONTWAIT);
      if (n > 0) bytes_read_ += static_cast<uint64_t>(n);
      if (n >= 0) return n;
      if (errno == EINTR) continue;
      if ((errno != EAGAIN && errno != EWOULDBLOCK) || !WaitFor(c_.fd, POLLIN, RemainingMs(deadline_))) {
        failed_ = true;
        return -1;
      }
    }
  }

  ssize_t write(const char* ptr, size_t size) override {
    for (;;) {
      const ssize_t n = ::send(c_.fd, ptr, size, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n >= 0) return n;
      if (errno == EINTR) continue;
      if ((errno != EAGAIN && errno != EWOULDBLOCK) || !WaitFor(c_.fd, POLLOUT, write_timeout_ms_)) {
        failed_ = true;
        return -1;
      }
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = c_.remote_ip;
    port = c_.remote_port;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = c_.local_ip;
    port = c_.local_port;
  }
  socket_t socket() const override { return c_.fd; }

 private:
  ConnectionServer::Connection& c_;
  Clock::time_point deadline_;
  int write_timeout_ms_;
  bool failed_{false};
  uint64_t bytes_read_{0};
};

}  // namespace

/// The library's task queue: a fixed set of threads and a FIFO. Its tasks are
/// short (an accept handed to the waiting room, or one request answered).
class ConnectionServer::Pool : public httplib::TaskQueue {
 public:
  Pool(ConnectionServer* owner, int threads) : owner_(owner) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { Run(); });
  }

  void enqueue(std::function<void()> fn) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back(std::move(fn));
    }
    ready_.notify_one();
  }

  void shutdown() override {
    owner_->StopWaitingRoom();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    ready_.notify_all();
    for (std::thread& t : threads_) t.join();
    threads_.clear();
    owner_->pool_ = nullptr;  // the library deletes this queue next
  }

 private:
  void Run() {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  ConnectionServer* owner_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  bool stopping_{false};
};

ConnectionServer::ConnectionServer(ConnectionLimits limits) : limits_(limits) {
  epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.fd = wake_fd_;
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &ev);
  new_task_queue = [this] {
    Pool* pool = new Pool(this, limits_.workers + limits_.stream_workers);
    pool_ = pool;
    return pool;
  };
  room_thread_ = std::thread([this] { WaitingRoomLoop(); });
}

ConnectionServer::~ConnectionServer() {
  StopWaitingRoom();
  ::close(epoll_fd_);
  ::close(wake_fd_);
}

void ConnectionServer::RaiseListenBacklog(int backlog) {
  const socket_t sock = svr_sock_;
  if (sock != INVALID_SOCKET) ::listen(sock, backlog);
}

bool ConnectionServer::process_and_close_socket(socket_t sock) {
  auto c = std::make_unique<Connection>();
  c->fd = sock;
  ::fcntl(sock, F_SETFL, ::fcntl(sock, F_GETFL) | O_NONBLOCK);
  sockaddr_storage addr{};
  socklen_t len = sizeof(addr);
  if (::getpeername(sock, reinterpret_cast<sockaddr*>(&addr), &len) == 0) Endpoint(addr, c->remote_ip, c->remote_port);
  len = sizeof(addr);
  if (::getsockname(sock, reinterpret_cast<sockaddr*>(&addr), &len) == 0) Endpoint(addr, c->local_ip, c->local_port);

  const int open = ++open_;
  int from_address = 0;
  {
    std::lock_guard<std::mutex> lock(per_address_mutex_);
    from_address = ++per_address_[c->remote_ip];
  }
  if (open > limits_.max_connections || from_address > limits_.max_per_address) {
    SendRefusal(sock, 503, "Service Unavailable", "unavailable",
                open > limits_.max_connections ? "too many open connections; retry later"
                                               : "too many open connections from this address; retry later");
    c->draining = true;
  }
  c->deadline = Clock::now() + std::chrono::milliseconds(c->draining ? limits_.keep_alive_ms : limits_.request_timeout_ms);
  if (c->draining) {
    ::shutdown(sock, SHUT_WR);
    c->deadline = Clock::now() + kDrainTime;
  }
  Park(std::move(c));
  return true;
}

void ConnectionServer::Park(std::unique_ptr<Connection> c) {
  if (!c->draining && c->consumed < c->buffer.size() && HeaderComplete(c->buffer.substr(c->consumed))) {
    Dispatch(std::move(c));
    return;
  }
  std::lock_guard<std::mutex> lock(room_mutex_);
  if (room_stopping_) {
    Close(std::move(c));
    return;
  }
  const bool idle = !c->request_started && !c->draining;
  if (idle && idle_.load() >= limits_.max_idle) {
    Close(std::move(c));
    return;
  }
  if (idle) ++idle_;
  const int fd = c->fd;
  epoll_event ev{};
  ev.events = EPOLLIN | EPOLLRDHUP | EPOLLONESHOT;
  ev.data.fd = fd;
  const bool registered = c->registered;
  c->registered = true;
  room_[fd] = std::move(c);
  ::epoll_ctl(epoll_fd_, registered ? EPOLL_CTL_MOD : EPOLL_CTL_ADD, fd, &ev);
}

void ConnectionServer::Dispatch(std::unique_ptr<Connection> c) {
  Pool* pool = pool_;
  if (pool == nullptr) {
    Close(std::move(c));
    return;
  }
  // std::function needs a copyable callable: the connection travels as a raw
  // pointer and is owned again at once by the task.
  Connection* raw = c.release();
  pool->enqueue([this, raw] { Serve(std::unique_ptr<Connection>(raw)); });
}

void ConnectionServer::Serve(std::unique_ptr<Connection> c) {
  if (!c->request_started) {
    c->request_started = true;
    c->deadline = Clock::now() + std::chrono::milliseconds(limits_.request_timeout_ms);
  }
  const bool last = c->served + 1 >= limits_.max_requests_per_connection || room_stopping_;
  ConnectionStream stream(*c, c->deadline, limits_.write_timeout_ms);
  bool connection_closed = false;
  t_close_after_response = false;
  const Framing framing = ReadFraming(std::string_view(c->buffer).substr(c->consumed), kMaxHeaderBytes);
  bool ok = false;
  {
    ScopedFraming current(framing);
    ok = process_request(stream, last, connection_closed, nullptr);
  }
  ++c->served;
  // Answered without its body read whole (a refusal, or an error the library
  // answers before reading it): what is left of it must not be the next request.
  if (stream.bytes_read() != framing.head_bytes + framing.body_bytes) t_close_after_response = true;
  if (!ok || connection_closed || last || stream.failed() || t_close_after_response) {
    if (t_close_after_response && !stream.failed()) {
      // A refusal sent before its body was read: drain the body so that the
      // client reads the answer, then close.
      ::shutdown(c->fd, SHUT_WR);
      c->draining = true;
      c->buffer.clear();
      c->consumed = 0;
      c->deadline = Clock::now() + kDrainTime;
      Park(std::move(c));
      return;
    }
    Close(std::move(c));
    return;
  }
  c->buffer.erase(0, c->consumed);
  c->consumed = 0;
  c->request_started = !c->buffer.empty();
  c->deadline = Clock::now() + std::chrono::milliseconds(c->request_started ? limits_.request_timeout_ms
                                                                             : limits_.keep_alive_ms);
  Park(std::move(c));
}

namespace {

/// ServeStream's view of its stream: the header block read ahead (as the
/// waiting room does for a socket) so that its framing is judged first, and a
/// count of the bytes the library then reads of the request.
class ReadAheadStream : public httplib::Stream {
 public:
  explicit ReadAheadStream(httplib::Stream& inner) : inner_(inner) {}

  /// Reads up to a header block's end, `limit` bytes, or EOF, and not a byte
  /// further (what follows is read by the library as the request says); the
  /// pending bytes. The count of bytes read restarts.
  std::string_view ReadHead(size_t limit) {
    buffer_.erase(0, consumed_);
    consumed_ = 0;
    bytes_read_ = 0;
    if (HeaderComplete(buffer_)) return buffer_;
    while (buffer_.size() < limit) {
      char byte = 0;
      if (inner_.read(&byte, 1) != 1) break;
      buffer_ += byte;
      if (byte == '\n' && HeaderComplete(buffer_.substr(buffer_.size() < 4 ? 0 : buffer_.size() - 4))) break;
    }
    return buffer_;
  }
  uint64_t bytes_read() const { return bytes_read_; }

  bool is_readable() const override { return consumed_ < buffer_.size() || inner_.is_readable(); }
  bool is_writable() const override { return inner_.is_writable(); }
  ssize_t read(char* ptr, size_t size) override {
    ssize_t n = 0;
    if (consumed_ < buffer_.size()) {
      n = static_cast<ssize_t>(std::min(size, buffer_.size() - consumed_));
      std::memcpy(ptr, buffer_.data() + consumed_, static_cast<size_t>(n));
      consumed_ += static_cast<size_t>(n);
    } else {
      n = inner_.read(ptr, size);
    }
    if (n > 0) bytes_read_ += static_cast<uint64_t>(n);
    return n;
  }
  ssize_t write(const char* ptr, size_t size) override { return inner_.write(ptr, size); }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { inner_.get_remote_ip_and_port(ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { inner_.get_local_ip_and_port(ip, port); }
  socket_t socket() const override { return inner_.socket(); }

 private:
  httplib::Stream& inner_;
  std::string buffer_;
  size_t consumed_{0};
  uint64_t bytes_read_{0};
};

}  // namespace

void ConnectionServer::ServeStream(httplib::Stream& stream) {
  ReadAheadStream ahead(stream);
  for (int i = 0; i < 64 && ahead.is_readable(); ++i) {
    bool connection_closed = false;
    t_close_after_response = false;
    const Framing framing = ReadFraming(ahead.ReadHead(kMaxHeaderBytes), kMaxHeaderBytes);
    bool ok = false;
    {
      ScopedFraming current(framing);
      ok = process_request(ahead, false, connection_closed, nullptr);
    }
    if (!ok || connection_closed || t_close_after_response ||
        ahead.bytes_read() != framing.head_bytes + framing.body_bytes) {
      return;
    }
  }
}

void ConnectionServer::Close(std::unique_ptr<Connection> c) {
  ::close(c->fd);
  --open_;
  std::lock_guard<std::mutex> lock(per_address_mutex_);
  auto it = per_address_.find(c->remote_ip);
  if (it != per_address_.end() && --it->second <= 0) per_address_.erase(it);
}

void ConnectionServer::WaitingRoomLoop() {
  std::vector<epoll_event> events(256);
  char chunk[16 * 1024];
  auto next_scan = Clock::now();
  while (!room_stopping_) {
    const int n = ::epoll_wait(epoll_fd_, events.data(), static_cast<int>(events.size()), 50);
    for (int i = 0; i < n; ++i) {
      const int fd = events[i].data.fd;
      if (fd == wake_fd_) {
        uint64_t drop = 0;
        (void)::read(wake_fd_, &drop, sizeof(drop));
        continue;
      }
      std::unique_ptr<Connection> c;
      {
        std::lock_guard<std::mutex> lock(room_mutex_);
        auto it = room_.find(fd);
        if (it == room_.end()) continue;
        c = std::move(it->second);
        room_.erase(it);
        if (!c->request_started && !c->draining) --idle_;
      }
      bool eof = false;
      for (;;) {
        const ssize_t got = ::recv(fd, chunk, sizeof(chunk), MSG_DONTWAIT);
        if (got > 0) {
          if (c->draining) continue;
          if (!c->request_started) {
            c->request_started = true;
            c->deadline = Clock::now() + std::chrono::milliseconds(limits_.request_timeout_ms);
          }
          c->buffer.append(chunk, static_cast<size_t>(got));
          if (c->buffer.size() - c->consumed >= kMaxHeaderBytes) break;
          continue;
        }
        if (got < 0 && errno == EINTR) continue;
        eof = got == 0 || (errno != EAGAIN && errno != EWOULDBLOCK);
        break;
      }
      const std::string pending = c->buffer.substr(c->consumed);
      if (!c->draining && (HeaderComplete(pending) || pending.size() >= kMaxHeaderBytes)) {
        // A client that half-closed after its request still gets the answer.
        Dispatch(std::move(c));
      } else if (eof) {
        Close(std::move(c));
      } else {
        Park(std::move(c));
      }
    }
    const auto now = Clock::now();
    if (now < next_scan) continue;
    next_scan = now + std::chrono::milliseconds(50);
    std::vector<std::unique_ptr<Connection>> expired;
    {
      std::lock_guard<std::mutex> lock(room_mutex_);
      for (auto it = room_.begin(); it != room_.end();) {
        if (it->second->deadline > now) {
          ++it;
          continue;
        }
        if (!it->second->request_started && !it->second->draining) --idle_;
        expired.push_back(std::move(it->second));
        it = room_.erase(it);
      }
    }
    for (auto& c : expired) {
      if (c->request_started && !c->draining) {
        SendRefusal(c->fd, 408, "Request Timeout", "request_timeout",
                    "the request did not arrive within the request timeout");
      }
      Close(std::move(c));
    }
  }
}

void ConnectionServer::StopWaitingRoom() {
  {
    std::lock_guard<std::mutex> lock(room_mutex_);
    if (room_stopping_.exchange(true) && !room_thread_.joinable()) return;
  }
  const uint64_t one = 1;
  (void)::write(wake_fd_, &one, sizeof(one));
  if (room_thread_.joinable()) room_thread_.join();
  std::map<int, std::unique_ptr<Connection>> left;
  {
    std::lock_guard<std::mutex> lock(room_mutex_);
    left.swap(room_);
    idle_ = 0;
  }
  for (auto& [fd, c] : left) Close(std::move(c));
}

}  // namespace vt
