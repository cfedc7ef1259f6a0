// A UDP relay that delays and loses datagrams, for federation tests across network
// namespaces (this kernel has no netem qdisc to do it):
//
//   disnet_delay_relay DELAY_MS LOSS_PERCENT SEED DURATION_S LISTEN=FORWARD [LISTEN=FORWARD...]
//
// Each LISTEN (IPv4:PORT) is a socket bound there; every datagram it receives is, with
// probability LOSS_PERCENT / 100 (a seeded stream, so a run is repeatable), dropped, else sent
// to FORWARD (IPv4:PORT) DELAY_MS after it arrived, from a socket of its own (the kernel picks
// its source address: a LISTEN on 127.0.0.1 could not send beyond this namespace). After
// DURATION_S, or on SIGTERM, it prints one line per route (received, forwarded, lost) and exits 0.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGTERM; a signal handler reaches state only through a global.
std::atomic<bool> g_stop{false};  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
extern "C" void on_term(int /*sig*/) {
  g_stop.store(true);
}

sockaddr_in address(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) throw std::invalid_argument("no port in '" + text + "'");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(std::stoi(text.substr(colon + 1))));
  if (::inet_pton(AF_INET, text.substr(0, colon).c_str(), &a.sin_addr) != 1) {
    throw std::invalid_argument("not an IPv4 address: '" + text + "'");
  }
  return a;
}

struct Route {
  std::string name;
  int fd = -1;
  int out_fd = -1;
  sockaddr_in forward{};
  struct Held {
    Clock::time_point due;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Held> held;  // in arrival order, so in due order (one delay for all)
  std::uint64_t received = 0;
  std::uint64_t forwarded = 0;
  std::uint64_t lost = 0;
};

int run(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s DELAY_MS LOSS_PERCENT SEED DURATION_S LISTEN=FORWARD...\n",
                 argv[0]);
    return 2;
  }
  const auto delay = std::chrono::microseconds(static_cast<long>(std::stod(argv[1]) * 1000.0));
  const double loss = std::stod(argv[2]) / 100.0;
  std::mt19937_64 random(std::stoull(argv[3]));
  std::bernoulli_distribution lose(loss);
  const auto end =
      Clock::now() + std::chrono::milliseconds(static_cast<long>(std::stod(argv[4]) * 1000.0));
  std::vector<Route> routes;
  for (int i = 5; i < argc; ++i) {
    const std::string spec = argv[i];
    const auto eq = spec.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("want LISTEN=FORWARD: '" + spec + "'");
    Route r;
    r.name = spec;
    r.fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    const sockaddr_in listen = address(spec.substr(0, eq));
    if (::bind(r.fd, reinterpret_cast<const sockaddr*>(&listen), sizeof listen) != 0) {
      throw std::runtime_error("cannot bind " + spec.substr(0, eq));
    }
    r.forward = address(spec.substr(eq + 1));
    r.out_fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    routes.push_back(std::move(r));
  }
  std::array<std::uint8_t, 65536> buffer{};
  std::vector<pollfd> fds(routes.size());
  std::signal(SIGTERM, on_term);
  while (Clock::now() < end && !g_stop.load()) {
    // Wait for a datagram or the next one due, whichever comes first (at most 100 ms).
    auto wake = Clock::now() + std::chrono::milliseconds(100);
    for (const Route& r : routes) {
      if (!r.held.empty() && r.held.front().due < wake) wake = r.held.front().due;
    }
    const auto wait_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(wake - Clock::now()).count();
    for (std::size_t i = 0; i < routes.size(); ++i) fds[i] = {routes[i].fd, POLLIN, 0};
    ::poll(fds.data(), fds.size(), static_cast<int>(std::max<long>(0, wait_ms)));
    const auto now = Clock::now();
    for (std::size_t i = 0; i < routes.size(); ++i) {
      Route& r = routes[i];
      if ((fds[i].revents & POLLIN) != 0) {
        const ssize_t n = ::recv(r.fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
        if (n > 0) {
          ++r.received;
          if (lose(random)) {
            ++r.lost;
          } else {
            r.held.push_back({now + delay, {buffer.begin(), buffer.begin() + n}});
          }
        }
      }
      while (!r.held.empty() && r.held.front().due <= now) {
        const auto& b = r.held.front().bytes;
        if (::sendto(r.out_fd, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&r.forward),
                     sizeof r.forward) >= 0) {
          ++r.forwarded;
        }
        r.held.pop_front();
      }
    }
  }
  for (const Route& r : routes) {
    std::printf("relay %s: %llu received, %llu forwarded, %llu lost\n", r.name.c_str(),
                static_cast<unsigned long long>(r.received),
                static_cast<unsigned long long>(r.forwarded),
                static_cast<unsigned long long>(r.lost));
    ::close(r.fd);
    ::close(r.out_fd);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "disnet_delay_relay: %s\n", e.what());
    return 1;
  }
}
