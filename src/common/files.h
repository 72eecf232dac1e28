// Writing output files without destroying what was there on failure.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace jist {

/// Writes `text` to `path` through a file beside it that is renamed over `path` once complete,
/// so a failed write (full disk, missing folder, no permission) leaves any earlier file intact.
/// Throws InputError naming `what` (e.g. "--trajectory") and the path.
void WriteFileReplacing(const std::filesystem::path& path, std::string_view text,
                        std::string_view what);

/// Throws InputError (naming `what` and the path) unless a file can be created at `path`: its
/// folder exists and it is not itself a folder. Commands call it before long work, so a typo in
/// an output path fails at once rather than after planning.
void CheckOutputPath(const std::filesystem::path& path, std::string_view what);

}  // namespace jist
