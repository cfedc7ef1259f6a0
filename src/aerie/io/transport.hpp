#pragma once
// A Transport is one link to the outside: a serial port, a UDP socket or a TCP connection,
// opened from a URL (url.hpp) by an IoService (io_service.hpp), whose one I/O thread does all
// of its system calls.
//
// Threads
//   - send(), drain(), state(), last_error(), counters(), peer() and local_port() may be called
//     from any thread at any time and never wait for I/O: send() copies the bytes into a
//     bounded queue and, when the queue was idle, wakes the I/O thread (Asio's post); it makes
//     no I/O system call and never blocks. A full queue, or no peer to send to, drops the
//     bytes and counts them.
//   - Received data reaches the caller in one of two ways, chosen when the transport opens:
//     TransportOptions::on_receive, called on the I/O thread for each datagram or read, or a
//     bounded inbox that drain() empties from any thread without waiting for I/O.
//   - on_state is called on the I/O thread whenever state() changes.
//   - Destroying the Transport closes it and returns once no callback of it can run any more
//     (unless it is destroyed on the I/O thread itself, inside a callback: then it returns at
//     once and no further callback runs).
//
// What a packet is
//   - UDP: one datagram; its boundaries are kept and `from` is its sender.
//   - TCP and serial: a byte stream; a packet is what one read returned, and only the order
//     of the bytes means anything (a MAVLink parser consumes them as a stream). `from` is the
//     TCP peer, empty for serial.
//
// Link state and what each transport does without a peer
//   Waiting: set up, no peer yet (udpin before its first datagram, tcpin listening, tcpout
//     before its first connection, serial before the device first opened, or any transport
//     whose socket could not be set up yet: it retries). Connected: bytes can go out.
//     Reconnecting: had a peer or device and lost it, and is getting it back. Closed: closed,
//     or its IoService stopped; it never comes back.
//   - udpin: binds (joining the group if HOST is a multicast address); Connected from the
//     first datagram on, replies go to the sender of the latest datagram.
//   - udpout: Connected once its socket is open; sends to HOST:PORT (SO_BROADCAST is set, so
//     a broadcast address works; a multicast group gets TTL multicast_ttl and, if given, the
//     interface multicast_interface); receives whatever is sent to its local port.
//   - tcpin: listens; each accepted connection becomes the peer, replacing the previous one
//     (a peer that went away without a word is replaced by its next connection).
//   - tcpout: connects, and after a refusal, a timeout or a lost connection tries again after
//     retry_initial_s, doubling up to retry_max_s.
//   - serial: opens the device (raw 8N1, no flow control, the URL's baud rate; see
//     serial_port.hpp); when it fails or the device goes away (a USB unplug), tries again on
//     the same backoff, so a replugged device comes back.
//   Whatever is queued when a peer is lost is dropped and counted as dropped_no_peer.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/io/url.hpp"

namespace aerie::io {

enum class LinkState : std::uint8_t { Waiting, Connected, Reconnecting, Closed };

// "waiting", "connected", "reconnecting", "closed".
const char* link_state_name(LinkState state);

// An IP address and port; empty (size 0) for a serial device.
struct PeerAddress {
  std::array<std::uint8_t, 16> ip{};  // network byte order; IPv4 uses the first 4 bytes
  std::uint8_t ip_size = 0;           // 0 (none), 4 or 16
  std::uint16_t port = 0;

  bool empty() const { return ip_size == 0; }
  // "127.0.0.1:14550", "[::1]:14550", or "" when empty.
  std::string to_string() const;
  bool operator==(const PeerAddress&) const = default;
};

// Everything counts from the transport's opening; each value is read atomically on its own.
struct Counters {
  std::uint64_t bytes_sent = 0;    // handed to the kernel
  std::uint64_t packets_sent = 0;  // send() calls whose bytes all went out
  std::uint64_t bytes_received = 0;
  std::uint64_t packets_received = 0;    // datagrams, or reads of a stream
  std::uint64_t dropped_queue_full = 0;  // send() refused: the send queue was full
  std::uint64_t dropped_no_peer = 0;     // send() refused, or queued and lost: no peer
  std::uint64_t dropped_inbox_full = 0;  // received, but the inbox was full
  // Failed system calls (open, bind, connect, read, write, name lookup), callbacks that threw.
  std::uint64_t errors = 0;
  std::uint64_t reconnects = 0;  // times a peer or device came back after the first
};

struct Packet {
  std::vector<std::uint8_t> bytes;
  PeerAddress from;
};

struct TransportOptions {
  // Called on the I/O thread with each datagram or read; the bytes are valid only during the
  // call. Set it, or leave it empty and drain() the inbox.
  std::function<void(std::span<const std::uint8_t> bytes, const PeerAddress& from)> on_receive;
  // Called on the I/O thread when the state changes; `error` is last_error() at that moment.
  std::function<void(LinkState state, std::string_view error)> on_state;

  std::size_t send_queue_packets = 256;        // send() calls waiting for the I/O thread
  std::size_t send_queue_bytes = 1024 * 1024;  // and the bytes they hold
  std::size_t inbox_packets = 4096;            // packets waiting for drain()

  double retry_initial_s = 0.1;    // first wait before reopening, reconnecting or rebinding
  double retry_max_s = 2.0;        // the wait doubles up to this
  double connect_timeout_s = 5.0;  // tcpout: a connection attempt longer than this fails

  // Multicast: the IPv4 address of the interface to join the group on (udpin) and to send
  // it from (udpout); empty lets the kernel choose by its routes.
  std::string multicast_interface;
  int multicast_ttl = 1;  // udpout to a group: how many routers it may cross
};

class Transport {
 public:
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  virtual ~Transport() = default;

  // Any thread. Queues a copy of `bytes` as one datagram (UDP) or as the next bytes of the
  // stream; true if queued. False, counted, if there is no peer (see above) or the queue is
  // full. An empty span is ignored (true).
  virtual bool send(std::span<const std::uint8_t> bytes) = 0;
  bool send(std::string_view text) {
    return send(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  }

  // Any thread. Appends every packet received since the last call to `out`, oldest first,
  // and returns how many; always 0 when on_receive is set.
  virtual std::size_t drain(std::vector<Packet>& out) = 0;

  virtual LinkState state() const = 0;
  // The reason of the last failure ("cannot open /dev/ttyACM0: No such file or directory",
  // "connect to 127.0.0.1:5760: Connection refused"), empty if none so far.
  virtual std::string last_error() const = 0;
  virtual Counters counters() const = 0;
  // udpout: HOST:PORT once resolved; udpin: the latest sender; TCP: the connected peer.
  virtual std::optional<PeerAddress> peer() const = 0;
  // The local port of the socket once bound (so udpin/tcpin on port 0 can be found), else 0.
  virtual std::uint16_t local_port() const = 0;
  virtual const Endpoint& endpoint() const = 0;
};

}  // namespace aerie::io
