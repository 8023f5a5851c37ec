// The 3-D flight replay: one self-contained HTML page (three.js and the data inlined) that replays a
// simulation log with the airplane drawn from its planform's plates (docs/viewer.md).
//
// Frames: the page's data stay in the log's frames (positions in NED I, attitudes q_IB, plate outlines
// in B relative to the CG). The one conversion to three.js's y-up world is in tools/viewer/replay.js
// (`nedToThree`): x3 = north, y3 = up = -down, z3 = east, a rotation of +90 deg about north.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "aerobat/geometry/planform.h"

namespace aerobat::viz {

struct ReplayOptions {
  /// Display frames per second of log time: a denser log is thinned to every k-th row, k the smallest
  /// integer that keeps the rate at or below this (a 1 kHz log becomes 100 Hz). > 0.
  double max_frame_rate_hz = 100.0;
  /// Upper bound on the display frames of a long log (k grows further if needed). >= 2.
  std::size_t max_frames = 20000;
  /// Bins of the time-series strip; each bin keeps the min and max of the full log over its interval,
  /// so short peaks survive the thinning. >= 10.
  std::size_t strip_bins = 1200;
  /// Directory holding replay.html, replay.css, replay.js and node_modules/three; "" = the
  /// environment variable AEROBAT_VIEWER_DIR, else the bundled data's viewer folder (io/data_dir.h:
  /// share/aerobat/viewer next to an installed executable, $AEROBAT_DATA_DIR, or for a build-tree
  /// executable tools/viewer of its source tree).
  std::string viewer_dir;
  /// Page title; "" = "<aircraft> replay: <log file name>".
  std::string title;
  /// max_frame_rate_hz finite and > 0, max_frames >= 2, strip_bins >= 10.
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

/// The log, thinned for display, with the derived quantities the page draws.
struct ReplayFrames {
  std::size_t log_rows = 0;   ///< rows in the log
  std::size_t stride = 1;     ///< display frame i is log row i * stride (the last row is always kept)
  std::vector<std::size_t> row;  ///< log row index of each display frame
  double log_rate_hz = 0.0;   ///< 1 / median time step of the log
};

/// Reads the log with the flight-log reader (identification/flight_log.h) plus the replay's own
/// columns (ref_x_m, ref_y_m, ref_z_m, ref_beta_deg, qd_w..qd_z, err_m, att_err_deg, wdot_radps2), checks
/// the provenance fingerprint against `planform` and builds the page.
/// @throws aerobat::InputError if the options are out of range (ReplayOptions::validate), or naming file,
///         line, column and value: missing columns, bad numbers, a log recorded for another planform, a
///         planform without mass properties, a missing three.js.
std::string replay_html(const std::string& log_path, const geometry::Planform& planform,
                        const ReplayOptions& options = {}, ReplayFrames* frames = nullptr);

/// replay_html written atomically to `html_path`: on any error no file is written.
/// @throws aerobat::InputError as replay_html, or naming `html_path` if it cannot be written.
ReplayFrames write_replay(const std::string& log_path, const geometry::Planform& planform,
                          const std::string& html_path, const ReplayOptions& options = {});

/// The directory replay_html reads its page and three.js from, for `options` (see viewer_dir).
/// @throws aerobat::InputError if none is given and no bundled data directory is found
std::string viewer_directory(const ReplayOptions& options);

}  // namespace aerobat::viz
