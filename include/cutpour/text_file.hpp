#pragma once
#include <string>

namespace cutpour {

/// The whole text of a file. @throws InputError "PATH: cannot read WHAT" if it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what = "the file");

/// Whether `path` names a regular file. Never throws: a name too long or unreadable is no file.
bool is_file(const std::string& path) noexcept;

/// Creates `path` and its parents and returns it. @throws InputError
/// "LABELPATH: cannot create the directory: REASON" (label e.g. "--out ") if that fails.
std::string make_directory(const std::string& path, const std::string& label = "");

}  // namespace cutpour
