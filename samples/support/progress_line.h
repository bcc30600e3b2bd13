// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pcl_ufm/progress.h>

#include <chrono>

namespace pcl_ufm {
namespace samples {

/** A one-line progress display on stderr ("stage NN%"), rewritten in place. It shows
 * only once the run has taken a second (small clouds print nothing) and only when
 * enabled: by default when stderr is a terminal, never in pipes unless asked. */
class ProgressLine {
 public:
  /** \param enabled false: the callback only answers true */
  explicit ProgressLine(bool enabled);
  ~ProgressLine();

  /** The callback to give setProgressCallback (never cancels). */
  ProgressCallback
  callback();

  /** Ends the line (a newline) if anything was shown. */
  void
  finish();

  /** Whether stderr is a terminal. */
  static bool
  stderrIsTerminal();

 private:
  bool
  show(Stage stage, double fraction);

  bool enabled_;
  bool shown_ = false;
  int last_percent_ = -1;
  Stage last_stage_ = Stage::preparation;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace samples
} // namespace pcl_ufm
