// NMEA 0183 transports on POSIX: files and standard streams, TCP client and server, UDP. Lines
// end in CR LF when written (IEC 61162-1) and in LF, CR LF or CR when read.
#include "dqsd/io/nmea_transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <thread>
#include <vector>

namespace dqsd::io {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

int timeout_ms(double s) {
  return static_cast<int>(std::clamp(s, 0.0, 3600.0) * 1000.0);
}

/// Bytes to lines; a line longer than kMaxLine without an end is dropped (garbage on the wire).
class LineBuffer {
 public:
  void append(const char* data, std::size_t n) {
    buf_.append(data, n);
    if (buf_.size() > kMaxLine && buf_.find_first_of("\r\n") == std::string::npos) buf_.clear();
  }
  bool pop(std::string* line) {
    for (;;) {
      const std::size_t end = buf_.find_first_of("\r\n");
      if (end == std::string::npos) return false;
      std::string l = buf_.substr(0, end);
      buf_.erase(0, end + 1);
      if (!l.empty()) {
        *line = std::move(l);
        return true;
      }
    }
  }
  /// What is left at the end of a file without a final newline.
  bool rest(std::string* line) {
    if (buf_.empty()) return false;
    *line = std::move(buf_);
    buf_.clear();
    return true;
  }

 private:
  static constexpr std::size_t kMaxLine = 65536;
  std::string buf_;
};

struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& o) noexcept : fd(o.fd) { o.fd = -1; }
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd = o.fd;
      o.fd = -1;
    }
    return *this;
  }
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  bool open() const { return fd >= 0; }
};

struct AddrInfo {
  addrinfo* list = nullptr;
  AddrInfo() = default;
  AddrInfo(const AddrInfo&) = delete;
  AddrInfo& operator=(const AddrInfo&) = delete;
  ~AddrInfo() {
    if (list) freeaddrinfo(list);
  }
};

/// Resolves host:port; empty on failure (with the reason in *error).
bool resolve(const NmeaUri& u, int socktype, bool passive, AddrInfo* out, std::string* error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = socktype;
  if (passive) hints.ai_flags = AI_PASSIVE;
  const std::string port = std::to_string(u.port);
  const int rc = getaddrinfo(u.host.c_str(), port.c_str(), &hints, &out->list);
  if (rc != 0) {
    *error = gai_strerror(rc);
    return false;
  }
  return true;
}

Fd bind_socket(const NmeaUri& u, int socktype, const std::string& option) {
  AddrInfo ai;
  std::string error;
  if (!resolve(u, socktype, true, &ai, &error))
    throw std::invalid_argument(option + " = '" + u.text + "': cannot resolve the host: " + error);
  for (addrinfo* a = ai.list; a; a = a->ai_next) {
    Fd s(::socket(a->ai_family, a->ai_socktype, a->ai_protocol));
    if (!s.open()) continue;
    const int one = 1;
    ::setsockopt(s.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(s.fd, a->ai_addr, a->ai_addrlen) != 0) {
      error = std::strerror(errno);
      continue;
    }
    if (socktype == SOCK_STREAM && ::listen(s.fd, 4) != 0) {
      error = std::strerror(errno);
      continue;
    }
    return s;
  }
  throw std::invalid_argument(option + " = '" + u.text + "': cannot bind: " + error);
}

Fd connect_socket(const NmeaUri& u, int socktype) {
  AddrInfo ai;
  std::string error;
  if (!resolve(u, socktype, false, &ai, &error)) return Fd();
  for (addrinfo* a = ai.list; a; a = a->ai_next) {
    Fd s(::socket(a->ai_family, a->ai_socktype, a->ai_protocol));
    if (!s.open()) continue;
    if (::connect(s.fd, a->ai_addr, a->ai_addrlen) == 0) return s;
  }
  return Fd();
}

/// Waits until fd is readable; false on timeout.
bool readable(int fd, double timeout_s) {
  pollfd p{fd, POLLIN, 0};
  const int rc = ::poll(&p, 1, timeout_ms(timeout_s));
  return rc > 0;
}

