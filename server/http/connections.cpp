#include "server/http/connections.h"

#include "server/http/header_block.h"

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

/// How long a refused connection's unread body is drained before the close, so
/// that the client reads the refusal instead of a reset.
constexpr auto kDrainTime = std::chrono::milliseconds(500);
/// An answer past this many bytes is large: while one is being made, cheap
/// requests may get threads of their own (see Pool).
constexpr size_t kLargeAnswerBytes = 1u << 20;

thread_local bool t_close_after_response = false;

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
  /// What follows the answer once its outbox is sent.
  enum class Then { kKeepAlive, kDrain, kClose };

  int fd{-1};
  std::string remote_ip, local_ip;
  int remote_port{0}, local_port{0};
  std::string buffer;            ///< bytes read from the socket that the library has not consumed
  size_t consumed{0};
  bool request_started{false};   ///< a byte of the next request arrived
  bool draining{false};          ///< refused: reading and dropping until EOF or the drain deadline
  bool registered{false};        ///< known to the epoll set
  Clock::time_point deadline;    ///< request: its whole-request deadline; idle: when it closes; writing: next progress
  int served{0};
  uint64_t idle_order{0};        ///< its key in idle_by_address_ while idle, else 0
  std::string outbox;            ///< answer bytes the socket did not take yet (outbox_sent of them sent since)
  size_t outbox_sent{0};
  Then then{Then::kKeepAlive};

  bool writing() const { return outbox_sent < outbox.size(); }
  bool idle() const { return !request_started && !draining && !writing(); }
};

namespace {

/// Sends the connection's outbox without waiting; false on a socket error.
bool FlushOutbox(ConnectionServer::Connection& c) {
  while (c.writing()) {
    const ssize_t n = ::send(c.fd, c.outbox.data() + c.outbox_sent, c.outbox.size() - c.outbox_sent,
                             MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      c.outbox_sent += static_cast<size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
    }
  }
  return true;
}

/// Frees the outbox bytes already sent from the bounds: all of it once sent,
/// else the sent part once it is half the buffer (moving the rest at every
/// write would copy the outbox once per write).
void DropSent(ConnectionServer::Connection& c, std::atomic<size_t>& outbox_bytes) {
  if (!c.writing()) {
    outbox_bytes.fetch_sub(c.outbox.size());
    std::string().swap(c.outbox);
    c.outbox_sent = 0;
  } else if (c.outbox_sent >= c.outbox.size() / 2) {
    outbox_bytes.fetch_sub(c.outbox_sent);
    c.outbox.erase(0, c.outbox_sent);
    c.outbox_sent = 0;
  }
}

/// The library's view of one request on a connection: buffered bytes first,
/// then the socket, every wait bounded by the request's deadline (reads).
/// Writes send what the socket takes and leave the rest in the outbox, for
/// the room to send, while the bounds allow; beyond them each send waits up
/// to the write timeout.
class ConnectionStream : public httplib::Stream {
 public:
  ConnectionStream(ConnectionServer::Connection& c, Clock::time_point deadline, const ConnectionLimits& limits,
                   std::atomic<size_t>& outbox_bytes, std::atomic<int>& large_answers,
                   std::function<void()> large_answer_started)
      : c_(c),
        deadline_(deadline),
        limits_(limits),
        outbox_bytes_(outbox_bytes),
        large_answers_(large_answers),
        large_answer_started_(std::move(large_answer_started)) {}
  ~ConnectionStream() override {
    if (written_ > kLargeAnswerBytes) --large_answers_;
  }

  bool failed() const { return failed_; }
  /// Bytes the library has read of this request (buffered or from the socket).
  uint64_t bytes_read() const { return bytes_read_; }

