#include "bridge/static_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace dsim::bridge {
namespace {
namespace fs = std::filesystem;

class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("dsim_static_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    root_ = base_ / "www";
    fs::create_directories(root_ / "sub");
    Write(root_ / "index.html", "<html>viewer</html>");
    Write(root_ / "app.js", "export {};");
    Write(root_ / "sub" / "style.css", "body {}");
    Write(root_ / ".hidden", "no");
    Write(base_ / "secret.txt", "outside");
    fs::create_symlink(base_ / "secret.txt", root_ / "link.txt");
  }
  void TearDown() override { fs::remove_all(base_); }
  static void Write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
  StaticFile Get(const std::string& target) { return ServeStatic(root_.string(), "GET", target); }

  fs::path base_, root_;
};

TEST_F(StaticFilesTest, ServesFilesWithTheirContentTypes) {
  StaticFile f = Get("/");
  EXPECT_EQ(f.status, 200);
  EXPECT_EQ(f.body, "<html>viewer</html>");
  EXPECT_EQ(f.content_type, "text/html; charset=utf-8");
  f = Get("/app.js?v=3");
  EXPECT_EQ(f.status, 200);
  EXPECT_EQ(f.content_type, "text/javascript; charset=utf-8");
  f = Get("/sub/style.css");
  EXPECT_EQ(f.status, 200);
  EXPECT_EQ(f.content_type, "text/css; charset=utf-8");
  EXPECT_EQ(Get("/sub%2Fstyle.css").status, 200);  // an encoded slash is a slash
  EXPECT_EQ(Get("/index.html").body, "<html>viewer</html>");
  EXPECT_EQ(ServeStatic(root_.string(), "HEAD", "/app.js").status, 200);
  EXPECT_EQ(ServeStatic(root_.string(), "HEAD", "/app.js").body, "");
}

TEST_F(StaticFilesTest, NeverLeavesTheRoot) {
  for (const char* t :
       {"/../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt", "/sub/../../secret.txt",
        "/sub/%2e%2e/%2e%2e/secret.txt", "/.hidden", "/link.txt"}) {
    const StaticFile f = Get(t);
    EXPECT_EQ(f.status, 403) << t;
    EXPECT_NE(f.body, "outside") << t;
  }
  EXPECT_EQ(Get("/..\\secret.txt").status, 400);
  EXPECT_EQ(Get("/app.js%00.html").status, 400);
  EXPECT_EQ(Get("/bad%zzescape").status, 400);
  EXPECT_EQ(Get("/trailing%2").status, 400);
  EXPECT_EQ(Get("app.js").status, 400);
  EXPECT_EQ(Get("").status, 400);
}

TEST_F(StaticFilesTest, MissingFilesMethodsAndSizes) {
  EXPECT_EQ(Get("/nothing.js").status, 404);
  EXPECT_EQ(Get("/sub/").status, 404);  // no index.html there
  EXPECT_EQ(ServeStatic(root_.string(), "POST", "/app.js").status, 405);
  EXPECT_EQ(ServeStatic((base_ / "none").string(), "GET", "/").status, 404);
  EXPECT_EQ(ServeStatic(root_.string(), "GET", "/index.html", 4).status, 500);
}

TEST(ContentType, ByExtension) {
  EXPECT_EQ(ContentTypeFor("a/b.JSON"), "application/json");
  EXPECT_EQ(ContentTypeFor("x.wasm"), "application/wasm");
  EXPECT_EQ(ContentTypeFor("x.png"), "image/png");
  EXPECT_EQ(ContentTypeFor("x.svg"), "image/svg+xml");
  EXPECT_EQ(ContentTypeFor("x"), "application/octet-stream");
}

TEST(PercentDecode, DecodesAndRefuses) {
  std::string out;
  ASSERT_TRUE(PercentDecode("/a%20b%2F", &out));
  EXPECT_EQ(out, "/a b/");
  EXPECT_FALSE(PercentDecode("%4", &out));
  EXPECT_FALSE(PercentDecode("%g0", &out));
  EXPECT_FALSE(PercentDecode("%00", &out));
}

}  // namespace
}  // namespace dsim::bridge
