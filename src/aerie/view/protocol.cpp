#include "aerie/view/protocol.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace aerie::view {
namespace {

using nlohmann::json;

bool number_field(const json& j, const char* name, double& out, std::string& why) {
  const auto it = j.find(name);
  if (it == j.end() || !it->is_number()) {
    why = std::string("'") + j.value("type", "") + "' needs a number '" + name + "'";
    return false;
  }
  out = it->get<double>();
  if (!std::isfinite(out)) {
    why = std::string("'") + name + "' must be finite";
    return false;
  }
  return true;
}

}  // namespace

bool parse_control(std::string_view text, Control& out, std::string& why) {
  if (text.size() > kMaxControlBytes) {
    why = "message larger than " + std::to_string(kMaxControlBytes) + " bytes";
    return false;
  }
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    why = "not JSON";
    return false;
  }
  if (!j.is_object()) {
    why = "expected a JSON object";
    return false;
  }
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) {
    why = "missing string field 'type'";
    return false;
  }
  const std::string& t = type->get_ref<const std::string&>();
  if (t == "play") {
    out = Control{Control::Kind::Play};
    return true;
  }
  if (t == "pause") {
    out = Control{Control::Kind::Pause};
    return true;
  }
  if (t == "seek") {
    out = Control{Control::Kind::Seek};
    return number_field(j, "time_s", out.time_s, why);
  }
  if (t == "speed") {
    out = Control{Control::Kind::Speed};
    if (!number_field(j, "speed", out.speed, why)) return false;
    if (out.speed < kMinSpeed || out.speed > kMaxSpeed) {
      why = "speed must be from 0.25 to 16";
      return false;
    }
    return true;
  }
  if (t == "step") {
    out = Control{Control::Kind::Step};
    const auto frames = j.find("frames");
    if (frames == j.end()) return true;
    if (!frames->is_number_integer()) {
      why = "'step' needs a whole number 'frames'";
      return false;
    }
    const auto n = frames->get<std::int64_t>();
    if (n == 0 || n < -kMaxStepFrames || n > kMaxStepFrames) {
      why = "'frames' must be from -1000 to 1000, not 0";
      return false;
    }
    out.frames = static_cast<int>(n);
    return true;
  }
  why = "unknown message type '" + t.substr(0, 32) + "'";
  return false;
}

std::string error_message(std::string_view message) {
  return json{{"type", "error"}, {"message", message}}.dump();
}

}  // namespace aerie::view
