// The viewer's server over real loopback sockets, with Beast's own HTTP and WebSocket clients.
#include "aerie/view/server.hpp"

#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

namespace aerie::view {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace fs = std::filesystem;
using tcp = asio::ip::tcp;

class ViewServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() /
            ("aerie_view_server_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(base_);
    fs::create_directories(base_ / "dist" / "assets");
    std::ofstream(base_ / "dist" / "index.html") << "<!doctype html><title>aerie</title>";
    std::ofstream(base_ / "dist" / "assets" / "index-1.js") << "console.log(1)";
    std::ofstream(base_ / "dist" / "assets" / "index-1.css") << "body{}";
    std::ofstream(base_ / "secret.txt") << "keep out";
    ViewOptions o;
    o.host = "127.0.0.1";
    o.port = 0;
    o.root = base_ / "dist";
    o.stream_rate_hz = 100.0;
    server_ = std::make_unique<ViewServer>(o);
    server_->set_hello(R"({"type":"hello","players":[]})");
    server_->start();
  }
  void TearDown() override {
    server_->stop();
    fs::remove_all(base_);
  }

  http::response<http::string_body> get(const std::string& target,
                                        http::verb verb = http::verb::get) {
    asio::io_context io;
    beast::tcp_stream stream(io);
    stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), server_->port()));
    http::request<http::string_body> request(verb, target, 11);
    request.set(http::field::host, "127.0.0.1");
    http::write(stream, request);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    if (verb == http::verb::head) parser.skip(true);
    http::read(stream, buffer, parser);
    return parser.release();
  }

  // A WebSocket client that has read the hello.
  struct Client {
    asio::io_context io;
    websocket::stream<tcp::socket> ws{io};
    beast::flat_buffer buffer;

    std::string read_message(bool& text) {
      buffer.consume(buffer.size());
      ws.read(buffer);
      text = ws.got_text();
      return beast::buffers_to_string(buffer.data());
    }
  };
  // Reads what is still on its way (the newest frame) until the server's close arrives.
  static websocket::close_code read_until_closed(Client& c) {
    bool text = false;
    for (int i = 0; i < 10; ++i) {
      try {
        c.read_message(text);
      } catch (const boost::system::system_error& e) {
        EXPECT_EQ(e.code(), websocket::error::closed) << e.what();
        return static_cast<websocket::close_code>(c.ws.reason().code);
      }
    }
    ADD_FAILURE() << "the connection was not closed";
    return websocket::close_code::none;
  }

  std::unique_ptr<Client> connect() {
    auto c = std::make_unique<Client>();
    c->ws.next_layer().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), server_->port()));
    c->ws.handshake("127.0.0.1", "/ws");
    bool text = false;
    const std::string hello = c->read_message(text);
    EXPECT_TRUE(text);
    EXPECT_EQ(hello, R"({"type":"hello","players":[]})");
    return c;
  }

  fs::path base_;
  std::unique_ptr<ViewServer> server_;
};

TEST_F(ViewServerTest, ServesFilesWithTheirMimeTypes) {
  const auto index = get("/");
  EXPECT_EQ(index.result(), http::status::ok);
  EXPECT_EQ(index[http::field::content_type], "text/html; charset=utf-8");
  EXPECT_EQ(index.body(), "<!doctype html><title>aerie</title>");
  const auto js = get("/assets/index-1.js");
  EXPECT_EQ(js.result(), http::status::ok);
  EXPECT_EQ(js[http::field::content_type], "text/javascript; charset=utf-8");
  EXPECT_EQ(js["X-Content-Type-Options"], "nosniff");
  EXPECT_EQ(get("/assets/index-1.css")[http::field::content_type], "text/css; charset=utf-8");
  const auto head = get("/index.html", http::verb::head);
  EXPECT_EQ(head.result(), http::status::ok);
  EXPECT_EQ(head[http::field::content_length], "35");
  EXPECT_TRUE(head.body().empty());
}

TEST_F(ViewServerTest, RefusesPathsOutsideTheApp) {
  for (const char* target :
       {"/../secret.txt", "/%2e%2e/secret.txt", "/assets/%2E%2E%2F..%2Fsecret.txt", "//etc/passwd",
        "/..%5csecret.txt"}) {
    const auto r = get(target);
    EXPECT_EQ(r.result(), http::status::forbidden) << target;
    EXPECT_EQ(r.body().find("keep out"), std::string::npos) << target;
  }
  EXPECT_EQ(get("/etc/passwd").result(), http::status::not_found);
  EXPECT_EQ(get("/bad%zz").result(), http::status::bad_request);
  EXPECT_EQ(get("/index.html", http::verb::post).result(), http::status::method_not_allowed);
}

