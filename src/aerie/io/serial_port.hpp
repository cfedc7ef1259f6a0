#pragma once
// Serial line settings on Linux, through termios2 so that any baud rate can be set: a standard
// rate (9600, 57600, 115200, 921600, ...) through its B constant, any other (250000, 1500000)
// through BOTHER with the rate in bit/s, on USB CDC, UART and pseudo-terminal alike. Plain
// functions on a file descriptor, used by the serial transport on the I/O thread.

#include <cstdint>
#include <optional>
#include <string>

namespace aerie::io {

// Puts the open terminal `fd` into raw mode (no echo, no line editing, no translation of
// bytes, no signals), 8 data bits, no parity, 1 stop bit, no hardware or software flow
// control, receiver on, modem lines ignored, at `baud_bps` both ways; discards what was
// pending either way, then reads the speed back. Empty on success, else why not
// ("TCSETS2: Invalid argument", "the device runs at 230400 bit/s, not 250000").
std::string configure_serial_port(int fd, std::uint32_t baud_bps);

// The output speed of the open terminal `fd` in bit/s, or nullopt (errno set).
std::optional<std::uint32_t> serial_port_baud(int fd);

}  // namespace aerie::io
