#include "cutpour/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in || std::filesystem::is_directory(path))
    throw InputError(fmt::format("{}: cannot read {}", path, what));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace cutpour
