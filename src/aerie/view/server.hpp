#pragma once
// ViewServer: the viewer's HTTP and WebSocket server (Boost.Beast) on a thread of its own.
//
//   ViewServer server({.host = "127.0.0.1", .port = 8765, .root = "web/dist"});
//   server.start();                         // binds (throws ViewError), then runs its thread
//   server.set_hello(json);                 // static info, sent first to every new client
//   server.publish_frame(bytes);            // any thread: the newest frame message
//   server.publish_text("stats", json);     // any thread: the newest text of that kind
//   server.stop();                          // or let the destructor do it
//
// HTTP: GET and HEAD of the app's files under `root` (static_files.hpp decides which; a
// refusal is 400, 403 or 404 with the reason), 405 for other methods. WebSocket on /ws:
// each client gets the hello, then at most `stream_rate_hz` times a second the newest frame
// message it has not seen and the newest text of each kind that changed. A client slower than
// that misses frames (counted in frames_skipped()), it never queues them. The browser's
// messages (protocol.hpp) go to the control handler on the server's thread; a malformed one
// closes that connection with the reason, and the others go on. Nothing here blocks the
// caller of publish_*: they take one short lock to swap a pointer.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerie/view/protocol.hpp"

namespace aerie::view {

// The server could not start (bad address, port in use); what() says which and why.
class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ViewOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8765;   // 0: any free port (port() tells which)
  std::filesystem::path root;  // the built app (web/dist)
  double stream_rate_hz = 30.0;
};

// "HOST:PORT", "[V6]:PORT", "HOST" or ":PORT" into `options`; false and `why` on a bad form.
bool parse_host_port(std::string_view text, ViewOptions& options, std::string& why);

class ViewServer final {
 public:
  using Bytes = std::vector<std::uint8_t>;
  // Called on the server's thread with each valid control message; returns the JSON text to
  // send back to that client (e.g. an error or the new playback state), or empty.
  using ControlHandler = std::function<std::string(const Control&)>;

  explicit ViewServer(ViewOptions options);
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;
  ~ViewServer();

  // Resolves and binds the address and starts the thread. Throws ViewError.
  void start();
  // Closes every connection (going away) and joins the thread. Idempotent.
  void stop();

  std::uint16_t port() const;  // after start()
  std::string url() const;     // http://HOST:PORT/
  bool loopback_only() const;  // the bound address is a loopback address
  const ViewOptions& options() const;

  void set_hello(std::string json);
  void set_control_handler(ControlHandler handler);  // before start()
  void publish_frame(std::shared_ptr<const Bytes> frame);
  void publish_text(const std::string& kind, std::string json);

  std::uint64_t connections() const;  // WebSocket clients accepted so far
  std::size_t clients() const;        // open now
  std::uint64_t frames_sent() const;  // frame messages written, all clients
  std::uint64_t frames_skipped()
      const;  // newer frames replaced older ones before a client saw them
  std::uint64_t malformed_closed() const;  // connections closed for a malformed message

  struct Impl;  // server.cpp's; public so that its session classes can name it

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace aerie::view
