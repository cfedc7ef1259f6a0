#include "aerie/view/frame_encoding.hpp"

#include <cstring>

namespace aerie::view {
namespace {

class CdrWriter {
 public:
  CdrWriter() { out_ = {0x00, 0x01, 0x00, 0x00}; }
  template <class T>
  void put(T value) {
    while ((out_.size() - 4) % sizeof(T) != 0) out_.push_back(0);
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &value, sizeof(T));
  }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  std::vector<std::uint8_t> out_;
};

}  // namespace

std::vector<std::uint8_t> encode_frame(const core::Snapshot& snapshot,
                                       const core::FrameRecord& timing) {
  CdrWriter w;
  w.put<std::uint64_t>(snapshot.frame());
  w.put<double>(snapshot.time_s());
  w.put<std::int64_t>(timing.update_ns);
  w.put<std::uint8_t>(timing.late ? 1 : 0);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(snapshot.size()));
  for (const core::PlayerState& s : snapshot.players()) {
    w.put<std::uint32_t>(s.id);
    w.put<std::uint16_t>(s.type_index);
    w.put<std::uint8_t>(static_cast<std::uint8_t>(s.side));
    w.put<std::uint8_t>(s.flags);
    for (const double v : {s.lat_rad, s.lon_rad, s.alt_m, s.pos_ned_m.x, s.pos_ned_m.y,
                           s.pos_ned_m.z, s.vel_ned_mps.x, s.vel_ned_mps.y, s.vel_ned_mps.z,
                           s.phi_rad, s.theta_rad, s.psi_rad, s.tas_mps}) {
      w.put<double>(v);
    }
  }
  return w.take();
}

}  // namespace aerie::view
