#pragma once
// IoService: the one I/O thread. It owns one Boost.Asio io_context and the thread that runs
// it; every Transport opened from it does all its system calls (open, bind, connect, read,
// write, close, name lookup) there, so a simulation frame never waits for I/O.
//
//   IoService io;
//   io.start();
//   auto link = io.open("udpin://0.0.0.0:14540");   // or open(endpoint, options)
//   link->send(bytes);                             // any thread, never blocks
//   ...
//   io.stop();                                     // or let the destructor do it
//
// start() and stop() are explicit and are called from one controlling thread, never from the
// I/O thread. Transports may be opened before start(); they set themselves up once the
// thread runs. stop() closes every transport (each tells on_state it is Closed, then calls no
// callback any more), lets the I/O thread finish what was cancelled and joins it; a hostname lookup
// in progress is waited for. The service may be started again; transports closed by stop() stay
// closed. A Transport may outlive its IoService: it is then Closed and send() drops. The header
// holds nothing of Asio, so users do not compile it.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "aerie/io/transport.hpp"
#include "aerie/io/url.hpp"

namespace aerie::io {

namespace detail {
struct Loop;
}

// A URL that parse_url() refused; what() is parse_url()'s message.
class UrlError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class IoService final {
 public:
  IoService();
  IoService(const IoService&) = delete;
  IoService& operator=(const IoService&) = delete;
  ~IoService();  // stop()

  // Starts the I/O thread; does nothing if it runs already.
  void start();
  // Closes every transport and joins the I/O thread (see above); does nothing if stopped.
  // Throws std::logic_error when called on the I/O thread.
  void stop();
  bool running() const;

  // Opens a transport on this service's I/O thread; returns at once (the transport starts
  // Waiting and sets itself up on the I/O thread). The URL form throws UrlError.
  std::unique_ptr<Transport> open(const Endpoint& endpoint, TransportOptions options = {});
  std::unique_ptr<Transport> open(std::string_view url, TransportOptions options = {});

  // Runs `fn` on the I/O thread, after what is already queued there (once the thread runs).
  void post(std::function<void()> fn);
  // True on the I/O thread.
  bool on_io_thread() const;

 private:
  std::shared_ptr<detail::Loop> loop_;
};

}  // namespace aerie::io
