#include "common/files.h"

#include <cstdio>
#include <fstream>

#include "common/check.h"

namespace jist {

void CheckOutputPath(const std::filesystem::path& path, std::string_view what) {
  const auto fail = [&](const char* why) {
    throw InputError(StrCat(what, ": cannot write '", path.string(), "' (", why, ")"));
  };
  std::error_code ec;
  if (path.empty()) fail("no file name");
  if (std::filesystem::is_directory(path, ec)) fail("it is a folder");
  if (!path.has_filename()) fail("it names a folder, not a file");
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    fail("its folder does not exist");
  }
}

void WriteFileReplacing(const std::filesystem::path& path, std::string_view text,
                        std::string_view what) {
  const auto fail = [&](const char* why) {
    throw InputError(StrCat(what, ": cannot write '", path.string(), "' (", why, ")"));
  };
  CheckOutputPath(path, what);
  std::error_code ec;
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out) fail("the folder is not writable");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out.flush()) {
      out.close();
      std::filesystem::remove(partial, ec);
      fail("the write failed");
    }
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    fail("it could not replace the file there");
  }
}

}  // namespace jist
