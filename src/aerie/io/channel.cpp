#include "aerie/io/channel.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <utility>

namespace aerie::io::detail {

namespace {

// A callback that throws must not take the I/O thread, and every other transport, with it.
template <class Fn>
std::string call_guarded(const Fn& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
  return {};
}

}  // namespace

Channel::Channel(std::shared_ptr<Loop> loop, Endpoint endpoint, TransportOptions options)
    : loop_(std::move(loop)),
      endpoint_(std::move(endpoint)),
      options_(std::move(options)),
      backoff_s_(options_.retry_initial_s) {}

bool Channel::send(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return true;
  std::unique_lock lock(queue_mutex_);
  if (closed_ || !has_peer_) {
    counters_.dropped_no_peer.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (queue_.size() >= options_.send_queue_packets ||
      queued_bytes_ + bytes.size() > options_.send_queue_bytes) {
    counters_.dropped_queue_full.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  std::vector<std::uint8_t> buffer;
  if (!spare_.empty()) {
    buffer = std::move(spare_.back());
    spare_.pop_back();
  }
  buffer.assign(bytes.begin(), bytes.end());
  queue_.push_back(std::move(buffer));
  queued_bytes_ += bytes.size();
  const bool wake = !write_posted_;
  write_posted_ = true;
  lock.unlock();
  // Only the first send into an idle queue wakes the I/O thread; it then writes until the
  // queue is empty.
  if (wake) {
    boost::asio::post(loop_->ctx, [weak = weak_from_this()] {
      if (auto ch = weak.lock()) ch->pump();
    });
  }
  return true;
}

std::size_t Channel::drain(std::vector<Packet>& out) {
  const std::lock_guard lock(inbox_mutex_);
  const std::size_t n = inbox_.size();
  if (out.empty()) {
    std::swap(out, inbox_);
  } else {
    std::move(inbox_.begin(), inbox_.end(), std::back_inserter(out));
  }
  inbox_.clear();
  return n;
}

std::string Channel::last_error() const {
  const std::lock_guard lock(info_mutex_);
  return last_error_;
}

std::optional<PeerAddress> Channel::peer() const {
  const std::lock_guard lock(info_mutex_);
  return peer_;
}

Counters Channel::counters() const {
  constexpr auto r = std::memory_order_relaxed;
  const AtomicCounters& c = counters_;
  return Counters{c.bytes_sent.load(r),         c.packets_sent.load(r),
                  c.bytes_received.load(r),     c.packets_received.load(r),
                  c.dropped_queue_full.load(r), c.dropped_no_peer.load(r),
                  c.dropped_inbox_full.load(r), c.errors.load(r),
                  c.reconnects.load(r)};
}

void Channel::close() {
  if (loop_->on_thread()) {
    shut(false);
    return;
  }
  std::unique_lock lock(loop_->mutex);
  if (!loop_->thread_running) {
    // Nobody runs the io_context: this thread may touch the channel, and holding the mutex
    // keeps start() from changing that meanwhile.
    shut(false);
    return;
  }
  // While stop() runs, its own close of every channel does the work; otherwise the I/O
  // thread does, and the thread keeps running until it has (the post counts as work).
  if (!loop_->stopping) {
    boost::asio::post(loop_->ctx, [ch = shared_from_this()] { ch->shut(false); });
  }
  lock.unlock();
  std::unique_lock shut_lock(shut_mutex_);
  shut_cv_.wait(shut_lock, [this] { return shut_done_; });
}

void Channel::begin() {
  if (closed_) return;
  retry_timer_.emplace(ctx());
  do_begin();
}

void Channel::shut(bool notify) {
  {
    const std::lock_guard lock(shut_mutex_);
    if (shut_done_) return;
  }
  {
    const std::lock_guard lock(queue_mutex_);
    closed_ = true;
    has_peer_ = false;
    counters_.dropped_no_peer.fetch_add(queue_.size(), std::memory_order_relaxed);
    queue_.clear();
    queued_bytes_ = 0;
  }
  do_shut();
  retry_timer_.reset();
  set_state(LinkState::Closed, notify);
  {
    const std::lock_guard lock(shut_mutex_);
    shut_done_ = true;
  }
  shut_cv_.notify_all();
}

void Channel::pump() {
  if (writing_ || closed_) return;
  {
    const std::lock_guard lock(queue_mutex_);
    if (!has_peer_ || queue_.empty()) {
      write_posted_ = false;
      return;
    }
    current_ = std::move(queue_.front());
    queue_.pop_front();
    queued_bytes_ -= current_.size();
  }
  writing_ = true;
  do_write(current_);
}

void Channel::written(bool ok, std::size_t bytes, bool peer_lost) {
  writing_ = false;
  if (ok) {
    counters_.packets_sent.fetch_add(1, std::memory_order_relaxed);
    counters_.bytes_sent.fetch_add(bytes, std::memory_order_relaxed);
  } else if (peer_lost) {
    counters_.dropped_no_peer.fetch_add(1, std::memory_order_relaxed);
  }
  {
    const std::lock_guard lock(queue_mutex_);
    current_.clear();
    if (spare_.size() < options_.send_queue_packets) spare_.push_back(std::move(current_));
    current_ = {};
  }
  pump();
}

void Channel::deliver(std::span<const std::uint8_t> bytes, const PeerAddress& from) {
  counters_.packets_received.fetch_add(1, std::memory_order_relaxed);
  counters_.bytes_received.fetch_add(bytes.size(), std::memory_order_relaxed);
  if (options_.on_receive) {
    const std::string thrown = call_guarded([&] { options_.on_receive(bytes, from); });
    if (!thrown.empty()) fail("on_receive callback", "threw: " + thrown);
    return;
  }
  const std::lock_guard lock(inbox_mutex_);
  if (inbox_.size() >= options_.inbox_packets) {
    counters_.dropped_inbox_full.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  inbox_.push_back(Packet{std::vector<std::uint8_t>(bytes.begin(), bytes.end()), from});
}

void Channel::fail(const std::string& what, const boost::system::error_code& ec) {
  fail(what, ec.message());
}

void Channel::fail(const std::string& what, const std::string& reason) {
  counters_.errors.fetch_add(1, std::memory_order_relaxed);
  const std::lock_guard lock(info_mutex_);
  last_error_ = what + ": " + reason;
}

void Channel::link_up() {
  if (ever_connected_) counters_.reconnects.fetch_add(1, std::memory_order_relaxed);
  ever_connected_ = true;
  backoff_s_ = options_.retry_initial_s;
  {
    const std::lock_guard lock(queue_mutex_);
    has_peer_ = true;
  }
  set_state(LinkState::Connected);
}

void Channel::link_down(const std::string& reason) {
  {
    const std::lock_guard lock(info_mutex_);
    last_error_ = reason;
    peer_.reset();
  }
  {
    const std::lock_guard lock(queue_mutex_);
    has_peer_ = false;
    counters_.dropped_no_peer.fetch_add(queue_.size(), std::memory_order_relaxed);
    while (!queue_.empty()) {
      queue_.front().clear();
      if (spare_.size() < options_.send_queue_packets) spare_.push_back(std::move(queue_.front()));
      queue_.pop_front();
    }
    queued_bytes_ = 0;
    // A write in flight still ends in written(), which pumps; otherwise nothing is pending.
    if (!writing_) write_posted_ = false;
  }
  set_state(ever_connected_ ? LinkState::Reconnecting : LinkState::Waiting);
}

void Channel::set_peer(const std::optional<PeerAddress>& peer) {
  const std::lock_guard lock(info_mutex_);
  peer_ = peer;
}

void Channel::retry_later(std::function<void()> fn) {
  if (closed_) return;
  set_state(ever_connected_ ? LinkState::Reconnecting : LinkState::Waiting);
  if (closed_) return;  // on_state closed the transport
  const auto delay = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(backoff_s_));
  backoff_s_ = std::min(backoff_s_ * 2, std::max(options_.retry_max_s, options_.retry_initial_s));
  retry_timer_->expires_after(delay);
  retry_timer_->async_wait(
      [ch = shared_from_this(), fn = std::move(fn)](const boost::system::error_code& ec) {
        if (ec || ch->closed_) return;
        fn();
      });
}

void Channel::set_state(LinkState s, bool notify) {
  if (state_.exchange(s, std::memory_order_acq_rel) == s) return;
  if (!notify || !options_.on_state) return;
  const std::string error = last_error();
  const std::string thrown = call_guarded([&] { options_.on_state(s, error); });
  if (!thrown.empty()) fail("on_state callback", "threw: " + thrown);
}

PeerAddress to_peer(const boost::asio::ip::address& address, std::uint16_t port) {
  PeerAddress p;
  p.port = port;
  if (address.is_v4()) {
    const auto b = address.to_v4().to_bytes();
    std::copy(b.begin(), b.end(), p.ip.begin());
    p.ip_size = 4;
  } else {
    const auto b = address.to_v6().to_bytes();
    std::copy(b.begin(), b.end(), p.ip.begin());
    p.ip_size = 16;
  }
  return p;
}

std::string to_text(const boost::asio::ip::address& address, std::uint16_t port) {
  const std::string a = address.to_string();
  return (address.is_v6() ? "[" + a + "]" : a) + ":" + std::to_string(port);
}

std::optional<boost::asio::ip::address> literal_address(const std::string& host) {
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(host, ec);
  if (ec) return std::nullopt;
  return address;
}

}  // namespace aerie::io::detail
