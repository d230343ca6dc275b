#include "cutpour/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: cannot read {}", path, what));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool is_file(const std::string& path) noexcept {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string make_directory(const std::string& path, const std::string& label) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec)
    throw InputError(
        fmt::format("{}{}: cannot create the directory: {}", label, path, ec.message()));
  return path;
}

}  // namespace cutpour
