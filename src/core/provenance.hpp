#pragma once
// Provenance of every result ftaudit writes: tool version, git commit (recorded
// at build time by cmake/GitCommit.cmake), compiler, and the versions of the
// libraries a number can depend on. Every JSON output embeds provenance_json().
#include <nlohmann/json_fwd.hpp>

namespace ftaudit {

/// {"tool", "version", "commit", "compiler", "build_type", "libraries": {...}}
nlohmann::json provenance_json();

}  // namespace ftaudit