TEST_F(ViewServerTest, StreamsTheNewestFrameToEveryClient) {
  auto a = connect();
  auto b = connect();
  server_->publish_frame(std::make_shared<const ViewServer::Bytes>(ViewServer::Bytes{1, 2, 3}));
  for (Client* c : {a.get(), b.get()}) {
    bool text = true;
    EXPECT_EQ(c->read_message(text), std::string("\x01\x02\x03", 3));
    EXPECT_FALSE(text);
  }
  server_->publish_text("stats", R"({"type":"stats"})");
  bool text = false;
  EXPECT_EQ(a->read_message(text), R"({"type":"stats"})");
  EXPECT_TRUE(text);
  EXPECT_EQ(server_->clients(), 2U);
}

TEST_F(ViewServerTest, MalformedMessageClosesOnlyThatConnection) {
  auto bad = connect();
  auto good = connect();
  bad->ws.write(asio::buffer(std::string("{not json")));
  bool text = false;
  EXPECT_EQ(read_until_closed(*bad), websocket::close_code::policy_error);
  EXPECT_EQ(std::string(bad->ws.reason().reason.c_str()), "malformed message: not JSON");

  // The other client still gets frames and answers.
  server_->publish_frame(std::make_shared<const ViewServer::Bytes>(ViewServer::Bytes{7}));
  EXPECT_EQ(good->read_message(text), "\x07");
  good->ws.write(asio::buffer(std::string(R"({"type":"pause"})")));
  const std::string reply = good->read_message(text);
  EXPECT_TRUE(text);
  EXPECT_NE(reply.find(R"("type":"error")"), std::string::npos) << reply;
  EXPECT_NE(reply.find("recording"), std::string::npos) << reply;
  EXPECT_EQ(server_->malformed_closed(), 1U);
  for (int i = 0; i < 200 && server_->clients() != 1U; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(server_->clients(), 1U);

  // A binary message and an oversized one close their connections too.
  auto binary = connect();
  binary->ws.binary(true);
  binary->ws.write(asio::buffer(std::string("\x01\x02")));
  EXPECT_EQ(read_until_closed(*binary), websocket::close_code::unknown_data);
  auto big = connect();
  big->ws.write(asio::buffer(std::string(kMaxControlBytes + 10, ' ')));
  EXPECT_EQ(read_until_closed(*big), websocket::close_code::too_big);

  server_->publish_frame(std::make_shared<const ViewServer::Bytes>(ViewServer::Bytes{8}));
  EXPECT_EQ(good->read_message(text), "\x08");
}

TEST_F(ViewServerTest, ControlsReachTheHandler) {
  server_->stop();
  ViewOptions o = server_->options();
  server_ = std::make_unique<ViewServer>(o);
  server_->set_hello(R"({"type":"hello","players":[]})");
  std::vector<Control::Kind> got;
  server_->set_control_handler([&got](const Control& c) {
    got.push_back(c.kind);
    return std::string(R"({"type":"playback","speed":)") + std::to_string(c.speed) + "}";
  });
  server_->start();
  auto c = connect();
  c->ws.write(asio::buffer(std::string(R"({"type":"speed","speed":4})")));
  bool text = false;
  EXPECT_EQ(c->read_message(text), R"({"type":"playback","speed":4.000000})");
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0], Control::Kind::Speed);
}

TEST(ViewAddress, ParsesHostAndPort) {
  ViewOptions o;
  std::string why;
  ASSERT_TRUE(parse_host_port("0.0.0.0:9000", o, why)) << why;
  EXPECT_EQ(o.host, "0.0.0.0");
  EXPECT_EQ(o.port, 9000);
  ASSERT_TRUE(parse_host_port("[::1]:8766", o, why)) << why;
  EXPECT_EQ(o.host, "::1");
  EXPECT_EQ(o.port, 8766);
  ASSERT_TRUE(parse_host_port(":0", o, why)) << why;
  EXPECT_EQ(o.port, 0);
  EXPECT_FALSE(parse_host_port("127.0.0.1:70000", o, why));
  EXPECT_EQ(why, "port 70000 out of range (0 to 65535)");
  EXPECT_FALSE(parse_host_port("127.0.0.1:http", o, why));
  EXPECT_FALSE(parse_host_port("::1:80", o, why));
  EXPECT_EQ(why, "write an IPv6 address in brackets, e.g. [::1]:8765");
}

TEST(ViewAddress, RefusesAPortInUse) {
  ViewOptions o;
  o.port = 0;
  ViewServer first(o);
  first.start();
  o.port = first.port();
  ViewServer second(o);
  try {
    second.start();
    ADD_FAILURE() << "a second server on the same port should be refused";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(o.port)),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(first.loopback_only());
}

}  // namespace
}  // namespace aerie::view
