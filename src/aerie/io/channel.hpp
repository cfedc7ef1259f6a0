#pragma once
// Internal to aerie_io (the only header of it that includes Asio): what every transport
// shares. A Channel is one transport's state on the I/O thread plus the thread-safe parts
// (send queue, inbox, counters, state) that Transport's methods reach from any thread. The
// backends (UDP, TCP, serial) derive from it and implement do_begin / do_write / do_shut.
//
// Lifetime: the Transport the user holds owns a shared_ptr to its Channel; Asio handlers of
// reads, writes and timers hold one too, so a Channel lives until the last of them has run.
// Every Asio object of a channel is created and destroyed on the I/O thread (or, when no
// thread runs, under Loop::mutex), and the io_context outlives every Channel (each holds the
// Loop). Handlers posted from other threads hold a weak_ptr, so a service that never ran
// leaks nothing.
//
// Locks: queue_mutex_ guards the send queue, has_peer_ and closed_; inbox_mutex_ the inbox;
// info_mutex_ the last error and the peer. No callback runs while any of them is held.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/system/error_code.hpp>

#include "aerie/io/transport.hpp"

namespace aerie::io::detail {

class Channel;

PeerAddress to_peer(const boost::asio::ip::address& address, std::uint16_t port);
// "127.0.0.1:14550", "[::1]:14550".
std::string to_text(const boost::asio::ip::address& address, std::uint16_t port);

// The address in `host` if it is a literal, else nullopt (a name to resolve).
std::optional<boost::asio::ip::address> literal_address(const std::string& host);

// The I/O thread's io_context and its bookkeeping, shared by the IoService and its channels.
struct Loop {
  boost::asio::io_context ctx{1};  // run by one thread
  std::mutex mutex;                // guards the fields below
  bool thread_running = false;     // from start() until stop() has joined the thread
  bool stopping = false;           // stop() is closing the channels and waiting for the thread
  std::thread thread;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work;
  std::vector<std::weak_ptr<Channel>> channels;

  bool on_thread() { return ctx.get_executor().running_in_this_thread(); }
};

class Channel : public std::enable_shared_from_this<Channel> {
 public:
  Channel(std::shared_ptr<Loop> loop, Endpoint endpoint, TransportOptions options);
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;
  virtual ~Channel() = default;

  // Any thread: Transport's methods.
  bool send(std::span<const std::uint8_t> bytes);
  std::size_t drain(std::vector<Packet>& out);
  LinkState state() const { return state_.load(std::memory_order_acquire); }
  std::string last_error() const;
  Counters counters() const;
  std::optional<PeerAddress> peer() const;
  std::uint16_t local_port() const { return local_port_.load(std::memory_order_relaxed); }
  const Endpoint& endpoint() const { return endpoint_; }
  // Closes and returns once no callback can run any more (see transport.hpp).
  void close();

  // I/O thread (or under Loop::mutex when no thread runs).
  void begin();            // posted by IoService::open
  void shut(bool notify);  // closed for good; `notify`: tell on_state
  void pump();             // starts the next write if none is in flight

 protected:
  // Backends, all on the I/O thread.
  virtual void do_begin() = 0;  // set up (resolve, open, bind, connect); retry_later() on failure
  virtual void do_write(const std::vector<std::uint8_t>& bytes) = 0;  // then written()
  virtual void do_shut() = 0;  // destroy every Asio object of the backend

  boost::asio::io_context& ctx() { return loop_->ctx; }
  const TransportOptions& options() const { return options_; }
  bool closed() const { return closed_; }  // I/O thread only (its only writer)

  // A write started by do_write() finished: all `bytes` went out, or not (`peer_lost`: the
  // peer went away with it).
  void written(bool ok, std::size_t bytes, bool peer_lost);
  void deliver(std::span<const std::uint8_t> bytes, const PeerAddress& from);
  // A failed system call: counts it and keeps "what: reason" as the last error.
  void fail(const std::string& what, const boost::system::error_code& ec);
  void fail(const std::string& what, const std::string& reason);
  // The link is up: Connected, counts a reconnect after the first.
  void link_up();
  // The peer or device went away: drops the queue, Reconnecting.
  void link_down(const std::string& reason);
  void set_peer(const std::optional<PeerAddress>& peer);
  void set_local_port(std::uint16_t port) { local_port_.store(port, std::memory_order_relaxed); }
  // Waiting or Reconnecting, and `fn` after the backoff (retry_initial_s doubling to
  // retry_max_s; link_up() resets it).
  void retry_later(std::function<void()> fn);

