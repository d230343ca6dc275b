#include "cutpour/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace cutpour {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "-";
  const long s = static_cast<long>(std::ceil(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

std::string format_progress(std::string_view label, long done, long total, double elapsed_s,
                            std::string_view item, int width) {
  total = std::max(total, 1L);
  done = std::clamp(done, 0L, total);
  const double eta = done > 0 ? elapsed_s / done * (total - done) : -1;
  const std::string count = fmt::format("{:>{}}/{}", done, fmt::formatted_size("{}", total), total);
  const std::string tail = fmt::format("  ETA {}", format_duration(eta));
  // label, " [", bar, "] ", count, "  " item, tail: the bar takes what is left, 10 to 30 cells.
  const int fixed = static_cast<int>(label.size() + 4 + count.size() + tail.size());
  const int bar = std::clamp(width - fixed - 2 - static_cast<int>(item.size()), 10, 30);
  const int filled = static_cast<int>(bar * done / total);
  std::string line = fmt::format("{} [{}{}] {}", label, std::string(filled, '#'),
                                 std::string(bar - filled, '-'), count);
  const int room = width - static_cast<int>(line.size() + tail.size()) - 2;
  if (!item.empty() && room > 0) line += "  " + std::string(item.substr(0, room));
  line += tail;
  return line.substr(0, std::max(width, 0));
}

bool Progress::stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

Progress::Progress(std::string label, long total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  clear();
}

void Progress::update(long done, std::string_view item) {
  const bool changed_item = item != item_;
  done_ = done;
  item_ = item;
  draw(changed_item || done_ >= total_);
}

void Progress::clear() {
  if (!enabled_ || !shown_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  shown_ = false;
}

void Progress::draw(bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && shown_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  int width = 80;
  if (winsize ws{}; ::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20)
    width = ws.ws_col - 1;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fputs(("\r\033[K" + format_progress(label_, done_, total_, elapsed, item_, width)).c_str(),
             stderr);
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace cutpour
