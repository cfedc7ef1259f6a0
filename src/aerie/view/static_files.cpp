#include "aerie/view/static_files.hpp"

#include <array>
#include <cctype>
#include <system_error>
#include <utility>

namespace aerie::view {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

ResolvedPath refuse(ResolvedPath::Status status, std::string why) {
  ResolvedPath r;
  r.status = status;
  r.why = std::move(why);
  return r;
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 64;
  std::string out = "'";
  for (const char c : s.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7F) ? c : '?';
  }
  if (s.size() > kMax) out += "...";
  return out + "'";
}

// True when `inner` is `outer` or lies below it (both canonical).
bool is_within(const std::filesystem::path& outer, const std::filesystem::path& inner) {
  auto o = outer.begin();
  auto i = inner.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *o != *i) return false;
  }
  return true;
}

}  // namespace

bool percent_decode(std::string_view text, std::string& out) {
  out.clear();
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size()) return false;
    const int hi = hex_value(text[i + 1]);
    const int lo = hex_value(text[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return true;
}

ResolvedPath resolve_target(const std::filesystem::path& root, std::string_view target) {
  using Status = ResolvedPath::Status;
  const std::size_t cut = target.find_first_of("?#");
  const std::string_view raw = target.substr(0, cut);
  if (raw.empty() || raw.front() != '/') {
    return refuse(Status::BadRequest, "request target " + quoted(target) + " is not a path");
  }
  std::string decoded;
  if (!percent_decode(raw, decoded)) {
    return refuse(Status::BadRequest, "bad %-escape in " + quoted(target));
  }
  if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) {
    return refuse(Status::Forbidden, "refused " + quoted(target) + ": NUL or backslash");
  }
  std::filesystem::path relative;
  std::string_view rest = std::string_view(decoded).substr(1);
  while (!rest.empty()) {
    const std::size_t slash = rest.find('/');
    const std::string_view segment = rest.substr(0, slash);
    const bool last = slash == std::string_view::npos;
    if (segment.empty() && !last) {
      return refuse(Status::Forbidden, "refused " + quoted(target) + ": empty path segment");
    }
    if (segment.empty()) break;  // a trailing slash
    if (segment.front() == '.') {
      return refuse(Status::Forbidden, "refused " + quoted(target) +
                                           ": a segment starts with '.' (" + quoted(segment) + ")");
    }
    relative /= std::string(segment);
    rest = last ? std::string_view{} : rest.substr(slash + 1);
  }

  std::error_code ec;
  const std::filesystem::path base = std::filesystem::canonical(root, ec);
  if (ec) return refuse(Status::NotFound, "the app's folder " + root.string() + " is missing");
  std::filesystem::path file = base / relative;
  if (std::filesystem::is_directory(file, ec)) file /= "index.html";
  const std::filesystem::path real = std::filesystem::canonical(file, ec);
  if (ec || !std::filesystem::is_regular_file(real, ec)) {
    return refuse(Status::NotFound, "no such file: " + quoted(target));
  }
  if (!is_within(base, real)) {
    return refuse(Status::Forbidden, "refused " + quoted(target) + ": outside the app's folder");
  }
  ResolvedPath ok;
  ok.status = Status::Ok;
  ok.file = real;
  return ok;
}

std::string_view mime_type(const std::filesystem::path& file) {
  struct Entry {
    std::string_view extension;
    std::string_view type;
  };
  static constexpr std::array<Entry, 16> kTypes{{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".map", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"},
      {".woff2", "font/woff2"},
      {".glb", "model/gltf-binary"},
      {".webmanifest", "application/manifest+json"},
      {".xml", "application/xml"},
  }};
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const Entry& e : kTypes) {
    if (e.extension == extension) return e.type;
  }
  return "application/octet-stream";
}

}  // namespace aerie::view
