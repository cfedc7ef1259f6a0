#pragma once
// Internal to aerie_io: the byte-stream half of TCP and serial. Holds the connected stream
// (a tcp::socket or a posix::stream_descriptor), reads it into packets and writes the queue
// to it; the backend says how a stream comes (attach) and what to do when it goes (lost).
//
// Each attached stream gets a new generation; a handler of an older stream (the tcpin peer
// that a new connection replaced) finds its generation stale and does nothing more.

#include <boost/asio/error.hpp>
#include <boost/asio/write.hpp>

#include "aerie/io/channel.hpp"

namespace aerie::io::detail {

template <class Stream>
class StreamChannel : public Channel {
 public:
  using Channel::Channel;

 protected:
  // The backend's reaction to a stream that failed or ended; stream() is already gone.
  virtual void lost(const std::string& reason) = 0;

  // Takes `stream` as the link (replacing any previous one): Connected, reading.
  void attach(Stream stream, const std::optional<PeerAddress>& peer) {
    stream_.reset();
    stream_.emplace(std::move(stream));
    ++generation_;
    set_peer(peer);
    link_up();
    if (!closed()) read(generation_);  // on_state may have closed the transport
  }
  bool attached() const { return stream_.has_value(); }

  // What link_down() says when the stream ends without an error.
  std::string end_of_stream_ = "the peer closed the connection";

  void do_write(const std::vector<std::uint8_t>& bytes) override {
    if (!stream_) {
      written(false, 0, true);
      return;
    }
    boost::asio::async_write(*stream_, boost::asio::buffer(bytes),
                             [ch = self<StreamChannel>(), gen = generation_](
                                 const boost::system::error_code& ec, std::size_t n) {
                               if (ch->closed()) return;
                               if (gen != ch->generation_) {
                                 ch->written(false, 0, true);
                               } else if (ec) {
                                 // Lost first, so that written() finds no peer to write to.
                                 ch->stream_failed("write", ec);
                                 ch->written(false, 0, true);
                               } else {
                                 ch->written(true, n, false);
                               }
                             });
  }

  void do_shut() override { stream_.reset(); }

 private:
  void read(unsigned gen) {
    stream_->async_read_some(
        boost::asio::buffer(rx_),
        [ch = self<StreamChannel>(), gen](const boost::system::error_code& ec, std::size_t n) {
          if (ch->closed() || gen != ch->generation_) return;
          if (ec) {
            ch->stream_failed("read", ec);
            return;
          }
          ch->deliver(std::span(ch->rx_.data(), n), ch->peer().value_or(PeerAddress{}));
          // A callback may have closed the transport.
          if (!ch->closed() && gen == ch->generation_) ch->read(gen);
        });
  }

  void stream_failed(const char* op, const boost::system::error_code& ec) {
    if (!stream_) return;  // the read and the write of one stream can both fail
    stream_.reset();
    ++generation_;
    std::string reason;
    if (ec == boost::asio::error::eof) {
      reason = end_of_stream_;
    } else {
      fail(op, ec);
      reason = std::string(op) + ": " + ec.message();
    }
    link_down(reason);
    lost(reason);
  }

  std::optional<Stream> stream_;
  unsigned generation_ = 0;
  std::vector<std::uint8_t> rx_ = std::vector<std::uint8_t>(16 * 1024);
};

}  // namespace aerie::io::detail
