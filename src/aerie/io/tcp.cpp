// TCP backend: tcpout (connect, retry with backoff, reconnect after a loss) and tcpin (listen,
// one peer at a time, the newest connection replacing the previous one).

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "aerie/io/stream_channel.hpp"

namespace aerie::io::detail {

namespace {

using boost::asio::ip::tcp;

class TcpChannel final : public StreamChannel<tcp::socket> {
 public:
  using StreamChannel::StreamChannel;

 private:
  bool listens() const { return endpoint().scheme == Scheme::TcpIn; }

  void do_begin() override {
    resolve<tcp>(resolver_, [ch = self<TcpChannel>()](std::vector<tcp::endpoint> all) {
      ch->resolved(std::move(all));
    });
  }

  void resolved(std::vector<tcp::endpoint> endpoints) {
    if (listens()) {
      listen(endpoints.front());
    } else {
      connect(std::move(endpoints));
    }
  }

  // tcpout -------------------------------------------------------------------------------

  void connect(std::vector<tcp::endpoint> endpoints) {
    connecting_.emplace(ctx());
    timer_.emplace(ctx());
    timer_->expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options().connect_timeout_s)));
    timed_out_ = false;
    timer_->async_wait([ch = self<TcpChannel>()](const boost::system::error_code& ec) {
      if (ec || ch->closed() || !ch->connecting_) return;
      ch->timed_out_ = true;
      boost::system::error_code ignored;
      ch->connecting_->close(ignored);  // the connect handler sees operation_aborted
    });
    const std::string where = to_text(endpoints.front().address(), endpoints.front().port());
    boost::asio::async_connect(
        *connecting_, endpoints,
        [ch = self<TcpChannel>(), where](const boost::system::error_code& ec,
                                         const tcp::endpoint& peer) {
          if (ch->closed()) return;
          ch->timer_.reset();
          if (ec) {
            ch->connecting_.reset();
            if (ch->timed_out_) {
              ch->fail("connect to " + where, "timed out");
            } else {
              ch->fail("connect to " + where, ec);
            }
            ch->retry_later([ch] { ch->do_begin(); });
            return;
          }
          tcp::socket socket = std::move(*ch->connecting_);
          ch->connecting_.reset();
          boost::system::error_code ignored;
          socket.set_option(tcp::no_delay(true), ignored);  // MAVLink wants latency, not batching
          ch->set_local_port(socket.local_endpoint(ignored).port());
          ch->attach(std::move(socket), to_peer(peer.address(), peer.port()));
        });
  }

  // tcpin --------------------------------------------------------------------------------

  void listen(const tcp::endpoint& where) {
    acceptor_.emplace(ctx());
    boost::system::error_code ec;
    acceptor_->open(where.protocol(), ec);
    // A restarted server must not wait out the TIME_WAIT of its previous peer.
    if (!ec) acceptor_->set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) acceptor_->bind(where, ec);
    if (!ec) acceptor_->listen(boost::asio::socket_base::max_listen_connections, ec);
    if (ec) {
      fail("listen on " + to_text(where.address(), where.port()), ec);
      acceptor_.reset();
      retry_later([ch = self<TcpChannel>()] { ch->do_begin(); });
      return;
    }
    set_local_port(acceptor_->local_endpoint(ec).port());
    accept();
  }

  void accept() {
    acceptor_->async_accept(
        [ch = self<TcpChannel>()](const boost::system::error_code& ec, tcp::socket socket) {
          if (ch->closed()) return;
          if (ec) {
            // Out of descriptors, say: wait a little, then listen again from the start.
            ch->fail("accept", ec);
            ch->acceptor_.reset();
            ch->retry_later([ch] { ch->do_begin(); });
            return;
          }
          boost::system::error_code ignored;
          socket.set_option(tcp::no_delay(true), ignored);
          const tcp::endpoint peer = socket.remote_endpoint(ignored);
          ch->attach(std::move(socket), to_peer(peer.address(), peer.port()));
          ch->accept();
        });
  }

  void lost(const std::string& /*reason*/) override {
    // tcpin keeps accepting; tcpout connects again after the backoff.
    if (!listens()) retry_later([ch = self<TcpChannel>()] { ch->do_begin(); });
  }

  void do_shut() override {
    StreamChannel::do_shut();
    resolver_.reset();
    timer_.reset();
    connecting_.reset();
    acceptor_.reset();
  }

  std::optional<tcp::resolver> resolver_;
  std::optional<tcp::socket> connecting_;           // tcpout: the attempt in progress
  std::optional<boost::asio::steady_timer> timer_;  // its timeout
  bool timed_out_ = false;
  std::optional<tcp::acceptor> acceptor_;  // tcpin
};

}  // namespace

std::shared_ptr<Channel> make_tcp_channel(std::shared_ptr<Loop> loop, Endpoint endpoint,
                                          TransportOptions options) {
  return std::make_shared<TcpChannel>(std::move(loop), std::move(endpoint), std::move(options));
}

}  // namespace aerie::io::detail
