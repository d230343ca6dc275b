#pragma once
#include <string>

namespace cutpour {

/// The whole text of a file. @throws InputError "PATH: cannot read WHAT" if it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what = "the file");

}  // namespace cutpour
