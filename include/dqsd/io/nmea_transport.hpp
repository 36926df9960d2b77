#pragma once
// Where NMEA 0183 lines come from and go to: a file (or '-' for standard input/output), a TCP
// client (tcp://HOST:PORT), a TCP server (tcp-listen://HOST:PORT) or UDP (udp://HOST:PORT). POSIX
// sockets inside src/io/nmea_transport.cpp; a closed TCP connection is reconnected (client) or a
// new client accepted (server) with a back-off, never an error.
#include <memory>
#include <optional>
#include <string>

namespace dqsd::io {

struct NmeaUri {
  enum class Kind { file, stdio, tcp_connect, tcp_listen, udp };
  Kind kind = Kind::file;
  std::string path;  ///< file
  std::string host;  ///< sockets: a name or a numeric address
  int port = 0;
  std::string text;  ///< as given
};

/// Reads a URI. Bad input (an unknown scheme, no host, a port outside 1-65535) is
/// std::invalid_argument naming `option` and the value.
NmeaUri parse_nmea_uri(const std::string& text, const std::string& option);

/// A source of lines. Not thread-safe.
class NmeaInput {
 public:
  enum class Result { line, timeout, end };
  virtual ~NmeaInput() = default;
  /// Waits at most timeout_s for a line (without CR/LF). `end`: the end of a file or of standard
  /// input (sockets never end: a closed connection is waited out).
  virtual Result read(std::string* line, double timeout_s) = 0;
  /// A sentence of what the transport saw (connections, reconnections), for the status report.
  virtual std::string describe() const = 0;
};

/// A sink for lines; each write adds CR LF (IEC 61162-1). Not thread-safe.
class NmeaOutput {
 public:
  virtual ~NmeaOutput() = default;
  /// Writes one line. On a socket without a peer the line is dropped (counted in describe()).
  virtual void write(const std::string& line) = 0;
  virtual void flush() = 0;
  virtual std::string describe() const = 0;
};

/// Opens an input: a file must exist (std::invalid_argument naming `option` otherwise); a
/// tcp-listen or udp address is bound at once (an address in use is std::runtime_error).
std::unique_ptr<NmeaInput> open_nmea_input(const NmeaUri& uri, const std::string& option);
/// Opens an output: an existing file is refused unless `force` (std::invalid_argument naming
/// `option`); a tcp-listen address is bound at once.
std::unique_ptr<NmeaOutput> open_nmea_output(const NmeaUri& uri, const std::string& option,
                                             bool force);

}  // namespace dqsd::io
