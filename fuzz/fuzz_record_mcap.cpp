// libFuzzer target for the recording reader and the frame message decoders: any bytes give
// messages or a FormatError naming the place, never a crash, an out-of-bounds read or an
// allocation the bytes cannot justify (a chunk claims at most 1 GiB).

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "aerie/record/frame_message.hpp"
#include "aerie/record/mcap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  aerie::record::McapReader reader(in, "fuzz.mcap");
  aerie::record::McapMessage m;
  aerie::record::FrameMessage frame;
  try {
    while (reader.next(m)) {
      const std::string& topic = reader.channels().at(m.channel_id).topic;
      try {
        if (topic == aerie::record::kFrameTopic) aerie::record::decode_frame(m.data, frame);
        if (topic == aerie::record::kPlayersTopic) aerie::record::decode_players(m.data);
        if (topic == aerie::record::kStatsTopic) aerie::record::decode_stats(m.data);
      } catch (const aerie::record::FormatError&) {
        // a payload that is not the message its topic says: refused, go on
      }
    }
  } catch (const aerie::record::FormatError&) {
    // refused with its place: fine
  }
  return 0;
}
