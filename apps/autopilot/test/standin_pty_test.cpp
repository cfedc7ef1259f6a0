// aerie-autopilot over a serial link, as on a USB Pixhawk: one pseudo-terminal carries the
// sensors, the actuator answers and the commands. The test is the simulator on the pty's
// master side; the real binary opens the slave as serial:///dev/pts/N:921600.
#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "aerie/mavlink/codec.hpp"
#include "sensors.hpp"

extern char** environ;

namespace aerie::autopilot {
namespace {

namespace mav = aerie::mavlink;

class PtyAutopilot : public ::testing::Test {
 protected:
  void SetUp() override {
    int slave = -1;
    std::array<char, 128> name{};
    ASSERT_EQ(openpty(&master_, &slave, name.data(), nullptr, nullptr), 0);
    ::close(slave);
    const std::string url = std::string("serial://") + name.data() + ":921600";
    // One link for everything, as a USB Pixhawk.
    std::vector<std::string> args = {
        AERIE_AUTOPILOT_BIN, "--link", url, "--command-link", "link", "--sysid", "5",
        "--no-gcs-check"};
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ASSERT_EQ(posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) ::close(master_);
  }

  template <class M>
  void send(const M& message) {
    const auto frame = simulator_.encode(message);
    ASSERT_EQ(::write(master_, frame.data(), frame.size()), static_cast<ssize_t>(frame.size()));
  }
  // Reads and parses until `done` says so or 10 s pass; false on the timeout.
  template <class Done>
  bool read_until(Done done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!done()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 20) != 1) continue;
      std::array<std::uint8_t, 4096> buf{};
      const ssize_t n = ::read(master_, buf.data(), buf.size());
      if (n <= 0) continue;
      parser_.feed(std::span(buf.data(), static_cast<std::size_t>(n)), [this](const mav::Frame& f) {
        mav::dispatch(f, [this](const auto& m) {
          using M = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<M, mav::HilActuatorControls>) controls_.push_back(m);
          if constexpr (std::is_same_v<M, mav::Heartbeat>) heartbeats_.push_back(m);
          if constexpr (std::is_same_v<M, mav::CommandAck>) acks_.push_back(m);
        });
      });
    }
    return true;
  }

  int master_ = -1;
  pid_t pid_ = -1;
  mav::Encoder simulator_{255, 0};
  mav::Parser parser_;
  std::vector<mav::HilActuatorControls> controls_;
  std::vector<mav::Heartbeat> heartbeats_;
  std::vector<mav::CommandAck> acks_;
};

TEST_F(PtyAutopilot, LockstepAndCommandsOnOneSerialLink) {
  // Its first heartbeat says the device is open.
  ASSERT_TRUE(read_until([&] { return !heartbeats_.empty(); }));
  EXPECT_EQ(heartbeats_[0].type, mav::mav_type::kFixedWing);
  for (std::uint64_t step = 1; step <= 200; ++step) {
    send(test::sensor(step * 4000));
    if (step % 25 == 1) send(test::gps(step * 4000, 0.08 * static_cast<double>(step)));
    ASSERT_TRUE(read_until([&] { return controls_.size() == step; })) << "step " << step;
    EXPECT_EQ(controls_.back().time_usec, step * 4000);
    if (step == 100) {
      mav::CommandLong arm;
      arm.command = mav::mav_cmd::kComponentArmDisarm;
      arm.target_system = 5;
      arm.param1 = 1;
      send(arm);
      ASSERT_TRUE(read_until([&] { return !acks_.empty(); }));
      EXPECT_EQ(acks_[0].result, mav::mav_result::kAccepted);
    }
  }
  EXPECT_EQ(controls_.back().mode, 129);
  EXPECT_GT(controls_.back().controls[4], 0.0F);
  EXPECT_EQ(parser_.counters().bad_crc, 0U);
  // SIGTERM: a clean exit.
  ASSERT_EQ(::kill(pid_, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid_, &status, 0), pid_);
  pid_ = -1;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace aerie::autopilot
