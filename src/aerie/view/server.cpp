#include "aerie/view/server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "aerie/view/static_files.hpp"

namespace aerie::view {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using error_code = boost::system::error_code;

namespace {

constexpr std::size_t kMaxCloseReason = 120;  // a close frame's reason holds 123 bytes
constexpr std::size_t kMaxReplies = 32;       // replies waiting for a slow client
constexpr auto kHttpTimeout = std::chrono::seconds(30);

std::string short_reason(std::string why) {
  if (why.size() > kMaxCloseReason) why.resize(kMaxCloseReason);
  return why;
}

std::string_view path_of(std::string_view target) {
  return target.substr(0, target.find_first_of("?#"));
}

std::string_view target_of(const http::request<http::string_body>& request) {
  const auto t = request.target();
  return {t.data(), t.size()};
}

}  // namespace

bool parse_host_port(std::string_view text, ViewOptions& options, std::string& why) {
  std::string_view host = text;
  std::string_view port;
  if (!text.empty() && text.front() == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string_view::npos) {
      why = "missing ']' after the IPv6 address in '" + std::string(text) + "'";
      return false;
    }
    host = text.substr(1, close - 1);
    const std::string_view rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') {
        why = "expected ':PORT' after ']' in '" + std::string(text) + "'";
        return false;
      }
      port = rest.substr(1);
    }
  } else if (const std::size_t colon = text.rfind(':'); colon != std::string_view::npos) {
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (host.find(':') != std::string_view::npos) {
      why = "write an IPv6 address in brackets, e.g. [::1]:8765";
      return false;
    }
  }
  if (!host.empty()) options.host = std::string(host);
  if (text.find(':') != std::string_view::npos || !port.empty()) {
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string_view::npos) {
      why = "bad port '" + std::string(port) + "' (expected 0 to 65535, e.g. 127.0.0.1:8765)";
      return false;
    }
    const unsigned long value = std::stoul(std::string(port));
    if (value > 65535) {
      why = "port " + std::string(port) + " out of range (0 to 65535)";
      return false;
    }
    options.port = static_cast<std::uint16_t>(value);
  }
  return true;
}

class WsSession;

struct ViewServer::Impl {
  explicit Impl(ViewOptions o) : options(std::move(o)) {}

  ViewOptions options;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  std::thread thread;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::uint16_t bound_port = 0;
  bool loopback = true;
  bool running = false;
  ControlHandler control;

  // What publish_* hand over; taken by the sessions on the server's thread.
  mutable std::mutex mutex;
  std::shared_ptr<const std::string> hello = std::make_shared<const std::string>("{}");
  std::shared_ptr<const Bytes> frame;
  std::uint64_t frame_seq = 0;
  struct Text {
    std::uint64_t seq = 0;
    std::shared_ptr<const std::string> json;
  };
  std::map<std::string, Text> texts;
  std::uint64_t text_seq = 0;

  std::vector<std::weak_ptr<WsSession>> sessions;  // server thread only

  std::atomic<std::uint64_t> connections{0};
  std::atomic<std::size_t> open_clients{0};
  std::atomic<std::uint64_t> frames_sent{0};
  std::atomic<std::uint64_t> frames_skipped{0};
  std::atomic<std::uint64_t> malformed{0};

  void accept();
  void shutdown();
};

