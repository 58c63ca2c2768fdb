// Loading a plug-in (src/raycert/plugin.h) and presenting it to a campaign as a Subject.
#pragma once

#include <memory>
#include <string>

#include "raycert/fuzz/campaign.h"

namespace raycert::fuzz {

// Throws InputError naming `path` when the library cannot be loaded, lacks a symbol or
// speaks another ABI version. The subject keeps the library loaded.
[[nodiscard]] Subject load_plugin(const std::string& path);

}  // namespace raycert::fuzz
