// UDP backend: udpin (bind, reply to the latest sender, join a multicast group) and udpout
// (send to one address, broadcast allowed, receive replies on the same socket).

#include <boost/asio/error.hpp>
#include <boost/asio/ip/multicast.hpp>
#include <boost/asio/ip/udp.hpp>

#include "aerie/io/channel.hpp"

namespace aerie::io::detail {

namespace {

using boost::asio::ip::udp;

class UdpChannel final : public Channel {
 public:
  using Channel::Channel;

 private:
  void do_begin() override {
    resolve<udp>(resolver_, [ch = self<UdpChannel>()](const std::vector<udp::endpoint>& all) {
      ch->open_socket(all.front());
    });
  }

  void open_socket(const udp::endpoint& where) {
    const boost::asio::ip::address& address = where.address();
    const bool listens = endpoint().scheme == Scheme::UdpIn;
    const bool multicast = address.is_multicast();
    const std::string where_text = to_text(address, where.port());
    socket_.emplace(ctx());
    std::string step = "open UDP socket";
    boost::system::error_code ec;
    socket_->open(where.protocol(), ec);
    if (!ec && address.is_v4()) socket_->set_option(udp::socket::broadcast(true), ec);
    if (!ec && listens) {
      if (multicast) {
        // A group is received on its port at any local address; others may listen too.
        step = "bind " + where_text;
        socket_->set_option(udp::socket::reuse_address(true), ec);
        const auto any = address.is_v4()
                             ? boost::asio::ip::address(boost::asio::ip::address_v4::any())
                             : boost::asio::ip::address(boost::asio::ip::address_v6::any());
        if (!ec) socket_->bind(udp::endpoint(any, where.port()), ec);
        if (!ec) {
          step = "join multicast group " + address.to_string();
          join_group(address, ec);
        }
      } else {
        step = "bind " + where_text;
        socket_->bind(where, ec);
      }
    } else if (!ec) {
      step = "bind a local port for " + where_text;
      const auto any = address.is_v4() ? udp::endpoint(udp::v4(), 0) : udp::endpoint(udp::v6(), 0);
      socket_->bind(any, ec);
      if (!ec && multicast) {
        step = "set multicast options for " + where_text;
        socket_->set_option(boost::asio::ip::multicast::hops(options().multicast_ttl), ec);
        if (!ec) socket_->set_option(boost::asio::ip::multicast::enable_loopback(true), ec);
        if (!ec && address.is_v4() && !options().multicast_interface.empty()) {
          const auto iface = interface_address(ec);
          if (!ec) socket_->set_option(boost::asio::ip::multicast::outbound_interface(iface), ec);
        }
      }
    }
    if (ec) {
      fail(step, ec);
      socket_.reset();
      retry_later([ch = self<UdpChannel>()] { ch->do_begin(); });
      return;
    }
    set_local_port(socket_->local_endpoint(ec).port());
    if (!listens) {
      target_ = where;
      set_peer(to_peer(address, where.port()));
      link_up();
      if (closed()) return;  // on_state closed the transport
    }
    receive();
  }

  void join_group(const boost::asio::ip::address& group, boost::system::error_code& ec) {
    if (group.is_v6()) {
      socket_->set_option(boost::asio::ip::multicast::join_group(group), ec);
      return;
    }
    const auto iface = options().multicast_interface.empty() ? boost::asio::ip::address_v4::any()
                                                             : interface_address(ec);
    if (!ec) {
      socket_->set_option(boost::asio::ip::multicast::join_group(group.to_v4(), iface), ec);
    }
  }

  boost::asio::ip::address_v4 interface_address(boost::system::error_code& ec) const {
    return boost::asio::ip::make_address_v4(options().multicast_interface, ec);
  }

  void receive() {
    socket_->async_receive_from(
        boost::asio::buffer(rx_), sender_,
        [ch = self<UdpChannel>()](const boost::system::error_code& ec, std::size_t n) {
          if (ch->closed()) return;
          if (ec) {
            // Not expected on an unconnected socket: start again with a new one.
            ch->fail("receive", ec);
            ch->socket_.reset();
            ch->has_target_ = false;
            ch->link_down("receive: " + ec.message());
            ch->retry_later([ch] { ch->do_begin(); });
            return;
          }
          const PeerAddress from = to_peer(ch->sender_.address(), ch->sender_.port());
          if (ch->endpoint().scheme == Scheme::UdpIn) {
            // Replies go to whoever spoke last.
            if (!ch->has_target_ || ch->target_ != ch->sender_) {
              ch->target_ = ch->sender_;
              ch->set_peer(from);
            }
            if (!ch->has_target_) {
              ch->has_target_ = true;
              ch->link_up();
              if (ch->closed()) return;
            }
          }
          ch->deliver(std::span(ch->rx_.data(), n), from);
          if (!ch->closed()) ch->receive();
        });
  }

  void do_write(const std::vector<std::uint8_t>& bytes) override {
    socket_->async_send_to(
        boost::asio::buffer(bytes), target_,
        [ch = self<UdpChannel>()](const boost::system::error_code& ec, std::size_t n) {
          if (ch->closed()) return;
          const bool aborted = ec == boost::asio::error::operation_aborted;  // socket reopened
          if (ec && !aborted) {
            ch->fail("send to " + to_text(ch->target_.address(), ch->target_.port()), ec);
          }
          ch->written(!ec, n, aborted);
        });
  }

  void do_shut() override {
    resolver_.reset();
    socket_.reset();
  }

  std::optional<udp::resolver> resolver_;
  std::optional<udp::socket> socket_;
  udp::endpoint target_;  // udpout: HOST:PORT; udpin: the latest sender
  bool has_target_ = false;
  udp::endpoint sender_;  // of the datagram being received
  std::vector<std::uint8_t> rx_ = std::vector<std::uint8_t>(64 * 1024);  // the largest datagram
};

}  // namespace

std::shared_ptr<Channel> make_udp_channel(std::shared_ptr<Loop> loop, Endpoint endpoint,
                                          TransportOptions options) {
  return std::make_shared<UdpChannel>(std::move(loop), std::move(endpoint), std::move(options));
}

}  // namespace aerie::io::detail
