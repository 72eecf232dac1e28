// Reading JSON from users: parsed with bounds, so that hostile text fails with a message
// instead of exhausting the stack or the memory.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace jist {

/// Nesting of arrays and objects allowed in a JSON input. Every format jist reads nests fewer
/// than 10 levels; the bound keeps recursive code (printing a value in a message, converting
/// it) far from the stack's end.
inline constexpr int kMaxJsonDepth = 64;
/// Size of a JSON file jist reads: a benchmark's records are the largest, a few MB per
/// thousand trials.
inline constexpr std::uintmax_t kMaxJsonBytes = std::uintmax_t{1} << 30;

/// Parses `text`. Throws InputError naming `origin` (e.g. "scene 'a.json'") when the text is
/// not JSON, nests deeper than kMaxJsonDepth or is larger than kMaxJsonBytes.
nlohmann::json ParseJson(std::string_view text, const std::string& origin);

/// Reads and parses a JSON file, refusing one larger than kMaxJsonBytes before reading it.
/// Throws InputError naming `origin` when the file cannot be read or parsed.
nlohmann::json ReadJsonFile(const std::filesystem::path& path, const std::string& origin);

/// The first `limit` characters of a value's JSON text, with "..." when cut: values quoted in
/// error messages stay one readable line however large the input.
std::string JsonExcerpt(const nlohmann::json& value, size_t limit = 80);

}  // namespace jist
