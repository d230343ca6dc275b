#pragma once
/// The demo's report page (docs/results.md): one static HTML file with inline CSS, no scripts,
/// no external assets, that works from the file system: a summary, the setup table and each
/// setup's key frames.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cutpour {

/// A picture on the page: its path relative to the page and its caption.
struct PageFigure {
  std::string src, caption;
};

/// The page of a demo report (demo_report()): one table row per setup with its verdict,
/// failure, arm, side, slices, retries, simulated and wall time and every measured outcome
/// field the record holds (its checks and any further fields), then one section per setup
/// with the objects' end state and its key frames from `figures` (by setup name), or a note
/// saying how to get them. Text is HTML-escaped.
std::string demo_page(const nlohmann::json& report,
                      const std::map<std::string, std::vector<PageFigure>>& figures);

/// Writes demo_page() to `path`. @throws InputError naming the path when it cannot be written.
void write_demo_page(const std::string& path, const nlohmann::json& report,
                     const std::map<std::string, std::vector<PageFigure>>& figures);

/// `text` with &, <, >, " and ' escaped for HTML.
std::string html_escape(const std::string& text);

}  // namespace cutpour
