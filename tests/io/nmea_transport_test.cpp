// NMEA transports (io/nmea_transport.hpp): URIs and their bad input, files, and loopback TCP
// (client to server, a closed connection followed by a new one) and UDP.
#include "dqsd/io/nmea_transport.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using dqsd::io::NmeaInput;
using dqsd::io::NmeaUri;
using dqsd::io::parse_nmea_uri;

/// A loopback port nobody listens on now (bound to port 0 and released).
int free_port(int type) {
  const int s = ::socket(AF_INET, type, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

/// Reads until `n` lines came (or a generous number of empty waits passed: never a timing
/// assertion, only a bound on a test that would otherwise hang).
std::vector<std::string> read_lines(NmeaInput& in, std::size_t n) {
  std::vector<std::string> got;
  std::string line;
  for (int waits = 0; got.size() < n && waits < 200; ++waits) {
    const NmeaInput::Result r = in.read(&line, 0.1);
    if (r == NmeaInput::Result::line) got.push_back(line);
    if (r == NmeaInput::Result::end) break;
  }
  return got;
}

std::string error_of(const std::string& uri) {
  try {
    parse_nmea_uri(uri, "--nmea-in");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(NmeaTransport, ReadsUris) {
  EXPECT_EQ(parse_nmea_uri("tcp://127.0.0.1:10110", "--nmea-in").kind, NmeaUri::Kind::tcp_connect);
  const NmeaUri l = parse_nmea_uri("tcp-listen://0.0.0.0:2000", "--nmea-in");
  EXPECT_EQ(l.kind, NmeaUri::Kind::tcp_listen);
  EXPECT_EQ(l.host, "0.0.0.0");
  EXPECT_EQ(l.port, 2000);
  const NmeaUri u = parse_nmea_uri("udp://[::1]:10110", "--nmea-in");
  EXPECT_EQ(u.kind, NmeaUri::Kind::udp);
  EXPECT_EQ(u.host, "::1");
  EXPECT_EQ(parse_nmea_uri("run/out.nmea", "--nmea-out").path, "run/out.nmea");
  EXPECT_EQ(parse_nmea_uri("-", "--nmea-out").kind, NmeaUri::Kind::stdio);
}

TEST(NmeaTransport, BadUrisNameTheOptionAndValue) {
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0"),
            "--nmea-in = 'serial:///dev/ttyUSB0': unknown scheme 'serial' (expected a file, '-', "
            "tcp://, tcp-listen:// or udp://)");
  EXPECT_EQ(error_of("tcp://localhost"), "--nmea-in = 'tcp://localhost': expected HOST:PORT");
  EXPECT_EQ(error_of("tcp://:10110"), "--nmea-in = 'tcp://:10110': no host");
  EXPECT_EQ(error_of("udp://127.0.0.1:70000"),
            "--nmea-in = 'udp://127.0.0.1:70000': port '70000' must be a number in 1-65535");
  EXPECT_EQ(error_of("tcp://127.0.0.1:port"),
            "--nmea-in = 'tcp://127.0.0.1:port': port 'port' must be a number in 1-65535");
  EXPECT_EQ(error_of(""), "--nmea-in = '': a file, '-' or a URI is needed");
}

TEST(NmeaTransport, FilesEndAndAreNeverOverwrittenUnasked) {
  const auto dir = std::filesystem::temp_directory_path() / "dqsd-nmea-transport-files";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.nmea").string();
  {
    auto out = dqsd::io::open_nmea_output(parse_nmea_uri(path, "--nmea-out"), "--nmea-out", false);
    out->write("$HEHDT,0.0,T*2F");
    out->write("$HEHDT,0.0,T*2F");
  }
  std::ifstream f(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "$HEHDT,0.0,T*2F\r\n$HEHDT,0.0,T*2F\r\n");
  try {
    dqsd::io::open_nmea_output(parse_nmea_uri(path, "--nmea-out"), "--nmea-out", false);
    ADD_FAILURE() << "an existing file was opened for writing";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--nmea-out = '" + path + "': the file exists (give --force to overwrite it)");
  }
  auto in = dqsd::io::open_nmea_input(parse_nmea_uri(path, "--nmea-in"), "--nmea-in");
  EXPECT_EQ(read_lines(*in, 3).size(), 2u);
  std::string line;
  EXPECT_EQ(in->read(&line, 0.1), NmeaInput::Result::end);
  EXPECT_THROW(
      dqsd::io::open_nmea_input(parse_nmea_uri((dir / "none").string(), "--nmea-in"), "--nmea-in"),
      std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(NmeaTransport, TcpLoopbackAndAReconnection) {
  const int port = free_port(SOCK_STREAM);
  const std::string uri = "127.0.0.1:" + std::to_string(port);
  auto in =
      dqsd::io::open_nmea_input(parse_nmea_uri("tcp-listen://" + uri, "--nmea-in"), "--nmea-in");
  {
    auto out = dqsd::io::open_nmea_output(parse_nmea_uri("tcp://" + uri, "--nmea-out"),
                                          "--nmea-out", false);
    out->write("$HEHDT,0.0,T*2F");
    out->write("$GPHDT,74.20,T*34");
    const auto got = read_lines(*in, 2);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0], "$HEHDT,0.0,T*2F");
    EXPECT_EQ(got[1], "$GPHDT,74.20,T*34");
  }  // the sender closes; the server takes the next connection
  auto again =
      dqsd::io::open_nmea_output(parse_nmea_uri("tcp://" + uri, "--nmea-out"), "--nmea-out", false);
  again->write("$GPHDT,74.20,T*34");
  const auto got = read_lines(*in, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], "$GPHDT,74.20,T*34");
  EXPECT_NE(in->describe().find("2 connections, 1 closed"), std::string::npos) << in->describe();
}

TEST(NmeaTransport, TcpServerOutputToAClient) {
  const int port = free_port(SOCK_STREAM);
  const std::string uri = "127.0.0.1:" + std::to_string(port);
  auto out = dqsd::io::open_nmea_output(parse_nmea_uri("tcp-listen://" + uri, "--nmea-out"),
                                        "--nmea-out", false);
  out->write("$HEHDT,0.0,T*2F");  // nobody connected yet: dropped, counted
  EXPECT_NE(out->describe().find("1 dropped without a peer"), std::string::npos);
  auto in = dqsd::io::open_nmea_input(parse_nmea_uri("tcp://" + uri, "--nmea-in"), "--nmea-in");
  std::string line;
  in->read(&line, 0.2);  // connects
  std::vector<std::string> got;
  for (int i = 0; i < 50 && got.empty(); ++i) {
    out->write("$GPHDT,74.20,T*34");
    got = read_lines(*in, 1);
  }
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got[0], "$GPHDT,74.20,T*34");
}

TEST(NmeaTransport, UdpLoopback) {
  const int port = free_port(SOCK_DGRAM);
  const std::string uri = "udp://127.0.0.1:" + std::to_string(port);
  auto in = dqsd::io::open_nmea_input(parse_nmea_uri(uri, "--nmea-in"), "--nmea-in");
  auto out = dqsd::io::open_nmea_output(parse_nmea_uri(uri, "--nmea-out"), "--nmea-out", false);
  out->write("$HEHDT,0.0,T*2F");
  out->write("$GPHDT,74.20,T*34");
  const auto got = read_lines(*in, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1], "$GPHDT,74.20,T*34");
}

}  // namespace