// One WebSocket client. Every member is used on the server's thread only.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, ViewServer::Impl& server)
      : ws_(std::move(socket)), timer_(ws_.get_executor()), server_(server) {}

  void run(http::request<http::string_body> request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kMaxControlBytes);
    request_ = std::move(request);  // kept until the handshake is answered
    ws_.async_accept(request_, [self = shared_from_this()](error_code ec) {
      if (ec) return;
      self->on_open();
    });
  }

  void close(websocket::close_code code, std::string reason) {
    if (closing_) return;
    closing_ = true;
    close_ = websocket::close_reason(code, short_reason(std::move(reason)));
    timer_.cancel();
    pump();
  }

 private:
  void on_open() {
    server_.connections.fetch_add(1);
    server_.open_clients.fetch_add(1);
    counted_ = true;
    server_.sessions.push_back(weak_from_this());
    {
      const std::lock_guard lock(server_.mutex);
      replies_.push_back(server_.hello);
    }
    read();
    tick();
    pump();
  }

  void read() {
    ws_.async_read(input_,
                   [self = shared_from_this()](error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(error_code ec) {
    if (ec) {
      // The client went away, or broke the protocol at the frame level (a message too large:
      // Beast has already sent the close frame).
      if (ec == websocket::error::message_too_big) server_.malformed.fetch_add(1);
      gone();
      return;
    }
    if (!ws_.got_text()) {
      server_.malformed.fetch_add(1);
      close(websocket::close_code::unknown_data, "binary messages are not accepted");
      return;
    }
    const std::string text = beast::buffers_to_string(input_.data());
    input_.consume(input_.size());
    Control control;
    std::string why;
    if (!parse_control(text, control, why)) {
      server_.malformed.fetch_add(1);
      close(websocket::close_code::policy_error, "malformed message: " + why);
      return;
    }
    std::string reply;
    if (server_.control) {
      reply = server_.control(control);
    } else {
      reply = error_message("playback controls apply to a recording (aerie replay FILE --view)");
    }
    if (!reply.empty() && replies_.size() < kMaxReplies) {
      replies_.push_back(std::make_shared<const std::string>(std::move(reply)));
    }
    read();
    pump();
  }

  void tick() {
    if (closing_) return;
    const auto period = std::chrono::duration<double>(1.0 / server_.options.stream_rate_hz);
    timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(period));
    timer_.async_wait([self = shared_from_this()](error_code ec) {
      if (ec) return;
      self->frame_due_ = true;
      self->pump();
      self->tick();
    });
  }

  // Writes the next thing due, one write at a time: replies, changed texts, then the frame.
  void pump() {
    if (writing_ || closed_) return;
    if (closing_) {
      closed_ = true;
      ws_.async_close(close_, [self = shared_from_this()](error_code) { self->gone(); });
      return;
    }
    if (replies_.empty()) collect_texts();
    if (!replies_.empty()) {
      out_text_ = replies_.front();
      replies_.pop_front();
      ws_.text(true);
      writing_ = true;
      ws_.async_write(
          asio::buffer(*out_text_),
          [self = shared_from_this()](error_code ec, std::size_t) { self->on_written(ec); });
      return;
    }
    if (!frame_due_) return;
    std::shared_ptr<const ViewServer::Bytes> frame;
    std::uint64_t seq = 0;
    {
      const std::lock_guard lock(server_.mutex);
      frame = server_.frame;
      seq = server_.frame_seq;
    }
    if (!frame || seq == frame_seen_) return;
    if (frame_seen_ != 0 && seq > frame_seen_ + 1) {
      server_.frames_skipped.fetch_add(seq - frame_seen_ - 1);
    }
    frame_seen_ = seq;
    frame_due_ = false;
    out_frame_ = std::move(frame);
    ws_.binary(true);
    writing_ = true;
    ws_.async_write(asio::buffer(*out_frame_),
                    [self = shared_from_this()](error_code ec, std::size_t) {
                      if (!ec) self->server_.frames_sent.fetch_add(1);
                      self->on_written(ec);
                    });
  }

  void collect_texts() {
    const std::lock_guard lock(server_.mutex);
    for (const auto& [kind, text] : server_.texts) {
      std::uint64_t& seen = texts_seen_[kind];
      if (text.seq != seen) {
        seen = text.seq;
        replies_.push_back(text.json);
      }
    }
  }

  void on_written(error_code ec) {
    writing_ = false;
    out_text_.reset();
    out_frame_.reset();
    if (ec) {
      gone();
      return;
    }
    pump();
  }

  void gone() {
    closed_ = true;
    closing_ = true;
    timer_.cancel();
    if (counted_) {
      counted_ = false;
      server_.open_clients.fetch_sub(1);
    }
  }

  websocket::stream<beast::tcp_stream> ws_;
  http::request<http::string_body> request_;
  asio::steady_timer timer_;
  ViewServer::Impl& server_;
  beast::flat_buffer input_;
  std::deque<std::shared_ptr<const std::string>> replies_;
  std::map<std::string, std::uint64_t> texts_seen_;
  std::uint64_t frame_seen_ = 0;
  std::shared_ptr<const std::string> out_text_;
  std::shared_ptr<const ViewServer::Bytes> out_frame_;
  websocket::close_reason close_;
  bool writing_ = false;
  bool frame_due_ = true;
  bool closing_ = false;
  bool closed_ = false;
  bool counted_ = false;
};

// One HTTP connection: requests for the app's files until it closes or asks for /ws.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, ViewServer::Impl& server)
      : stream_(std::move(socket)), server_(server) {}

  void read() {
    parser_.emplace();
    parser_->body_limit(8192);
    stream_.expires_after(kHttpTimeout);
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(error_code ec) {
    if (ec == http::error::end_of_stream) {
      error_code ignored;
      stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
      return;
    }
    if (ec) return;
    http::request<http::string_body> request = parser_->release();
    if (websocket::is_upgrade(request)) {
      if (path_of(target_of(request)) == "/ws") {
        stream_.expires_never();
        std::make_shared<WsSession>(stream_.release_socket(), server_)->run(std::move(request));
        return;
      }
      text_reply(request, http::status::not_found, "WebSocket endpoint is /ws\n");
      return;
    }
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      text_reply(request, http::status::method_not_allowed, "only GET and HEAD\n");
      return;
    }
    const ResolvedPath resolved = resolve_target(server_.options.root, target_of(request));
    if (resolved.status != ResolvedPath::Status::Ok) {
      const http::status status =
          resolved.status == ResolvedPath::Status::BadRequest  ? http::status::bad_request
          : resolved.status == ResolvedPath::Status::Forbidden ? http::status::forbidden
                                                               : http::status::not_found;
      text_reply(request, status, resolved.why + "\n");
      return;
    }
    error_code file_ec;
    http::file_body::value_type body;
    body.open(resolved.file.c_str(), beast::file_mode::scan, file_ec);
    if (file_ec) {
      text_reply(request, http::status::not_found, "cannot open the file\n");
      return;
    }
    const std::uint64_t size = body.size();
    auto response = std::make_shared<http::response<http::file_body>>(
        std::piecewise_construct, std::make_tuple(std::move(body)),
        std::make_tuple(http::status::ok, request.version()));
    response->set(http::field::content_type, std::string(mime_type(resolved.file)));
    response->set(http::field::cache_control, "no-cache");
    response->set("X-Content-Type-Options", "nosniff");
    response->content_length(size);
    response->keep_alive(request.keep_alive());
    if (request.method() == http::verb::head) {
      // Headers only; a file body cannot be left out, so an empty string body takes its place.
      auto head =
          std::make_shared<http::response<http::empty_body>>(http::status::ok, request.version());
      head->base() = response->base();
      head->content_length(size);
      send(head, request.keep_alive());
      return;
    }
    send(response, request.keep_alive());
  }

  void text_reply(const http::request<http::string_body>& request, http::status status,
                  std::string text) {
    auto response = std::make_shared<http::response<http::string_body>>(status, request.version());
    response->set(http::field::content_type, "text/plain; charset=utf-8");
    response->set("X-Content-Type-Options", "nosniff");
    if (request.method() != http::verb::head) response->body() = std::move(text);
    response->keep_alive(request.keep_alive());
    response->prepare_payload();
    send(response, request.keep_alive());
  }

  template <class Response>
  void send(std::shared_ptr<Response> response, bool keep_alive) {
    http::async_write(
        stream_, *response,
        [self = shared_from_this(), response, keep_alive](error_code ec, std::size_t) {
          if (ec) return;
          if (!keep_alive) {
            error_code ignored;
            self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
            return;
          }
          self->read();
        });
  }

  beast::tcp_stream stream_;
  ViewServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

void ViewServer::Impl::accept() {
  acceptor.async_accept([this](error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->read();
    accept();
  });
}

void ViewServer::Impl::shutdown() {
  error_code ignored;
  acceptor.close(ignored);
  for (const std::weak_ptr<WsSession>& weak : sessions) {
    if (const auto session = weak.lock()) {
      session->close(websocket::close_code::going_away, "aerie is stopping");
    }
  }
  sessions.clear();
}

ViewServer::ViewServer(ViewOptions options) : impl_(std::make_shared<Impl>(std::move(options))) {}

ViewServer::~ViewServer() {
  stop();
}

void ViewServer::start() {
  Impl& s = *impl_;
  if (s.running) return;
  if (!(s.options.stream_rate_hz > 0.0)) throw ViewError("the viewer's stream rate must be > 0");
  const std::string where = s.options.host + ":" + std::to_string(s.options.port);
  error_code ec;
  tcp::resolver resolver(s.io);
  const auto results =
      resolver.resolve(s.options.host, std::to_string(s.options.port),
                       tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec || results.empty()) {
    throw ViewError("cannot listen on " + where + ": " +
                    (ec ? ec.message() : std::string("no address")));
  }
  const tcp::endpoint endpoint = results.begin()->endpoint();
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    error_code ignored;
    s.acceptor.close(ignored);
    throw ViewError("cannot listen on " + where + ": " + ec.message());
  }
  s.bound_port = s.acceptor.local_endpoint().port();
  s.loopback = endpoint.address().is_loopback();
  s.work.emplace(s.io.get_executor());
  s.accept();
  s.running = true;
  s.thread = std::thread([impl = impl_] { impl->io.run(); });
}

