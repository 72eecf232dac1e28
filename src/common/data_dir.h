// Where the project's data (models/, scenes/) is found at run time.
#pragma once

#include <filesystem>

namespace jist {

/// The directory holding models/ and scenes/: $JIST_DATA_DIR if set, else the source tree this
/// binary was built from, else the installed share directory. Throws InputError when none of
/// them holds a models/ folder.
std::filesystem::path DataDir();

/// The cache directory (roadmaps): $JIST_CACHE_DIR, else $XDG_CACHE_HOME/jist, else
/// ~/.cache/jist. Not created here.
std::filesystem::path CacheDir();

}  // namespace jist