/// Reconnection back-off: 0.5 s, doubled after every failure up to 8 s, reset on success.
class Backoff {
 public:
  bool due() const { return seconds_since(last_) >= delay_s_; }
  double wait_s() const { return std::max(0.0, delay_s_ - seconds_since(last_)); }
  void failed() {
    last_ = Clock::now();
    delay_s_ = std::min(delay_s_ * 2.0, 8.0);
  }
  void closed() {
    last_ = Clock::now();
    delay_s_ = 0.5;
  }
  void succeeded() { delay_s_ = 0.5; }

 private:
  Clock::time_point last_ = Clock::now() - std::chrono::hours(1);
  double delay_s_ = 0.5;
};

// ---- inputs ----

class FdInput : public NmeaInput {
 public:
  FdInput(Fd fd, std::string name) : fd_(std::move(fd)), name_(std::move(name)) {}
  Result read(std::string* line, double timeout_s) override {
    for (;;) {
      if (buf_.pop(line)) return Result::line;
      if (eof_) return buf_.rest(line) ? Result::line : Result::end;
      if (!readable(fd_.fd, timeout_s)) return Result::timeout;
      char chunk[4096];
      const ssize_t n = ::read(fd_.fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) return Result::timeout;
      if (n <= 0) {
        eof_ = true;
      } else {
        buf_.append(chunk, static_cast<std::size_t>(n));
      }
    }
  }
  std::string describe() const override { return name_; }

 private:
  Fd fd_;
  std::string name_;
  LineBuffer buf_;
  bool eof_ = false;
};

/// TCP client or server input: one connection at a time, reconnected or re-accepted when closed.
class TcpInput : public NmeaInput {
 public:
  TcpInput(NmeaUri uri, Fd listener) : uri_(std::move(uri)), listener_(std::move(listener)) {}
  Result read(std::string* line, double timeout_s) override {
    const auto start = Clock::now();
    for (;;) {
      if (buf_.pop(line)) return Result::line;
      const double left = timeout_s - seconds_since(start);
      if (left <= 0.0) return Result::timeout;
      if (!conn_.open() && !connect(left)) continue;
      if (!readable(conn_.fd, left)) return Result::timeout;
      char chunk[4096];
      const ssize_t n = ::recv(conn_.fd, chunk, sizeof chunk, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        conn_.reset();
        backoff_.closed();
        ++closed_;
        buf_ = LineBuffer();
      } else {
        buf_.append(chunk, static_cast<std::size_t>(n));
      }
    }
  }
  std::string describe() const override {
    return uri_.text + ": " + std::to_string(connections_) + " connections, " +
           std::to_string(closed_) + " closed";
  }

 private:
  /// Tries to get a connection within left_s; false if none yet (time has then passed).
  bool connect(double left_s) {
    if (listener_.open()) {
      if (!readable(listener_.fd, left_s)) return false;
      conn_ = Fd(::accept(listener_.fd, nullptr, nullptr));
    } else {
      if (!backoff_.due()) {
        std::this_thread::sleep_for(
            std::chrono::duration<double>(std::min(left_s, backoff_.wait_s())));
        return false;
      }
      conn_ = connect_socket(uri_, SOCK_STREAM);
      if (!conn_.open()) {
        backoff_.failed();
        return false;
      }
      backoff_.succeeded();
    }
    if (conn_.open()) ++connections_;
    return conn_.open();
  }
  NmeaUri uri_;
  Fd listener_;  ///< tcp-listen only
  Fd conn_;
  LineBuffer buf_;
  Backoff backoff_;
  long connections_ = 0, closed_ = 0;
};

class UdpInput : public NmeaInput {
 public:
  UdpInput(NmeaUri uri, Fd fd) : uri_(std::move(uri)), fd_(std::move(fd)) {}
  Result read(std::string* line, double timeout_s) override {
    const auto start = Clock::now();
    for (;;) {
      if (buf_.pop(line)) return Result::line;
      const double left = timeout_s - seconds_since(start);
      if (left <= 0.0 || !readable(fd_.fd, left)) return Result::timeout;
      char dgram[65536];
      const ssize_t n = ::recv(fd_.fd, dgram, sizeof dgram, 0);
      if (n > 0) {
        ++datagrams_;
        buf_.append(dgram, static_cast<std::size_t>(n));
        buf_.append("\n", 1);  // a datagram ends its last line
      }
    }
  }
  std::string describe() const override {
    return uri_.text + ": " + std::to_string(datagrams_) + " datagrams";
  }