  // Resolves endpoint().host: a literal address at once, a name through `resolver` (Asio
  // looks it up on a thread of its own), then `then(endpoints)` on the I/O thread, IPv4
  // addresses first ("localhost" is ::1 first in many /etc/hosts, while MAVLink and DIS
  // peers mostly listen on IPv4). A failed lookup is counted and do_begin() tried again
  // after the backoff.
  template <class Protocol, class Then>
  void resolve(std::optional<typename Protocol::resolver>& resolver, Then then) {
    if (auto address = literal_address(endpoint_.host)) {
      then(std::vector<typename Protocol::endpoint>{{*address, endpoint_.port}});
      return;
    }
    resolver.emplace(ctx());
    resolver->async_resolve(
        endpoint_.host, std::to_string(endpoint_.port),
        [ch = shared_from_this(), then = std::move(then)](
            const boost::system::error_code& ec,
            const typename Protocol::resolver::results_type& results) {
          if (ch->closed()) return;
          if (ec || results.empty()) {
            ch->fail("resolve " + ch->endpoint().host, ec ? ec.message() : "no address");
            ch->retry_later([ch] { ch->do_begin(); });
            return;
          }
          std::vector<typename Protocol::endpoint> all;
          for (const auto& r : results) all.push_back(r.endpoint());
          std::stable_partition(all.begin(), all.end(),
                                [](const auto& e) { return e.address().is_v4(); });
          then(std::move(all));
        });
  }

  template <class Self>
  std::shared_ptr<Self> self() {
    return std::static_pointer_cast<Self>(shared_from_this());
  }

 private:
  void set_state(LinkState s, bool notify = true);

  std::shared_ptr<Loop> loop_;
  const Endpoint endpoint_;
  const TransportOptions options_;

  std::mutex queue_mutex_;
  std::deque<std::vector<std::uint8_t>> queue_;
  std::vector<std::vector<std::uint8_t>> spare_;  // emptied buffers, reused by send()
  std::size_t queued_bytes_ = 0;
  bool write_posted_ = false;  // a pump() is posted or the I/O thread is still writing
  bool has_peer_ = false;
  bool closed_ = false;

  std::mutex inbox_mutex_;
  std::vector<Packet> inbox_;

  mutable std::mutex info_mutex_;
  std::string last_error_;
  std::optional<PeerAddress> peer_;

  std::atomic<LinkState> state_{LinkState::Waiting};
  std::atomic<std::uint16_t> local_port_{0};
  struct AtomicCounters {
    std::atomic<std::uint64_t> bytes_sent{0}, packets_sent{0}, bytes_received{0},
        packets_received{0}, dropped_queue_full{0}, dropped_no_peer{0}, dropped_inbox_full{0},
        errors{0}, reconnects{0};
  } counters_;

  // I/O thread only.
  std::vector<std::uint8_t> current_;  // the write in flight
  bool writing_ = false;
  bool ever_connected_ = false;
  double backoff_s_ = 0;
  std::optional<boost::asio::steady_timer> retry_timer_;

  std::mutex shut_mutex_;
  std::condition_variable shut_cv_;
  bool shut_done_ = false;
};

// The backends (udp.cpp, tcp.cpp, serial.cpp).
std::shared_ptr<Channel> make_udp_channel(std::shared_ptr<Loop> loop, Endpoint endpoint,
                                          TransportOptions options);
std::shared_ptr<Channel> make_tcp_channel(std::shared_ptr<Loop> loop, Endpoint endpoint,
                                          TransportOptions options);
std::shared_ptr<Channel> make_serial_channel(std::shared_ptr<Loop> loop, Endpoint endpoint,
                                             TransportOptions options);

}  // namespace aerie::io::detail