  bool is_readable() const override {
    return c_.consumed < c_.buffer.size() || WaitFor(c_.fd, POLLIN, RemainingMs(deadline_));
  }
  /// True at once while the outbox has room (a write then waits only beyond
  /// the bounds of all outboxes).
  bool is_writable() const override {
    return c_.outbox.size() - c_.outbox_sent < limits_.max_outbox_per_connection ||
           WaitFor(c_.fd, POLLOUT, limits_.write_timeout_ms);
  }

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
    if (written_ <= kLargeAnswerBytes && written_ + size > kLargeAnswerBytes) {
      ++large_answers_;
      large_answer_started_();
    }
    written_ += size;
    if (!FlushOutbox(c_)) return Fail();
    size_t sent = 0;
    if (!c_.writing()) {
      const ssize_t n = SendNow(ptr, size);
      if (n < 0) return Fail();
      sent = static_cast<size_t>(n);
    }
    if (sent == size || Defer(ptr + sent, size - sent)) return static_cast<ssize_t>(size);
    // Over the bounds: the outbox first, then this write, each send waiting.
    while (c_.writing()) {
      if (!WaitFor(c_.fd, POLLOUT, limits_.write_timeout_ms) || !FlushOutbox(c_)) return Fail();
    }
    while (sent < size) {
      if (!WaitFor(c_.fd, POLLOUT, limits_.write_timeout_ms)) return Fail();
      const ssize_t n = SendNow(ptr + sent, size - sent);
      if (n < 0) return Fail();
      sent += static_cast<size_t>(n);
    }
    return static_cast<ssize_t>(size);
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
  /// What the socket takes without waiting (0 when full), -1 on an error.
  ssize_t SendNow(const char* ptr, size_t size) {
    for (;;) {
      const ssize_t n = ::send(c_.fd, ptr, size, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n >= 0) return n;
      if (errno == EINTR) continue;
      return errno == EAGAIN || errno == EWOULDBLOCK ? 0 : -1;
    }
  }

  /// Leaves `size` bytes to the room when both bounds allow it.
  bool Defer(const char* ptr, size_t size) {
    DropSent(c_, outbox_bytes_);
    if (c_.outbox.size() - c_.outbox_sent + size > limits_.max_outbox_per_connection) return false;
    if (outbox_bytes_.fetch_add(size) + size > limits_.max_outbox_total) {
      outbox_bytes_.fetch_sub(size);
      return false;
    }
    c_.outbox.append(ptr, size);
    return true;
  }

  ssize_t Fail() {
    failed_ = true;
    return -1;
  }

  ConnectionServer::Connection& c_;
  Clock::time_point deadline_;
  const ConnectionLimits& limits_;
  std::atomic<size_t>& outbox_bytes_;
  std::atomic<int>& large_answers_;
  std::function<void()> large_answer_started_;
  size_t written_{0};
  bool failed_{false};
  uint64_t bytes_read_{0};
};

}  // namespace

/// The library's task queue: a fixed set of threads and a FIFO of requests
/// to answer. The library hands it each accepted socket, which is parked in
/// the waiting room at once on the accepting thread (that never blocks), so
/// that a newcomer does not queue behind the requests being answered.
///
/// Threads making a large answer (more than kLargeAnswerBytes) take seconds of
/// CPU each and, for clients that do not read, run flat out into the outbox:
/// while one is under way and no thread is free, a request gets a thread of
/// its own (at most `extra` of them, kept), so cheap requests never queue
/// behind large answers.
class ConnectionServer::Pool : public httplib::TaskQueue {
 public:
  Pool(ConnectionServer* owner, int threads, int extra) : owner_(owner), max_threads_(threads + extra) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { Run(); });
  }

  void enqueue(std::function<void()> accepted) override { accepted(); }

  void Submit(std::function<void()> fn) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back(std::move(fn));
      AddThreadIfStarvedLocked();
    }
    ready_.notify_one();
  }

  /// A thread's answer became large: a request waiting may need a thread.
  void LargeAnswerStarted() {
    std::lock_guard<std::mutex> lock(mutex_);
    AddThreadIfStarvedLocked();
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
  void AddThreadIfStarvedLocked() {
    if (!tasks_.empty() && free_ == 0 && owner_->large_answers_.load() > 0 && !stopping_ &&
        static_cast<int>(threads_.size()) < max_threads_) {
      threads_.emplace_back([this] { Run(); });
    }
  }

  void Run() {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ++free_;
        ready_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
        --free_;
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  ConnectionServer* owner_;
  const int max_threads_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  int free_{0};  ///< threads waiting for a task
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
    Pool* pool = new Pool(this, limits_.workers + limits_.stream_workers, limits_.workers);
    pool_ = pool;
    return pool;
  };
  // The library writes these into each answer's Keep-Alive header; the loop
  // here, not the library's, enforces them.
  set_keep_alive_timeout(std::max(1, limits_.keep_alive_ms / 1000));
  set_keep_alive_max_count(static_cast<size_t>(limits_.max_requests_per_connection));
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
  bool over_address = from_address > limits_.max_per_address;
  bool over_total = open > limits_.max_connections;
  // An idle connection makes room: of this address at its cap, else of the
  // address holding the most idle connections.
  if ((over_address || over_total) && EvictIdle(over_address ? c->remote_ip : std::string())) {
    over_address = over_total = false;
  }
  c->deadline = Clock::now() + std::chrono::milliseconds(limits_.request_timeout_ms);
  if (over_address || over_total) {
    SendRefusal(sock, 503, "Service Unavailable", "unavailable",
                over_total ? "too many open connections; retry later"
                           : "too many open connections from this address; retry later");
    Drain(std::move(c));
    return true;
  }
  Park(std::move(c));
  return true;
}

