#include "aerie/view/protocol.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aerie::view {
namespace {

Control parsed(const std::string& text) {
  Control c;
  std::string why;
  EXPECT_TRUE(parse_control(text, c, why)) << text << ": " << why;
  return c;
}

std::string refusal(const std::string& text) {
  Control c;
  std::string why;
  EXPECT_FALSE(parse_control(text, c, why)) << text;
  EXPECT_LE(why.size(), 120U);
  return why;
}

TEST(ViewProtocol, ParsesEveryControl) {
  EXPECT_EQ(parsed(R"({"type":"play"})").kind, Control::Kind::Play);
  EXPECT_EQ(parsed(R"({"type":"pause","extra":1})").kind, Control::Kind::Pause);
  const Control seek = parsed(R"({"type":"seek","time_s":12.5})");
  EXPECT_EQ(seek.kind, Control::Kind::Seek);
  EXPECT_DOUBLE_EQ(seek.time_s, 12.5);
  EXPECT_DOUBLE_EQ(parsed(R"({"type":"speed","speed":0.25})").speed, 0.25);
  EXPECT_DOUBLE_EQ(parsed(R"({"type":"speed","speed":16})").speed, 16.0);
  EXPECT_EQ(parsed(R"({"type":"step"})").frames, 1);
  EXPECT_EQ(parsed(R"({"type":"step","frames":-3})").frames, -3);
}

TEST(ViewProtocol, RefusesMalformedMessagesWithTheReason) {
  EXPECT_EQ(refusal("hello"), "not JSON");
  EXPECT_EQ(refusal("[1,2]"), "expected a JSON object");
  EXPECT_EQ(refusal(R"({"kind":"play"})"), "missing string field 'type'");
  EXPECT_EQ(refusal(R"({"type":"rewind"})"), "unknown message type 'rewind'");
  EXPECT_EQ(refusal(R"({"type":"seek"})"), "'seek' needs a number 'time_s'");
  EXPECT_EQ(refusal(R"({"type":"seek","time_s":"5"})"), "'seek' needs a number 'time_s'");
  EXPECT_EQ(refusal(R"({"type":"speed","speed":32})"), "speed must be from 0.25 to 16");
  EXPECT_EQ(refusal(R"({"type":"speed","speed":0.1})"), "speed must be from 0.25 to 16");
  EXPECT_EQ(refusal(R"({"type":"step","frames":0})"), "'frames' must be from -1000 to 1000, not 0");
  EXPECT_EQ(refusal(R"({"type":"step","frames":1.5})"), "'step' needs a whole number 'frames'");
  EXPECT_EQ(refusal(std::string(5000, ' ')), "message larger than 4096 bytes");
  EXPECT_EQ(refusal(std::string("{\"type\":\"") + std::string(100, 'x') + "\"}").size(),
            std::string("unknown message type ''").size() + 32);
}

TEST(ViewProtocol, ErrorRepliesAreJson) {
  EXPECT_EQ(error_message("no \"recording\""), R"({"message":"no \"recording\"","type":"error"})");
}

}  // namespace
}  // namespace aerie::view
