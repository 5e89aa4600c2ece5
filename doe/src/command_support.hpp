#pragma once
// What the command files share (commands.cpp, calibrate.cpp): output written whole, tables padded,
// a scene file loaded and checked.

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ptdoe/doe/commands.hpp"

namespace ptdoe::doe {

// The file appears whole or not at all.
void write_json(const std::string& path, const nlohmann::json& json);
// Rows as a table with columns padded to their widest cell (the first right-aligned).
void print_table(std::ostream& out, const std::vector<std::vector<std::string>>& rows);
// A scene file read and checked (parse_scene); throws naming file, line and key.
LoadedScene load_scene(const std::string& scene_path, const std::string& fidelity);

}  // namespace ptdoe::doe
