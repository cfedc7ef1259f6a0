#include "aerie/view/static_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace aerie::view {
namespace {

namespace fs = std::filesystem;
using Status = ResolvedPath::Status;

class StaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ =
        fs::temp_directory_path() /
        ("aerie_view_static_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
    root_ = base_ / "dist";
    fs::create_directories(root_ / "assets");
    write(root_ / "index.html", "<html></html>");
    write(root_ / "assets" / "app-1234.js", "x");
    write(root_ / "assets" / "index.html", "<p>");
    write(root_ / ".hidden", "no");
    write(base_ / "secret.txt", "keep out");
    fs::create_symlink(base_ / "secret.txt", root_ / "link.txt");
  }
  void TearDown() override { fs::remove_all(base_); }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

  fs::path base_;
  fs::path root_;
};

TEST_F(StaticFiles, ServesTheAppsFiles) {
  const ResolvedPath index = resolve_target(root_, "/");
  ASSERT_EQ(index.status, Status::Ok) << index.why;
  EXPECT_EQ(index.file, fs::canonical(root_ / "index.html"));
  const ResolvedPath js = resolve_target(root_, "/assets/app-1234.js?v=3#top");
  ASSERT_EQ(js.status, Status::Ok) << js.why;
  EXPECT_EQ(js.file.filename(), "app-1234.js");
  EXPECT_EQ(resolve_target(root_, "/assets/").file.filename(), "index.html");
  EXPECT_EQ(resolve_target(root_, "/assets").status, Status::Ok);
  EXPECT_EQ(resolve_target(root_, "/%61ssets/app-1234.js").status, Status::Ok);
}

TEST_F(StaticFiles, RefusesTraversalInEveryForm) {
  for (const char* target :
       {"/../secret.txt", "/assets/../../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt",
        "/assets/%2e%2e/%2e%2e/secret.txt", "//etc/passwd", "/assets//app-1234.js",
        "/..%5csecret.txt", "/.hidden", "/./index.html", "/index.html%00.png"}) {
    const ResolvedPath r = resolve_target(root_, target);
    EXPECT_EQ(r.status, Status::Forbidden) << target << ": " << r.why;
    EXPECT_TRUE(r.file.empty()) << target;
  }
}

TEST_F(StaticFiles, RefusesASymlinkLeadingOutside) {
  const ResolvedPath r = resolve_target(root_, "/link.txt");
  EXPECT_EQ(r.status, Status::Forbidden) << r.why;
  EXPECT_NE(r.why.find("outside the app's folder"), std::string::npos) << r.why;
}

TEST_F(StaticFiles, RefusesWhatIsNotAPath) {
  for (const char* target :
       {"", "index.html", "http://evil/index.html", "*", "/bad%zzescape", "/truncated%4"}) {
    EXPECT_EQ(resolve_target(root_, target).status, Status::BadRequest) << target;
  }
  EXPECT_EQ(resolve_target(root_, "/missing.js").status, Status::NotFound);
  EXPECT_EQ(resolve_target(base_ / "nowhere", "/index.html").status, Status::NotFound);
}

TEST(MimeType, KnowsTheAppsFileTypes) {
  EXPECT_EQ(mime_type("index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(mime_type("assets/index-abc.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(mime_type("style.CSS"), "text/css; charset=utf-8");
  EXPECT_EQ(mime_type("a.json"), "application/json");
  EXPECT_EQ(mime_type("icon.svg"), "image/svg+xml");
  EXPECT_EQ(mime_type("shot.png"), "image/png");
  EXPECT_EQ(mime_type("m.wasm"), "application/wasm");
  EXPECT_EQ(mime_type("unknown.xyz"), "application/octet-stream");
  EXPECT_EQ(mime_type("Makefile"), "application/octet-stream");
}

TEST(PercentDecode, DecodesOnceAndRefusesBadEscapes) {
  std::string out;
  ASSERT_TRUE(percent_decode("/a%20b%2F%252e", out));
  EXPECT_EQ(out, "/a b/%2e");
  EXPECT_FALSE(percent_decode("%", out));
  EXPECT_FALSE(percent_decode("%4", out));
  EXPECT_FALSE(percent_decode("%g1", out));
}

}  // namespace
}  // namespace aerie::view
