#pragma once
/// Progress of long work on stderr: a bar with a count, the item at hand and an ETA, redrawn in
/// place, only when stderr is a terminal; nothing at all otherwise (pipes, files, the tests).
#include <chrono>
#include <string>
#include <string_view>

namespace cutpour {

/// The progress line, e.g. "demo [########------------]  8/24  pour-cup-1-sink  ETA 0:12",
/// `width` characters at most (the bar shrinks to fit; the item is cut). ETA from the mean time
/// per item done so far; "ETA -" before the first. Pure: the same arguments, the same text.
std::string format_progress(std::string_view label, long done, long total, double elapsed_s,
                            std::string_view item = "", int width = 80);

/// "m:ss" (or "h:mm:ss") of a duration in seconds, rounded up; "-" when negative or not finite.
std::string format_duration(double seconds);

class Progress {
 public:
  /// Shows progress on stderr when `enabled` (by default: when stderr is a terminal).
  Progress(std::string label, long total, bool enabled = stderr_is_terminal());
  /// Clears the line.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// `item` is being worked on (shown until the next call), `done` items are finished.
  void update(long done, std::string_view item = "");
  /// One more item finished.
  void advance(std::string_view next_item = "") { update(done_ + 1, next_item); }
  /// Erases the line (before printing something else to the terminal); the next update draws
  /// it again.
  void clear();

  static bool stderr_is_terminal();

 private:
  void draw(bool force);

  std::string label_, item_;
  long total_, done_ = 0;
  bool enabled_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace cutpour
