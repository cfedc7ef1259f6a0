#include "aerie/hil/hil_service.hpp"

#include "aerie/hil/pixhawk_ap.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace aerie::hil {

HilService::HilService() {
  io_.start();
  pump_ = std::thread([this] { pump(); });
}

HilService::~HilService() {
  for (const PixhawkAP* ap : enrolled_) ap->report();
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  pump_.join();
  links_.clear();  // closes the transports before the I/O thread stops
  io_.stop();
}

MavlinkLink& HilService::link(const std::string& url, std::uint8_t own_system,
                              std::uint8_t autopilot_system, const std::string& user) {
  const std::lock_guard lock(mutex_);
  auto it = links_.find(url);
  if (it != links_.end()) {
    if (it->second.first != user)
      throw std::invalid_argument("link " + url + " is already used by " + it->second.first);
    return *it->second.second;
  }
  auto link = std::make_unique<MavlinkLink>(io_, url, own_system, autopilot_system, user);
  MavlinkLink& ref = *link;
  links_.emplace(url, std::make_pair(user, std::move(link)));
  return ref;
}

void HilService::enroll(const PixhawkAP* ap) {
  if (std::find(enrolled_.begin(), enrolled_.end(), ap) == enrolled_.end()) enrolled_.push_back(ap);
}

void HilService::kick() {
  {
    const std::lock_guard lock(mutex_);
    kicked_ = true;
  }
  wake_.notify_one();
}

void HilService::pump() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::microseconds(200), [this] { return kicked_ || stop_; });
    kicked_ = false;
    for (auto& [url, entry] : links_) entry.second->flush();
  }
}

}  // namespace aerie::hil
