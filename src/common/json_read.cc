#include "common/json_read.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "common/check.h"

namespace jist {
namespace {

// The byte offset where nesting first passes kMaxJsonDepth, or npos. Brackets inside strings
// do not count; malformed text is left to the parser.
size_t TooDeepAt(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace

nlohmann::json ParseJson(std::string_view text, const std::string& origin) {
  if (text.size() > kMaxJsonBytes) {
    throw InputError(StrCat(origin, " is ", text.size(), " bytes; JSON inputs are at most ",
                            kMaxJsonBytes, " bytes"));
  }
  if (const size_t at = TooDeepAt(text); at != std::string_view::npos) {
    throw InputError(StrCat(origin, " nests arrays and objects more than ", kMaxJsonDepth,
                            " deep (at byte ", at, "); no jist format nests that deep"));
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(StrCat(origin, " is not valid JSON: ", e.what()));
  }
}

nlohmann::json ReadJsonFile(const std::filesystem::path& path, const std::string& origin) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(StrCat(origin, ": cannot read it: ", ec.message()));
  if (size > kMaxJsonBytes) {
    throw InputError(StrCat(origin, " is ", size, " bytes; JSON inputs are at most ",
                            kMaxJsonBytes, " bytes"));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(StrCat(origin, ": cannot read it"));
  return ParseJson(text.str(), origin);
}

std::string JsonExcerpt(const nlohmann::json& value, size_t limit) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > limit) text = text.substr(0, limit) + "...";
  return text;
}

}  // namespace jist
