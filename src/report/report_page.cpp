#include "cutpour/report/report_page.hpp"

#include <fstream>
#include <set>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

using nlohmann::json;

const char* kStyle = R"(body{font:14px/1.4 sans-serif;margin:1.5em;color:#222;background:#fafafa}
h1{font-size:1.4em}h2{font-size:1.1em;margin-top:2em}
table{border-collapse:collapse;font-size:13px}th,td{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}
th{background:#eee}td.num{text-align:right}tr.ok td.verdict{color:#176317;font-weight:bold}
tr.failed td.verdict{color:#b01010;font-weight:bold}tr.failed{background:#fff1f1}
.frames{display:flex;flex-wrap:wrap;gap:8px}figure{margin:0}figure img{width:320px;height:auto;border:1px solid #999;display:block}
figcaption{font-size:12px;color:#444}.note{color:#666;font-style:italic}code{background:#eee;padding:0 3px})";

/// A JSON value as table text: strings bare, null as "-", numbers as JSON prints them.
std::string cell(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return v.dump();
}

std::string field(const json& r, const char* key) {
  return r.contains(key) ? cell(r[key]) : "-";
}

/// The record's measured outcome: its checks and every field the table does not show already.
std::string measured(const json& r) {
  static const std::set<std::string> shown = {"name",       "location",
                                              "action",     "object",
                                              "tool",       "arm",
                                              "side",       "success",
                                              "failure",    "detail",
                                              "retries",    "slices_planned",
                                              "checks",     "alternatives_tried",
                                              "sim_time_s", "wall_time_s",
                                              "world"};
  std::vector<std::string> parts;
  if (r.contains("checks") && r["checks"].is_object())
    for (const auto& [k, v] : r["checks"].items()) parts.push_back(k + " " + cell(v));
  for (const auto& [k, v] : r.items()) {
    if (shown.count(k)) continue;
    if (v.is_array() && v.empty()) {
      parts.push_back(k + " none");
      continue;
    }
    std::string text = v.is_array() || v.is_object() ? v.dump() : cell(v);
    if (text.size() > 200) text = text.substr(0, 197) + "...";
    parts.push_back(k + " " + text);
  }
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + html_escape(p);
  return out.empty() ? "-" : out;
}

/// "bread-1 on sink-counter, big-knife-1 held by right" from the record's world end state.
std::string end_state(const json& r) {
  if (!r.contains("world") || !r["world"].contains("end")) return "";
  std::vector<std::string> parts;
  for (const json& o : r["world"]["end"]) {
    const std::string held = o.value("held_by", "");
    const std::string on = o.value("supported_by", "");
    parts.push_back(fmt::format("{} {}", o.value("name", "?"),
                                !held.empty() ? "held by " + held
                                : on.empty()  ? "on nothing"
                                              : "on " + on));
  }
  return html_escape(fmt::format("{}", fmt::join(parts, ", ")));
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string demo_page(const json& report,
                      const std::map<std::string, std::vector<PageFigure>>& figures) {
  const json& summary = report.at("summary");
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>cutpour demo</title>\n<style>\n{}\n</style>\n</head>\n<body>\n"
      "<h1>cutpour demo: {} of {} setups succeeded</h1>\n"
      "<p>{} s simulated in {} s wall ({}x real time).</p>\n",
      kStyle, cell(summary.at("succeeded")), cell(summary.at("setups")),
      cell(summary.at("sim_time_s")), cell(summary.at("wall_time_s")),
      cell(summary.at("real_time_factor")));
  html +=
      "<table id=\"setups\">\n<thead><tr><th>setup</th><th>verdict</th><th>failure</th>"
      "<th>arm</th><th>side</th><th>slices</th><th>retries</th><th>sim s</th><th>wall s</th>"
      "<th>measured</th></tr></thead>\n<tbody>\n";
  for (const json& r : report.at("setups")) {
    const std::string name = html_escape(field(r, "name"));
    const bool ok = r.value("success", false);
    html += fmt::format(
        "<tr class=\"{}\"><td><a href=\"#{}\">{}</a></td><td class=\"verdict\">{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "<td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n",
        ok ? "ok" : "failed", name, name, ok ? "success" : "FAILED",
        html_escape(field(r, "failure")), html_escape(field(r, "arm")),
        html_escape(field(r, "side")), html_escape(field(r, "slices_planned")),
        html_escape(field(r, "retries")), html_escape(field(r, "sim_time_s")),
        html_escape(field(r, "wall_time_s")), measured(r));
  }
  html += "</tbody>\n</table>\n";
  for (const json& r : report.at("setups")) {
    const std::string name = field(r, "name");
    html += fmt::format("<h2 id=\"{}\">{}</h2>\n", html_escape(name), html_escape(name));
    if (r.contains("detail") && r["detail"].is_string())
      html += fmt::format("<p>{}: {}</p>\n", html_escape(field(r, "failure")),
                          html_escape(r["detail"].get<std::string>()));
    if (const std::string end = end_state(r); !end.empty())
      html += fmt::format("<p>At the end: {}.</p>\n", end);
    const auto f = figures.find(name);
    if (f == figures.end() || f->second.empty()) {
      html +=
          "<p class=\"note\">No key frames: run <code>cutpour demo --out DIR --render DIR</code> "
          "to add them.</p>\n";
      continue;
    }
    html += "<div class=\"frames\">\n";
    for (const PageFigure& p : f->second)
      html += fmt::format(
          "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>"
          "<figcaption>{1}</figcaption></figure>\n",
          html_escape(p.src), html_escape(p.caption));
    html += "</div>\n";
  }
  return html + "</body>\n</html>\n";
}

void write_demo_page(const std::string& path, const json& report,
                     const std::map<std::string, std::vector<PageFigure>>& figures) {
  std::ofstream out(path);
  if (!(out << demo_page(report, figures)))
    throw InputError(fmt::format("{}: cannot write the report page", path));
}

}  // namespace cutpour
