#include "cutpour/paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

// Set for this file only by CMakeLists.txt (the core target's private definitions).
#ifndef CUTPOUR_SOURCE_DATA_DIR
#error "CUTPOUR_SOURCE_DATA_DIR and the other paths come from CMakeLists.txt"
#endif

namespace cutpour {
namespace {

namespace fs = std::filesystem;

bool existing_dir(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

/// True when `path` is `dir` or inside it (both made absolute and normal, symlinks resolved
/// where they exist).
bool inside(const fs::path& path, const fs::path& dir) {
  if (path.empty() || dir.empty()) return false;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

}  // namespace

std::string find_data_dir(const DataDirLookup& l) {
  if (!l.environment.empty()) return l.environment;
  if (!l.executable.empty()) {
    const fs::path installed =
        (fs::path(l.executable).parent_path() / l.from_bin).lexically_normal();
    if (!l.from_bin.empty() && existing_dir(installed)) return installed.string();
    if (inside(l.executable, l.build_dir) && existing_dir(l.source_data)) return l.source_data;
  }
  if (existing_dir(l.installed_data)) return l.installed_data;
  if (existing_dir(l.source_data)) return l.source_data;
  return l.installed_data;
}

std::string data_dir() {
  DataDirLookup l;
  if (const char* env = std::getenv("CUTPOUR_DATA_DIR"); env && *env) l.environment = env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) l.executable = exe.string();
  l.from_bin = CUTPOUR_DATA_FROM_BIN;
  l.build_dir = CUTPOUR_BUILD_DIR;
  l.source_data = CUTPOUR_SOURCE_DATA_DIR;
  l.installed_data = CUTPOUR_INSTALL_DATA_DIR;
  return find_data_dir(l);
}

}  // namespace cutpour
