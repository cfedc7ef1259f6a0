// The serial transport over pseudo-terminals: the test holds the master side, the transport
// opens the slave by its path, as it would a USB CDC device. A device that goes away and
// comes back is a pty whose master closes and a new pty behind the same path (a symlink, as
// udev's /dev/serial/by-id links are).

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "aerie/io/io_service.hpp"
#include "aerie/io/serial_port.hpp"
#include "aerie/io/test/helpers.hpp"

namespace aerie::io {
namespace {

class Serial : public test::IoTest {};

using test::receive_text;
using test::wait_for_state;
using test::wait_until;

// The master side of a pty pair; the slave is left for the transport to open by path.
class Pty {
 public:
  Pty() {
    int slave = -1;
    std::array<char, 128> name{};
    if (openpty(&master_, &slave, name.data(), nullptr, nullptr) == 0) {
      path_ = name.data();
      ::close(slave);
    }
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  ~Pty() { close(); }

  bool ok() const { return master_ >= 0; }
  const std::string& path() const { return path_; }
  void close() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  bool write(const std::string& text) const {
    return ::write(master_, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  }
  // Reads until `count` bytes have come or the timeout.
  std::string read(std::size_t count) const {
    std::string text;
    test::wait_until([&] {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 10) == 1) {
        std::array<char, 4096> buf{};
        const ssize_t n = ::read(master_, buf.data(), buf.size());
        if (n > 0) text.append(buf.data(), static_cast<std::size_t>(n));
      }
      return text.size() >= count;
    });
    return text;
  }

 private:
  int master_ = -1;
  std::string path_;
};

// A temporary folder for the device links.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "aerie-io-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Points `link` at `target`, replacing what it pointed at in one step.
void relink(const std::filesystem::path& link, const std::string& target) {
  const std::filesystem::path fresh = link.string() + ".new";
  std::filesystem::create_symlink(target, fresh);
  std::filesystem::rename(fresh, link);
}

TransportOptions quick() {
  TransportOptions o;
  o.retry_initial_s = 0.01;
  o.retry_max_s = 0.05;
  return o;
}

TEST_F(Serial, BytesBothWaysOverAPty) {
  const Pty pty;
  ASSERT_TRUE(pty.ok());
  auto port = io.open("serial://" + pty.path() + ":57600", quick());
  ASSERT_TRUE(wait_for_state(*port, LinkState::Connected)) << port->last_error();
  EXPECT_FALSE(port->peer().has_value());

  // Raw mode: no echo, no line buffering, CR and LF untouched, all 256 byte values.
  std::string all(256, '\0');
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<char>(i);
  ASSERT_TRUE(pty.write(all));
  EXPECT_EQ(receive_text(*port, all.size()), all);
  ASSERT_TRUE(port->send(all));
  EXPECT_EQ(pty.read(all.size()), all);

  ASSERT_TRUE(wait_until([&] { return port->counters().bytes_sent == all.size(); }));
  EXPECT_EQ(port->counters().bytes_received, all.size());
  EXPECT_EQ(port->counters().errors, 0u);
}

TEST(SerialPort, SetsStandardAndCustomBaudRates) {
  const Pty pty;
  ASSERT_TRUE(pty.ok());
  for (const std::uint32_t baud : {57600u, 250000u, 921600u, 1234567u}) {
    const int fd = ::open(pty.path().c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(fd, 0);
    EXPECT_EQ(configure_serial_port(fd, baud), "") << baud;
    EXPECT_EQ(serial_port_baud(fd), baud);
    ::close(fd);
  }
}

TEST_F(Serial, NonStandardBaudOpensAndRuns) {
  const Pty pty;
  ASSERT_TRUE(pty.ok());
  auto port = io.open("serial://" + pty.path() + ":250000", quick());
  ASSERT_TRUE(wait_for_state(*port, LinkState::Connected)) << port->last_error();
  // What the transport set is what the line reports to anyone who looks.
  const int fd = ::open(pty.path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(serial_port_baud(fd), 250000u);
  ::close(fd);
  ASSERT_TRUE(pty.write("at 250k"));
  EXPECT_EQ(receive_text(*port, 7), "at 250k");
}

TEST_F(Serial, NotATerminalIsAClearError) {
  const TempDir dir;
  const std::filesystem::path file = dir.path() / "plain-file";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
  }
  auto port = io.open("serial://" + file.string() + ":57600", quick());
  ASSERT_TRUE(wait_until([&] { return port->counters().errors >= 1; }));
  EXPECT_EQ(port->state(), LinkState::Waiting);
  EXPECT_EQ(port->last_error(), "cannot set up " + file.string() +
                                    " at 57600 bit/s: TCGETS2: Inappropriate ioctl for device");
}

TEST_F(Serial, DeviceThatAppearsLaterIsOpened) {
  const TempDir dir;
  const std::filesystem::path link = dir.path() / "ttyTEST";
  auto port = io.open("serial://" + link.string() + ":115200", quick());
  ASSERT_TRUE(wait_until([&] { return port->counters().errors >= 2; }));  // it keeps trying
  EXPECT_EQ(port->state(), LinkState::Waiting);
  EXPECT_EQ(port->last_error(), "cannot open " + link.string() + ": No such file or directory");
  EXPECT_FALSE(port->send("nobody"));

  const Pty pty;
  ASSERT_TRUE(pty.ok());
  relink(link, pty.path());
  ASSERT_TRUE(wait_for_state(*port, LinkState::Connected)) << port->last_error();
  ASSERT_TRUE(port->send("hello"));
  EXPECT_EQ(pty.read(5), "hello");
  EXPECT_EQ(port->counters().reconnects, 0u);
}

TEST_F(Serial, UnpluggedDeviceIsReopened) {
  const TempDir dir;
  const std::filesystem::path link = dir.path() / "ttyTEST";
  Pty first;
  ASSERT_TRUE(first.ok());
  relink(link, first.path());
  std::atomic<int> reconnecting{0};
  TransportOptions options = quick();
  options.on_state = [&](LinkState s, std::string_view) {
    if (s == LinkState::Reconnecting) ++reconnecting;
  };
  auto port = io.open("serial://" + link.string() + ":57600", options);
  ASSERT_TRUE(wait_for_state(*port, LinkState::Connected)) << port->last_error();
  ASSERT_TRUE(first.write("one"));
  EXPECT_EQ(receive_text(*port, 3), "one");

  first.close();  // the device goes away
  ASSERT_TRUE(wait_for_state(*port, LinkState::Reconnecting));
  EXPECT_EQ(reconnecting.load(), 1);
  EXPECT_FALSE(port->send("lost"));

  const Pty second;
  ASSERT_TRUE(second.ok());
  relink(link, second.path());
  ASSERT_TRUE(wait_for_state(*port, LinkState::Connected)) << port->last_error();
  EXPECT_EQ(port->counters().reconnects, 1u);
  ASSERT_TRUE(second.write("two"));
  EXPECT_EQ(receive_text(*port, 3), "two");
  ASSERT_TRUE(port->send("back"));
  EXPECT_EQ(second.read(4), "back");
}

}  // namespace
}  // namespace aerie::io