void ConnectionServer::Park(std::unique_ptr<Connection> c) {
  if (!c->draining && !c->writing() && c->consumed < c->buffer.size()) {
    const HeaderBlock block = CheckHeaderBlock(std::string_view(c->buffer).substr(c->consumed));
    if (block == HeaderBlock::kComplete) {
      Dispatch(std::move(c));
      return;
    }
    if (block != HeaderBlock::kIncomplete) {
      Refuse(std::move(c), block == HeaderBlock::kUriTooLong ? 414 : 431);
      return;
    }
  }
  std::unique_ptr<Connection> evicted;
  {
    std::lock_guard<std::mutex> lock(room_mutex_);
    if (room_stopping_) {
      evicted = std::move(c);
    } else {
      if (c->idle() && idle_.load() >= limits_.max_idle) evicted = EvictIdleLocked(std::string());
      if (c->idle()) AddIdleLocked(*c);
      const int fd = c->fd;
      epoll_event ev{};
      ev.events = (c->writing() ? EPOLLOUT : EPOLLIN | EPOLLRDHUP) | EPOLLONESHOT;
      ev.data.fd = fd;
      const bool registered = c->registered;
      c->registered = true;
      room_[fd] = std::move(c);
      ::epoll_ctl(epoll_fd_, registered ? EPOLL_CTL_MOD : EPOLL_CTL_ADD, fd, &ev);
    }
  }
  if (evicted) Close(std::move(evicted));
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
  pool->Submit([this, raw] { Serve(std::unique_ptr<Connection>(raw)); });
}

void ConnectionServer::Serve(std::unique_ptr<Connection> c) {
  if (!c->request_started) {
    c->request_started = true;
    c->deadline = Clock::now() + std::chrono::milliseconds(limits_.request_timeout_ms);
  }
  const bool last = c->served + 1 >= limits_.max_requests_per_connection || room_stopping_;
  ConnectionStream stream(*c, c->deadline, limits_, outbox_bytes_, large_answers_, [this] {
    if (Pool* pool = pool_) pool->LargeAnswerStarted();
  });
  bool connection_closed = false;
  t_close_after_response = false;
  const Framing framing = ReadFraming(std::string_view(c->buffer).substr(c->consumed), kMaxHeaderBlockBytes);
  bool ok = false;
  {
    ScopedFraming current(framing);
    ok = process_request(stream, last, connection_closed, nullptr);
  }
  ++c->served;
  // Answered without its body read whole (a refusal, or an error the library
  // answers before reading it): what is left of it must not be the next request.
  if (stream.bytes_read() != framing.head_bytes + framing.body_bytes) t_close_after_response = true;
  if (stream.failed() || (!ok && !t_close_after_response)) {
    Close(std::move(c));
    return;
  }
  // A refusal sent before its body was read: the body is drained so that the
  // client reads the answer, then the connection closes.
  c->then = t_close_after_response ? Connection::Then::kDrain
            : connection_closed || last ? Connection::Then::kClose
                                        : Connection::Then::kKeepAlive;
  if (c->writing()) {
    c->deadline = Clock::now() + std::chrono::milliseconds(limits_.write_timeout_ms);
    Park(std::move(c));
    return;
  }
  AfterResponse(std::move(c));
}

