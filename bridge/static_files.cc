#include "bridge/static_files.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace dsim::bridge {
namespace fs = std::filesystem;
namespace {

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

StaticFile Error(int status, const std::string& why) {
  return StaticFile{status, "text/plain; charset=utf-8", why + "\n"};
}

// True when `p` (canonical) is `root` (canonical) or below it.
bool Within(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (q == p.end() || *r != *q) return false;
  }
  return true;
}

}  // namespace

bool PercentDecode(const std::string& in, std::string* out) {
  std::string s;
  s.reserve(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      s.push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int hi = HexValue(in[i + 1]), lo = HexValue(in[i + 2]);
    if (hi < 0 || lo < 0) return false;
    const char c = static_cast<char>(hi * 16 + lo);
    if (c == '\0') return false;
    s.push_back(c);
    i += 2;
  }
  *out = std::move(s);
  return true;
}

std::string ContentTypeFor(const std::string& path) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".htm", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".map", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".gif", "image/gif"},
      {".ico", "image/x-icon"},
      {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"},
      {".md", "text/markdown; charset=utf-8"},
      {".idl", "text/plain; charset=utf-8"},
      {".yaml", "text/yaml; charset=utf-8"},
      {".woff2", "font/woff2"},
  };
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto it = types.find(ext);
  return it == types.end() ? "application/octet-stream" : it->second;
}

StaticFile ServeStatic(const std::string& root, const std::string& method,
                       const std::string& target, size_t max_bytes) {
  if (method != "GET" && method != "HEAD") return Error(405, "only GET and HEAD are served here");
  if (target.empty() || target[0] != '/')
    return Error(400, "the request target must be an absolute path");
  std::string path;
  if (!PercentDecode(target.substr(0, target.find_first_of("?#")), &path))
    return Error(400, "malformed percent escape");
  if (path.find('\\') != std::string::npos)
    return Error(400, "backslashes are not allowed in paths");
  // Every segment: no "..", no dot-files (".", "..", ".git", ...).
  std::string rel;
  std::istringstream segments(path);
  for (std::string seg; std::getline(segments, seg, '/');) {
    if (seg.empty()) continue;
    if (seg[0] == '.') return Error(403, "paths with '..' or dot-files are refused");
    rel += (rel.empty() ? "" : "/") + seg;
  }
  if (path.back() == '/') rel += (rel.empty() ? "" : "/") + std::string("index.html");
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return Error(404, "no viewer directory " + root);
  fs::path file = base / rel;
  if (fs::is_directory(file, ec)) file /= "index.html";
  const fs::path real = fs::canonical(file, ec);
  if (ec) return Error(404, "not found: " + path);
  if (!Within(base, real)) return Error(403, "outside the served directory");
  if (!fs::is_regular_file(real, ec)) return Error(404, "not found: " + path);
  const auto size = fs::file_size(real, ec);
  if (ec || size > max_bytes) return Error(500, "file too large to serve");
  std::ifstream in(real, std::ios::binary);
  if (!in) return Error(403, "cannot read " + path);
  StaticFile f{200, ContentTypeFor(real.string()), {}};
  if (method == "GET")
    f.body.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return f;
}

}  // namespace dsim::bridge