 private:
  NmeaUri uri_;
  Fd fd_;
  LineBuffer buf_;
  long datagrams_ = 0;
};

// ---- outputs ----

class FdOutput : public NmeaOutput {
 public:
  FdOutput(Fd fd, std::string name, bool own) : fd_(std::move(fd)), name_(std::move(name)) {
    if (!own) raw_ = 1;
  }
  ~FdOutput() override { FdOutput::flush(); }
  FdOutput(const FdOutput&) = delete;
  FdOutput& operator=(const FdOutput&) = delete;
  void write(const std::string& line) override {
    pending_ += line;
    pending_ += "\r\n";
    ++lines_;
    if (pending_.size() > 8192) flush();
  }
  void flush() override {
    const int fd = fd_.open() ? fd_.fd : raw_;
    std::size_t at = 0;
    while (at < pending_.size()) {
      const ssize_t n = ::write(fd, pending_.data() + at, pending_.size() - at);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    pending_.clear();
  }
  std::string describe() const override { return name_ + ": " + std::to_string(lines_) + " lines"; }

 private:
  Fd fd_;
  int raw_ = -1;  ///< standard output, not closed
  std::string name_;
  std::string pending_;
  long lines_ = 0;
};

bool send_all(int fd, const std::string& data) {
  std::size_t at = 0;
  while (at < data.size()) {
    const ssize_t n = ::send(fd, data.data() + at, data.size() - at, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<std::size_t>(n);
  }
  return true;
}

/// TCP client output (reconnected with back-off) or server output (every accepted client).
class TcpOutput : public NmeaOutput {
 public:
  TcpOutput(NmeaUri uri, Fd listener) : uri_(std::move(uri)), listener_(std::move(listener)) {}
  void write(const std::string& line) override {
    const std::string data = line + "\r\n";
    if (listener_.open()) {
      while (readable(listener_.fd, 0.0)) {
        Fd c(::accept(listener_.fd, nullptr, nullptr));
        if (!c.open()) break;
        clients_.push_back(std::move(c));
        ++connections_;
      }
    } else if (clients_.empty() && backoff_.due()) {
      Fd c = connect_socket(uri_, SOCK_STREAM);
      if (c.open()) {
        clients_.push_back(std::move(c));
        ++connections_;
        backoff_.succeeded();
      } else {
        backoff_.failed();
      }
    }
    if (clients_.empty()) {
      ++dropped_;
      return;
    }
    for (auto it = clients_.begin(); it != clients_.end();) {
      if (send_all(it->fd, data)) {
        ++it;
      } else {
        it = clients_.erase(it);
        ++closed_;
        backoff_.closed();
      }
    }
    ++lines_;
  }
  void flush() override {}
  std::string describe() const override {
    return uri_.text + ": " + std::to_string(lines_) + " lines, " + std::to_string(dropped_) +
           " dropped without a peer, " + std::to_string(connections_) + " connections, " +
           std::to_string(closed_) + " closed";
  }

 private:
  NmeaUri uri_;
  Fd listener_;
  std::vector<Fd> clients_;
  Backoff backoff_;
  long lines_ = 0, dropped_ = 0, connections_ = 0, closed_ = 0;
};

class UdpOutput : public NmeaOutput {
 public:
  explicit UdpOutput(NmeaUri uri) : uri_(std::move(uri)) {}
  void write(const std::string& line) override {
    if (!fd_.open()) fd_ = connect_socket(uri_, SOCK_DGRAM);
    if (!fd_.open() || !send_all(fd_.fd, line + "\r\n")) {
      ++dropped_;
      fd_.reset();
      return;
    }
    ++lines_;
  }
  void flush() override {}
  std::string describe() const override {
    return uri_.text + ": " + std::to_string(lines_) + " datagrams, " + std::to_string(dropped_) +
           " dropped";
  }

 private:
  NmeaUri uri_;
  Fd fd_;
  long lines_ = 0, dropped_ = 0;
};

}  // namespace

NmeaUri parse_nmea_uri(const std::string& text, const std::string& option) {
  NmeaUri u;
  u.text = text;
  if (text.empty()) throw std::invalid_argument(option + " = '': a file, '-' or a URI is needed");
  if (text == "-") {
    u.kind = NmeaUri::Kind::stdio;
    return u;
  }
  const std::size_t sep = text.find("://");
  if (sep == std::string::npos) {
    u.kind = NmeaUri::Kind::file;
    u.path = text;
    return u;
  }
  const std::string scheme = text.substr(0, sep);
  if (scheme == "tcp") {
    u.kind = NmeaUri::Kind::tcp_connect;
  } else if (scheme == "tcp-listen") {
    u.kind = NmeaUri::Kind::tcp_listen;
  } else if (scheme == "udp") {
    u.kind = NmeaUri::Kind::udp;
  } else if (scheme == "file") {
    u.kind = NmeaUri::Kind::file;
    u.path = text.substr(sep + 3);
    if (u.path.empty()) throw std::invalid_argument(option + " = '" + text + "': no file path");
    return u;
  } else {
    throw std::invalid_argument(option + " = '" + text + "': unknown scheme '" + scheme +
                                "' (expected a file, '-', tcp://, tcp-listen:// or udp://)");
  }
  std::string rest = text.substr(sep + 3);
  std::size_t colon;
  if (!rest.empty() && rest.front() == '[') {  // [IPv6]:port
    const std::size_t close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':')
      throw std::invalid_argument(option + " = '" + text + "': expected [ADDRESS]:PORT");
    u.host = rest.substr(1, close - 1);
    colon = close + 1;
  } else {
    colon = rest.rfind(':');
    if (colon == std::string::npos)
      throw std::invalid_argument(option + " = '" + text + "': expected HOST:PORT");
    u.host = rest.substr(0, colon);
  }
  const std::string port = rest.substr(colon + 1);
  if (u.host.empty()) throw std::invalid_argument(option + " = '" + text + "': no host");
  const bool digits =
      !port.empty() && port.size() <= 5 &&
      std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int p = digits ? std::stoi(port) : 0;
  if (p < 1 || p > 65535)
    throw std::invalid_argument(option + " = '" + text + "': port '" + port +
                                "' must be a number in 1-65535");
  u.port = p;
  return u;
}

