#include "aerie/io/transport.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>

namespace aerie::io {

const char* link_state_name(LinkState state) {
  switch (state) {
    case LinkState::Waiting:
      return "waiting";
    case LinkState::Connected:
      return "connected";
    case LinkState::Reconnecting:
      return "reconnecting";
    case LinkState::Closed:
      return "closed";
  }
  return "?";
}

std::string PeerAddress::to_string() const {
  if (ip_size != 4 && ip_size != 16) return {};
  std::array<char, INET6_ADDRSTRLEN> text{};
  if (inet_ntop(ip_size == 4 ? AF_INET : AF_INET6, ip.data(), text.data(), text.size()) ==
      nullptr) {
    return {};
  }
  const std::string address(text.data());
  return (ip_size == 16 ? "[" + address + "]" : address) + ":" + std::to_string(port);
}

}  // namespace aerie::io
