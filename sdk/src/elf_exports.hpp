// Reading what a shared library exports from its file, without loading it: a library's
// constructors run as soon as it is loaded, so a file that is not a plugin is told apart
// before it can run anything (docs/plugins.md, "How plugins are found").
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace chartoon::elf {

enum class Exports { Yes, No, Unknown };

struct Inspection {
    Exports symbol = Exports::Unknown; // whether it defines the symbol asked about
    std::string problem;               // set when the file cannot be this machine's library
};

// Whether `file` is a shared library for this machine that defines the dynamic symbol
// `name`. Unknown when the file has no section headers to read the symbols from (the loader
// does not need them): then only loading it tells.
Inspection inspect(const std::filesystem::path& file, const std::string& name);

} // namespace chartoon::elf
