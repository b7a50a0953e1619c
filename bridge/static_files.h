#pragma once
// Static files for HTTP GET on the bridge's port (the browser viewer): a request path is
// mapped into one root directory, never outside it.
#include <string>

namespace dsim::bridge {

struct StaticFile {
  int status = 404;          // 200, 400, 403, 404, 405 (a method other than GET / HEAD), 500
  std::string content_type;  // for 200; text/plain for errors
  std::string body;          // the file, or the reason
};

// The file that `target` (the request target: path and optional query, percent-encoded)
// names under `root`: "/" and any path ending in "/" are the directory's index.html. Refused
// with 400: a target not starting with "/", a bad or NUL percent escape, a backslash; with
// 403: a ".." segment, a dot-file, a path that leaves root through a symbolic link. Files
// larger than max_bytes are refused (500).
StaticFile ServeStatic(const std::string& root, const std::string& method,
                       const std::string& target, size_t max_bytes = size_t{64} << 20);

// The Content-Type of a file name by its extension ("application/octet-stream" if unknown).
std::string ContentTypeFor(const std::string& path);

// Percent-decodes a URL path; returns false on a malformed escape or a decoded NUL.
bool PercentDecode(const std::string& in, std::string* out);

}  // namespace dsim::bridge
