#include "aerie/io/serial_port.hpp"

// The kernel's termios2 and its BOTHER flag, which glibc's <termios.h> does not offer; the
// two headers cannot be mixed, so this file uses the kernel's alone.
#include <asm/termbits.h>
#include <sys/ioctl.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

namespace aerie::io {

namespace {

// The rates that have their own B constant (asm/termbits.h).
constexpr std::array<std::pair<std::uint32_t, unsigned>, 30> kStandardRates = {{
    {50, B50},           {75, B75},           {110, B110},         {134, B134},
    {150, B150},         {200, B200},         {300, B300},         {600, B600},
    {1200, B1200},       {1800, B1800},       {2400, B2400},       {4800, B4800},
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000},
}};

std::string errno_text(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}

}  // namespace

std::string configure_serial_port(int fd, std::uint32_t baud_bps) {
  termios2 tio{};
  if (ioctl(fd, TCGETS2, &tio) != 0) return errno_text("TCGETS2");
  // What cfmakeraw() does, and 8N1 without flow control.
  tio.c_iflag &= ~static_cast<tcflag_t>(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL |
                                        IXON | IXOFF | IXANY | INPCK);
  tio.c_oflag &= ~static_cast<tcflag_t>(OPOST);
  tio.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CREAD | CLOCAL;
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  // Output and input speed: the input bits (above IBSHIFT) the same as the output's.
  tio.c_cflag &= ~static_cast<tcflag_t>(CBAUD | (CBAUD << IBSHIFT));
  unsigned code = BOTHER;
  for (const auto& [rate, b] : kStandardRates) {
    if (rate == baud_bps) code = b;
  }
  tio.c_cflag |= code | (code << IBSHIFT);
  tio.c_ispeed = baud_bps;
  tio.c_ospeed = baud_bps;
  if (ioctl(fd, TCSETS2, &tio) != 0) return errno_text("TCSETS2");
  // Bytes from before this open belong to nobody.
  if (ioctl(fd, TCFLSH, TCIOFLUSH) != 0) return errno_text("TCFLSH");
  // A driver may pick the nearest rate it has; within 3 % a UART still reads the bytes.
  const std::optional<std::uint32_t> got = serial_port_baud(fd);
  if (!got) return errno_text("TCGETS2");
  const double ratio = static_cast<double>(*got) / static_cast<double>(baud_bps);
  if (ratio < 0.97 || ratio > 1.03) {
    return "the device runs at " + std::to_string(*got) + " bit/s, not " + std::to_string(baud_bps);
  }
  return {};
}

std::optional<std::uint32_t> serial_port_baud(int fd) {
  termios2 tio{};
  if (ioctl(fd, TCGETS2, &tio) != 0) return std::nullopt;
  return tio.c_ospeed;
}

}  // namespace aerie::io