void ConnectionServer::AfterResponse(std::unique_ptr<Connection> c) {
  DropSent(*c, outbox_bytes_);
  switch (c->then) {
    case Connection::Then::kClose:
      Close(std::move(c));
      return;
    case Connection::Then::kDrain:
      Drain(std::move(c));
      return;
    case Connection::Then::kKeepAlive:
      break;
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
  /// The bytes so far end in an empty line ("\n\n" or "\n\r\n"): checked
  /// at each line end, so that reading ahead stays linear in the block.
  static bool EndsWithBlankLine(std::string_view b) {
    return (b.size() >= 2 && b.substr(b.size() - 2) == "\n\n") || (b.size() >= 3 && b.substr(b.size() - 3) == "\n\r\n");
  }

 public:
  explicit ReadAheadStream(httplib::Stream& inner) : inner_(inner) {}

  /// Reads up to a header block's end, `limit` bytes, or EOF, and not a byte
  /// further (what follows is read by the library as the request says); the
  /// pending bytes. The count of bytes read restarts.
  std::string_view ReadHead(size_t limit) {
    buffer_.erase(0, consumed_);
    consumed_ = 0;
    bytes_read_ = 0;
    if (CheckHeaderBlock(buffer_) == HeaderBlock::kComplete) return buffer_;
    while (buffer_.size() < limit) {
      char byte = 0;
      if (inner_.read(&byte, 1) != 1) break;
      buffer_ += byte;
      if (byte == '\n' && EndsWithBlankLine(buffer_)) break;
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

void ConnectionServer::Refuse(std::unique_ptr<Connection> c, int status) {
  if (status == 414) {
    SendRefusal(c->fd, 414, "URI Too Long", "uri_too_long", "the request line is over 8 KiB");
  } else {
    SendRefusal(c->fd, 431, "Request Header Fields Too Large", "header_too_large",
                "the header block is over 16 KiB or a header line over 8 KiB");
  }
  Drain(std::move(c));
}

void ConnectionServer::Drain(std::unique_ptr<Connection> c) {
  ::shutdown(c->fd, SHUT_WR);
  c->draining = true;
  c->buffer.clear();
  c->consumed = 0;
  c->deadline = Clock::now() + kDrainTime;
  Park(std::move(c));
}

void ConnectionServer::ServeStream(httplib::Stream& stream) {
  ReadAheadStream ahead(stream);
  for (int i = 0; i < 64 && ahead.is_readable(); ++i) {
    bool connection_closed = false;
    t_close_after_response = false;
    const Framing framing = ReadFraming(ahead.ReadHead(kMaxHeaderBlockBytes), kMaxHeaderBlockBytes);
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
  c->outbox_sent = c->outbox.size();
  DropSent(*c, outbox_bytes_);
  ::close(c->fd);
  --open_;
  std::lock_guard<std::mutex> lock(per_address_mutex_);
  auto it = per_address_.find(c->remote_ip);
  if (it != per_address_.end() && --it->second <= 0) per_address_.erase(it);
}

void ConnectionServer::AddIdleLocked(Connection& c) {
  c.idle_order = ++idle_order_;
  idle_by_address_[c.remote_ip].emplace(c.idle_order, c.fd);
  ++idle_;
}

void ConnectionServer::RemoveIdleLocked(Connection& c) {
  if (c.idle_order == 0) return;
  auto it = idle_by_address_.find(c.remote_ip);
  if (it != idle_by_address_.end()) {
    it->second.erase(c.idle_order);
    if (it->second.empty()) idle_by_address_.erase(it);
  }
  c.idle_order = 0;
  --idle_;
}

std::unique_ptr<ConnectionServer::Connection> ConnectionServer::TakeLocked(int fd) {
  auto it = room_.find(fd);
  if (it == room_.end()) return nullptr;
  std::unique_ptr<Connection> c = std::move(it->second);
  room_.erase(it);
  RemoveIdleLocked(*c);
  return c;
}

std::unique_ptr<ConnectionServer::Connection> ConnectionServer::EvictIdleLocked(const std::string& address) {
  auto from = address.empty() ? idle_by_address_.end() : idle_by_address_.find(address);
  if (address.empty()) {
    // Linear in the addresses holding idle connections, at most max_idle.
    for (auto it = idle_by_address_.begin(); it != idle_by_address_.end(); ++it) {
      if (from == idle_by_address_.end() || it->second.size() > from->second.size()) from = it;
    }
  }
  if (from == idle_by_address_.end()) return nullptr;
  return TakeLocked(from->second.begin()->second);  // the oldest of that address
}

bool ConnectionServer::EvictIdle(const std::string& address) {
  std::unique_ptr<Connection> c;
  {
    std::lock_guard<std::mutex> lock(room_mutex_);
    c = EvictIdleLocked(address);
  }
  if (!c) return false;
  Close(std::move(c));
  return true;
}

void ConnectionServer::OnReadable(std::unique_ptr<Connection> c) {
  char chunk[16 * 1024];
  bool eof = false;
  for (;;) {
    const ssize_t got = ::recv(c->fd, chunk, sizeof(chunk), MSG_DONTWAIT);
    if (got > 0) {
      if (c->draining) continue;
      if (!c->request_started) {
        c->request_started = true;
        c->deadline = Clock::now() + std::chrono::milliseconds(limits_.request_timeout_ms);
      }
      c->buffer.append(chunk, static_cast<size_t>(got));
      // Enough to judge the header block; the rest waits in the socket.
      if (c->buffer.size() - c->consumed > kMaxHeaderBlockBytes) break;
      continue;
    }
    if (got < 0 && errno == EINTR) continue;
    eof = got == 0 || (errno != EAGAIN && errno != EWOULDBLOCK);
    break;
  }
  const HeaderBlock block =
      c->draining ? HeaderBlock::kIncomplete : CheckHeaderBlock(std::string_view(c->buffer).substr(c->consumed));
  if (block == HeaderBlock::kComplete) {
    Dispatch(std::move(c));  // a client that half-closed after its request still gets the answer
  } else if (block != HeaderBlock::kIncomplete) {
    Refuse(std::move(c), block == HeaderBlock::kUriTooLong ? 414 : 431);
  } else if (eof) {
    Close(std::move(c));
  } else {
    Park(std::move(c));
  }
}

void ConnectionServer::OnWritable(std::unique_ptr<Connection> c) {
  const size_t before = c->outbox_sent;
  if (!FlushOutbox(*c)) {
    Close(std::move(c));
    return;
  }
  if (!c->writing()) {
    AfterResponse(std::move(c));
    return;
  }
  if (c->outbox_sent > before) c->deadline = Clock::now() + std::chrono::milliseconds(limits_.write_timeout_ms);
  Park(std::move(c));
}

void ConnectionServer::WaitingRoomLoop() {
  std::vector<epoll_event> events(256);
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
        c = TakeLocked(fd);
      }
      if (!c) continue;
      if (c->writing()) {
        OnWritable(std::move(c));
      } else {
        OnReadable(std::move(c));
      }
    }
    const auto now = Clock::now();
    if (now < next_scan) continue;
    next_scan = now + std::chrono::milliseconds(50);
    std::vector<std::unique_ptr<Connection>> expired;
    {
      std::lock_guard<std::mutex> lock(room_mutex_);
      for (auto it = room_.begin(); it != room_.end();) {
        Connection& c = *it->second;
        ++it;
        if (c.deadline <= now) expired.push_back(TakeLocked(c.fd));
      }
    }
    for (auto& c : expired) {
      if (c->request_started && !c->draining && !c->writing()) {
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
    idle_by_address_.clear();
    idle_ = 0;
  }
  for (auto& [fd, c] : left) Close(std::move(c));
}

}  // namespace vt
