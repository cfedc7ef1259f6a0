#include "aerie/io/io_service.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "aerie/io/channel.hpp"

namespace aerie::io {

namespace {

// The Transport a user holds: its destruction closes the channel, which Asio handlers may
// keep alive a little longer.
class Link final : public Transport {
 public:
  explicit Link(std::shared_ptr<detail::Channel> channel) : channel_(std::move(channel)) {}
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  ~Link() override { channel_->close(); }

  using Transport::send;
  bool send(std::span<const std::uint8_t> bytes) override { return channel_->send(bytes); }
  std::size_t drain(std::vector<Packet>& out) override { return channel_->drain(out); }
  LinkState state() const override { return channel_->state(); }
  std::string last_error() const override { return channel_->last_error(); }
  Counters counters() const override { return channel_->counters(); }
  std::optional<PeerAddress> peer() const override { return channel_->peer(); }
  std::uint16_t local_port() const override { return channel_->local_port(); }
  const Endpoint& endpoint() const override { return channel_->endpoint(); }

 private:
  std::shared_ptr<detail::Channel> channel_;
};

// Options that would make a transport spin or never send are the caller's mistake.
void check_options(const TransportOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (o.send_queue_packets == 0 || o.send_queue_bytes == 0 || o.inbox_packets == 0) {
    throw std::invalid_argument("transport options: queue and inbox sizes must be at least 1");
  }
  if (!positive(o.retry_initial_s) || !positive(o.retry_max_s) || !positive(o.connect_timeout_s)) {
    throw std::invalid_argument(
        "transport options: retry_initial_s, retry_max_s and connect_timeout_s must be positive");
  }
  if (o.multicast_ttl < 0 || o.multicast_ttl > 255) {
    throw std::invalid_argument("transport options: multicast_ttl must be 0 to 255");
  }
  std::array<unsigned char, 4> ip{};
  if (!o.multicast_interface.empty() &&
      inet_pton(AF_INET, o.multicast_interface.c_str(), ip.data()) != 1) {
    throw std::invalid_argument("transport options: multicast_interface '" + o.multicast_interface +
                                "' is not an IPv4 address");
  }
}

}  // namespace

IoService::IoService() : loop_(std::make_shared<detail::Loop>()) {}

IoService::~IoService() {
  stop();
}

void IoService::start() {
  const std::lock_guard lock(loop_->mutex);
  if (loop_->thread_running) return;
  loop_->ctx.restart();  // after a stop(), run() would return at once otherwise
  loop_->work.emplace(loop_->ctx.get_executor());
  loop_->thread = std::thread([loop = loop_.get()] { loop->ctx.run(); });
  loop_->thread_running = true;
}

void IoService::stop() {
  if (on_io_thread()) throw std::logic_error("IoService::stop() called on its own I/O thread");
  std::unique_lock lock(loop_->mutex);
  if (loop_->stopping) return;  // another stop() is under way
  std::vector<std::shared_ptr<detail::Channel>> channels;
  for (const auto& weak : loop_->channels) {
    if (auto ch = weak.lock()) channels.push_back(std::move(ch));
  }
  loop_->channels.clear();
  if (!loop_->thread_running) {
    for (const auto& ch : channels) ch->shut(false);
    return;
  }
  loop_->stopping = true;
  boost::asio::post(loop_->ctx, [channels = std::move(channels)] {
    for (const auto& ch : channels) ch->shut(true);
  });
  // Without the guard, run() returns once the closes and what they cancelled have run.
  loop_->work.reset();
  std::thread thread = std::move(loop_->thread);
  lock.unlock();
  thread.join();
  lock.lock();
  loop_->thread_running = false;
  loop_->stopping = false;
}

bool IoService::running() const {
  const std::lock_guard lock(loop_->mutex);
  return loop_->thread_running && !loop_->stopping;
}

std::unique_ptr<Transport> IoService::open(const Endpoint& endpoint, TransportOptions options) {
  check_options(options);
  std::shared_ptr<detail::Channel> channel;
  if (endpoint.is_serial()) {
    channel = detail::make_serial_channel(loop_, endpoint, std::move(options));
  } else if (endpoint.is_udp()) {
    channel = detail::make_udp_channel(loop_, endpoint, std::move(options));
  } else {
    channel = detail::make_tcp_channel(loop_, endpoint, std::move(options));
  }
  {
    const std::lock_guard lock(loop_->mutex);
    if (loop_->stopping) {
      // Too late to start: the I/O thread never hears of it.
      channel->shut(false);
    } else {
      auto& all = loop_->channels;
      all.erase(std::remove_if(all.begin(), all.end(), [](const auto& w) { return w.expired(); }),
                all.end());
      all.push_back(channel);
      boost::asio::post(loop_->ctx, [weak = std::weak_ptr(channel)] {
        if (auto ch = weak.lock()) ch->begin();
      });
    }
  }
  return std::make_unique<Link>(std::move(channel));
}

std::unique_ptr<Transport> IoService::open(std::string_view url, TransportOptions options) {
  ParsedUrl parsed = parse_url(url);
  if (!parsed) throw UrlError(parsed.error);
  return open(*parsed.endpoint, std::move(options));
}

void IoService::post(std::function<void()> fn) {
  boost::asio::post(loop_->ctx, std::move(fn));
}

bool IoService::on_io_thread() const {
  return loop_->on_thread();
}

}  // namespace aerie::io
