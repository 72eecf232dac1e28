// Models of MuJoCo Menagerie by name: "menagerie:FOLDER" or "menagerie:FOLDER/FILE.xml".
//
// The folder is looked up, in this order, in $MENAGERIE_ROOT (a Menagerie checkout, or any
// directory laid out like one) and in the cache of the `mujoco-menagerie` Python distribution
// ($MENAGERIE_CACHE_DIR, else $XDG_CACHE_HOME/mujoco_menagerie, else
// ~/.cache/mujoco_menagerie; `python -m mujoco_menagerie prefetch NAME` fills it). Nothing is
// downloaded here: a folder on neither path is an error that says how to get it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace jist {

/// The prefix that marks a Menagerie name.
inline constexpr const char* kMenageriePrefix = "menagerie:";

/// True for "menagerie:..." names.
bool IsMenagerieName(const std::string& name);

/// The MJCF file a Menagerie name stands for. Without a FILE, the folder's one model file: the
/// top-level .xml that is not a scene (scene*.xml) or an MJX variant (mjx_*.xml) and whose
/// name, without underscores, is part of the folder's (kuka_iiwa_14 -> iiwa14.xml), else the
/// only such file. Throws InputError naming `field`, the folders searched and the candidates.
std::filesystem::path ResolveMenagerieFile(const std::string& name, const char* field);

/// The directories searched for Menagerie folders, in order (existing or not).
std::vector<std::filesystem::path> MenagerieSearchPath();

/// The Menagerie folders on this machine, from every directory of the search path, sorted:
/// the names "menagerie:FOLDER" accepts. Those that hold no model file are left out.
std::vector<std::string> MenagerieFolders();

}  // namespace jist