std::unique_ptr<NmeaInput> open_nmea_input(const NmeaUri& u, const std::string& option) {
  switch (u.kind) {
    case NmeaUri::Kind::stdio:
      return std::make_unique<FdInput>(Fd(::dup(0)), "standard input");
    case NmeaUri::Kind::file: {
      Fd fd(::open(u.path.c_str(), O_RDONLY | O_CLOEXEC));
      if (!fd.open())
        throw std::invalid_argument(option + " = '" + u.text +
                                    "': cannot open: " + std::strerror(errno));
      return std::make_unique<FdInput>(std::move(fd), u.path);
    }
    case NmeaUri::Kind::tcp_connect:
      return std::make_unique<TcpInput>(u, Fd());
    case NmeaUri::Kind::tcp_listen:
      return std::make_unique<TcpInput>(u, bind_socket(u, SOCK_STREAM, option));
    case NmeaUri::Kind::udp:
      return std::make_unique<UdpInput>(u, bind_socket(u, SOCK_DGRAM, option));
  }
  throw std::invalid_argument(option + ": unknown kind");
}

std::unique_ptr<NmeaOutput> open_nmea_output(const NmeaUri& u, const std::string& option,
                                             bool force) {
  switch (u.kind) {
    case NmeaUri::Kind::stdio:
      return std::make_unique<FdOutput>(Fd(), "standard output", false);
    case NmeaUri::Kind::file: {
      const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (force ? O_TRUNC : O_EXCL);
      Fd fd(::open(u.path.c_str(), flags, 0644));
      if (!fd.open()) {
        const int e = errno;
        throw std::invalid_argument(
            option + " = '" + u.text + "': " +
            (e == EEXIST ? std::string("the file exists (give --force to overwrite it)")
                         : std::string("cannot create: ") + std::strerror(e)));
      }
      return std::make_unique<FdOutput>(std::move(fd), u.path, true);
    }
    case NmeaUri::Kind::tcp_connect:
      return std::make_unique<TcpOutput>(u, Fd());
    case NmeaUri::Kind::tcp_listen:
      return std::make_unique<TcpOutput>(u, bind_socket(u, SOCK_STREAM, option));
    case NmeaUri::Kind::udp:
      return std::make_unique<UdpOutput>(u);
  }
  throw std::invalid_argument(option + ": unknown kind");
}

}  // namespace dqsd::io
