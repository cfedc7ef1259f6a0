#pragma once
// A blocking WebSocket client for the view tests (Beast's own client, real loopback sockets).

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <cstdint>
#include <string>

namespace aerie::view::test {

struct WsClient {
  boost::asio::io_context io;
  boost::beast::websocket::stream<boost::asio::ip::tcp::socket> ws{io};
  boost::beast::flat_buffer buffer;

  explicit WsClient(std::uint16_t port) {
    ws.next_layer().connect(
        boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
    ws.handshake("127.0.0.1", "/ws");
  }
  std::string read_message(bool& text) {
    buffer.consume(buffer.size());
    ws.read(buffer);
    text = ws.got_text();
    return boost::beast::buffers_to_string(buffer.data());
  }
  void send(const std::string& text) {
    ws.text(true);
    ws.write(boost::asio::buffer(text));
  }
};

}  // namespace aerie::view::test