void ViewServer::stop() {
  Impl& s = *impl_;
  if (!s.running) return;
  s.running = false;
  asio::post(s.io, [&s] { s.shutdown(); });
  s.work.reset();
  // Clients have a moment to get their close frame; one that does not read is cut off.
  for (int i = 0; i < 50 && !s.io.stopped(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  s.io.stop();
  if (s.thread.joinable()) s.thread.join();
}

std::uint16_t ViewServer::port() const {
  return impl_->bound_port;
}

std::string ViewServer::url() const {
  const std::string& host = impl_->options.host;
  const bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port()) + "/";
}

bool ViewServer::loopback_only() const {
  return impl_->loopback;
}

const ViewOptions& ViewServer::options() const {
  return impl_->options;
}

void ViewServer::set_hello(std::string json) {
  auto text = std::make_shared<const std::string>(std::move(json));
  const std::lock_guard lock(impl_->mutex);
  impl_->hello = std::move(text);
}

void ViewServer::set_control_handler(ControlHandler handler) {
  impl_->control = std::move(handler);
}

void ViewServer::publish_frame(std::shared_ptr<const Bytes> frame) {
  const std::lock_guard lock(impl_->mutex);
  impl_->frame = std::move(frame);
  ++impl_->frame_seq;
}

void ViewServer::publish_text(const std::string& kind, std::string json) {
  auto text = std::make_shared<const std::string>(std::move(json));
  const std::lock_guard lock(impl_->mutex);
  Impl::Text& slot = impl_->texts[kind];
  slot.seq = ++impl_->text_seq;
  slot.json = std::move(text);
}

std::uint64_t ViewServer::connections() const {
  return impl_->connections.load();
}
std::size_t ViewServer::clients() const {
  return impl_->open_clients.load();
}
std::uint64_t ViewServer::frames_sent() const {
  return impl_->frames_sent.load();
}
std::uint64_t ViewServer::frames_skipped() const {
  return impl_->frames_skipped.load();
}
std::uint64_t ViewServer::malformed_closed() const {
  return impl_->malformed.load();
}

}  // namespace aerie::view
