#include "aerie/base/spelling.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace aerie {
namespace {

TEST(Spelling, ClosestNamesNearestFirst) {
  const std::vector<std::string> known = {"udpin", "udpout", "tcpin", "tcpout", "serial"};
  EXPECT_EQ(closest_names("tcpot", known), (std::vector<std::string>{"tcpout", "tcpin"}));
  EXPECT_EQ(closest_names("tcpot", known, 1), std::vector<std::string>{"tcpout"});
  EXPECT_EQ(closest_names("SERIAL", known, 1), std::vector<std::string>{"serial"});
  EXPECT_TRUE(closest_names("http", known).empty());
}

TEST(Spelling, FormatDidYouMean) {
  EXPECT_EQ(format_did_you_mean({}), "");
  EXPECT_EQ(format_did_you_mean({"a"}), "; did you mean 'a'?");
  EXPECT_EQ(format_did_you_mean({"a", "b"}), "; did you mean 'a' or 'b'?");
  EXPECT_EQ(format_did_you_mean({"a", "b", "c"}), "; did you mean 'a', 'b' or 'c'?");
}

}  // namespace
}  // namespace aerie
