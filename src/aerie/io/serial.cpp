// Serial backend: opens the device raw at its baud rate (serial_port.hpp) and, when opening
// fails or the device goes away (USB unplugged, the other end of a pty closed), opens it
// again after the backoff, so a device that comes back (replugged, its udev link made
// again) is picked up.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <boost/asio/posix/stream_descriptor.hpp>

#include "aerie/io/serial_port.hpp"
#include "aerie/io/stream_channel.hpp"

namespace aerie::io::detail {

namespace {

using Descriptor = boost::asio::posix::stream_descriptor;

class SerialChannel final : public StreamChannel<Descriptor> {
 public:
  SerialChannel(std::shared_ptr<Loop> loop, Endpoint endpoint, TransportOptions options)
      : StreamChannel(std::move(loop), std::move(endpoint), std::move(options)) {
    end_of_stream_ = "the device went away";
  }

 private:
  void do_begin() override {
    const std::string& path = endpoint().device;
    // O_NONBLOCK: a modem line (DCD) never holds the open up.
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      fail("cannot open " + path, std::strerror(errno));
      retry_later([ch = self<SerialChannel>()] { ch->do_begin(); });
      return;
    }
    const std::string why = configure_serial_port(fd, endpoint().baud_bps);
    if (!why.empty()) {
      ::close(fd);
      fail("cannot set up " + path + " at " + std::to_string(endpoint().baud_bps) + " bit/s", why);
      retry_later([ch = self<SerialChannel>()] { ch->do_begin(); });
      return;
    }
    attach(Descriptor(ctx(), fd), std::nullopt);
  }

  void lost(const std::string& /*reason*/) override {
    retry_later([ch = self<SerialChannel>()] { ch->do_begin(); });
  }
};

}  // namespace

std::shared_ptr<Channel> make_serial_channel(std::shared_ptr<Loop> loop, Endpoint endpoint,
                                             TransportOptions options) {
  return std::make_shared<SerialChannel>(std::move(loop), std::move(endpoint), std::move(options));
}

}  // namespace aerie::io::detail
