// Each subcommand registers itself on the top-level app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

namespace jist::cli {

void RegisterModels(CLI::App& app);
void RegisterModel(CLI::App& app);

}  // namespace jist::cli
