#include "aerobat/viz/replay.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/files.h"
#include "aerobat/io/hex.h"
#include "aerobat/io/data_dir.h"
#include "aerobat/io/yaml_reader.h"
#include "aerobat/math/scalar.h"
#include "aerobat/simulation/log_reader.h"

namespace aerobat::viz {

namespace {

/// The slack on the stride log rate / frame rate: a log rate that is a whole multiple of the frame rate
/// to rounding (1 kHz and 100 Hz) thins by that multiple, not one more.
constexpr double kStrideSlack = 1e-9;

using simulation::LogColumn;

// The columns the replay needs beyond the flight log's (which the log reader reads and checks).
const LogColumn kReplayColumns[] = {LogColumn::ref_x_m, LogColumn::ref_y_m, LogColumn::ref_z_m, LogColumn::ref_beta_deg,
                                    LogColumn::qd_w,    LogColumn::qd_x,    LogColumn::qd_y,    LogColumn::qd_z,
                                    LogColumn::err_m,   LogColumn::att_err_deg, LogColumn::wdot_radps2};

// ---- JSON text ---------------------------------------------------------------------------------------

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '<': out += "\\u003c"; break;  // never "</script>" inside the inlined data
      case '/': out += "\\/"; break;       // nor a page-template marker ("/*@...@*/")
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

class JsonArray {
 public:
  JsonArray(std::string& out, const char* format) : out_(out), format_(format) { out_ += '['; }
  ~JsonArray() { out_ += ']'; }
  void add(double x) {
    if (!first_) out_ += ',';
    first_ = false;
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, format_, x);
    // "-0.0000" and friends: keep them short and valid.
    out_ += (std::string(buffer).find_first_not_of("-0.") == std::string::npos) ? "0" : buffer;
  }
  void add(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) add(v[i]);
  }

 private:
  std::string& out_;
  const char* format_;
  bool first_ = true;
};

// ---- the planform's plates as outlines ---------------------------------------------------------------

// Span coordinates at which a surface's outline is drawn: its stations, or 41 cosine-spaced points of an
// elliptic surface.
std::vector<double> outline_spans_m(const geometry::Surface& surface) {
  std::vector<double> s_m;
  if (surface.law == geometry::ChordLaw::kElliptic) {
    constexpr int kPoints = 41;
    const double lo = surface.span_min_m(), hi = surface.span_max_m();
    for (int i = 0; i < kPoints; ++i) {
      s_m.push_back(lo + 0.5 * (hi - lo) * (1.0 - std::cos(math::kPi * i / (kPoints - 1))));
    }
  } else {
    for (const geometry::Station& st : surface.stations) s_m.push_back(st.span_m);
  }
  return s_m;
}

void append_plate(std::string& out, const geometry::Plate& plate, const Eigen::Vector3d& cg_B_m, bool& first) {
  const bool horizontal = plate.kind == geometry::PlateKind::kHorizontal;
  for (const geometry::Surface& surface : plate.surfaces) {
    if (!first) out += ',';
    first = false;
    out += "{\"name\":" + json_string(surface.name) + ",\"plate\":\"" + geometry::to_string(plate.kind) + "\"";
    std::string le, te;
    {
      JsonArray le_array(le, "%.5f"), te_array(te, "%.5f");
      for (const double s_m : outline_spans_m(surface)) {
        const double x_le_m = surface.x_le_at(s_m), chord_m = surface.chord_at(s_m);
        // Leading and trailing edge in B, relative to the CG (the log's position is the CG's).
        const Eigen::Vector3d le_B_m = horizontal ? Eigen::Vector3d(x_le_m, s_m, plate.offset_m)
                                                  : Eigen::Vector3d(x_le_m, plate.offset_m, s_m);
        le_array.add(le_B_m - cg_B_m);
        te_array.add(le_B_m - Eigen::Vector3d(chord_m, 0.0, 0.0) - cg_B_m);
      }
    }
    out += ",\"le_B_m\":" + le + ",\"te_B_m\":" + te + "}";
  }
}

// ---- the page ------------------------------------------------------------------------------------------

std::string base64(const std::string& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += kAlphabet[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

void replace_marker(std::string& page, const std::string& template_path, const std::string& marker,
                    const std::string& content) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos || page.find(marker, at + marker.size()) != std::string::npos) {
    throw InputError(template_path, 0, marker, "the page template must contain this marker exactly once");
  }
  page.replace(at, marker.size(), content);
}

std::string read_viewer_file(const std::string& path, const char* forbidden) {
  const std::string text = io::yaml::read_text_file(path);
  if (forbidden && text.find(forbidden) != std::string::npos) {
    throw InputError(path, 0, "", std::string("must not contain '") + forbidden + "' (it is inlined into the page)");
  }
  return text;
}

std::string read_library_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path, 0, "", "three.js not found at this path: run tools/install-deps.sh (npm ci in tools/viewer)");
  }
  return io::yaml::read_text_file(path);
}

}  // namespace

void ReplayOptions::validate() const {
  io::require_finite_positive("max_frame_rate_hz", max_frame_rate_hz);
  io::require_size("max_frames", max_frames, 2, std::numeric_limits<std::size_t>::max());
  io::require_size("strip_bins", strip_bins, 10, std::numeric_limits<std::size_t>::max());
}

std::string viewer_directory(const ReplayOptions& options) {
  if (!options.viewer_dir.empty()) return options.viewer_dir;
  if (const char* env = std::getenv("AEROBAT_VIEWER_DIR"); env && *env) return env;
  // The bundled data: share/aerobat/viewer of an installed aerobat, $AEROBAT_DATA_DIR, or tools/viewer
  // of the source tree for a build-tree executable (io/data_dir.h).
  if (const std::optional<io::DataDirectory> data = io::find_data_directory()) return data->viewer;
  throw InputError("", 0, "viewer", "the replay page's files (replay.html, three.js) were not found: " +
                                        io::data_directory_search_description() + ", or AEROBAT_VIEWER_DIR");
}

std::string replay_html(const std::string& log_path, const geometry::Planform& planform, const ReplayOptions& o,
                        ReplayFrames* frames_out) {
  o.validate();

  // The page's files first: a missing three.js is reported before the log is read.
  const std::string dir = viewer_directory(o);
  const std::string template_path = dir + "/replay.html";
  const std::string three_path = dir + "/node_modules/three/build/three.module.min.js";
  const std::string orbit_path = dir + "/node_modules/three/examples/jsm/controls/OrbitControls.js";
  const std::string three_js = read_library_file(three_path);
  const std::string orbit_js = read_library_file(orbit_path);
  std::string page = read_viewer_file(template_path, nullptr);
  const std::string css = read_viewer_file(dir + "/replay.css", "</style");
  const std::string app_js = read_viewer_file(dir + "/replay.js", "</script");

  // One pass over the log: the flight log's state columns and checks, plus the replay's columns.
  simulation::LogReadOptions read;
  read.extra_columns.assign(std::begin(kReplayColumns), std::end(kReplayColumns));
  read.extra_columns_reason =
      "the replay needs the reference, desired attitude and error columns of `aerobat simulate`'s log "
      "(docs/scenario-format.md)";
  const simulation::LogData log = simulation::load_log(log_path, read);
  const std::vector<double>& t_s = log.column(LogColumn::t_s);
  std::vector<dynamics::RigidBodyState> state;
  for (std::size_t i = 0; i < log.size(); ++i) state.push_back(log.state(i));
  if (log.planform_fingerprint && *log.planform_fingerprint != planform.fingerprint()) {
    throw InputError(log_path, 1, "planform_fingerprint",
                     "the log was recorded for '" + log.aircraft + "', not for the planform '" + planform.name + "' (" +
                         planform.source_file + ", fingerprint " + io::hex16(planform.fingerprint()) + ")",
                     io::hex16(*log.planform_fingerprint));
  }
  if (!planform.mass) {
    throw InputError(planform.source_file, 0, "mass_properties",
                     "the replay needs the planform's mass properties (CG for the drawing, mass for the net force)");
  }

  // Thinning: every stride-th row, the last always kept.
  const std::size_t n = log.size();
  std::vector<double> dt_s;
  for (std::size_t i = 1; i < n; ++i) dt_s.push_back(t_s[i] - t_s[i - 1]);
  std::nth_element(dt_s.begin(), dt_s.begin() + static_cast<long>(dt_s.size() / 2), dt_s.end());
  const double median_dt_s = dt_s[dt_s.size() / 2];
  ReplayFrames frames;
  frames.log_rows = n;
  frames.log_rate_hz = 1.0 / median_dt_s;
  frames.stride = std::max<std::size_t>(
      {1, static_cast<std::size_t>(std::ceil(frames.log_rate_hz / o.max_frame_rate_hz - kStrideSlack)),
       (n + o.max_frames - 2) / (o.max_frames - 1)});
  for (std::size_t i = 0; i < n; i += frames.stride) frames.row.push_back(i);
  if (frames.row.back() != n - 1) frames.row.push_back(n - 1);

  const double mass_kg = planform.mass->mass_kg;
  const auto v_I_mps = [&](std::size_t i) { return Eigen::Vector3d(state[i].q_IB * state[i].v_B_mps); };

  std::string data = "{\"meta\":{";
  data += "\"title\":" + json_string(o.title) + ",\"aircraft\":" + json_string(planform.name) +
          ",\"planform_file\":" + json_string(std::filesystem::path(planform.source_file).filename().string()) +
          ",\"log_file\":" + json_string(std::filesystem::path(log_path).filename().string()) +
          ",\"fingerprint\":\"" + io::hex16(planform.fingerprint()) + "\"";
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, ",\"log_rows\":%zu,\"stride\":%zu,\"log_rate_hz\":%.6g,\"mass_kg\":%.6g}",
                n, frames.stride, frames.log_rate_hz, mass_kg);
  data += buffer;

  // Display frames, column by column. Acceleration: central difference of v_I = R_IB v_B over one
  // display step either side (one-sided at the ends), which also smooths a noisy sensor log.
  std::string t, p, q, v, a, ref, qd, beta, err, att, wdot, thrust;
  {
    JsonArray t_a(t, "%.6f"), p_a(p, "%.4f"), q_a(q, "%.7f"), v_a(v, "%.4g"), a_a(a, "%.4g"), ref_a(ref, "%.4f"),
        qd_a(qd, "%.7f"), beta_a(beta, "%.5f"), err_a(err, "%.4g"), att_a(att, "%.4g"), wdot_a(wdot, "%.4g"),
        thrust_a(thrust, "%.4g");
    for (const std::size_t i : frames.row) {
      const auto& s = state[i];
      const auto x = [&](LogColumn column) { return log.at(column, i); };
      t_a.add(t_s[i]);
      p_a.add(s.p_I_m);
      q_a.add(s.q_IB.w());
      q_a.add(s.q_IB.x());
      q_a.add(s.q_IB.y());
      q_a.add(s.q_IB.z());
      v_a.add(v_I_mps(i));
      const std::size_t lo = i >= frames.stride ? i - frames.stride : 0, hi = std::min(n - 1, i + frames.stride);
      a_a.add(Eigen::Vector3d((v_I_mps(hi) - v_I_mps(lo)) / (t_s[hi] - t_s[lo])));
      ref_a.add(Eigen::Vector3d(x(LogColumn::ref_x_m), x(LogColumn::ref_y_m), x(LogColumn::ref_z_m)));
      beta_a.add(x(LogColumn::ref_beta_deg) * math::kRadiansPerDegree);
      const Eigen::Quaterniond qd_IB =
          Eigen::Quaterniond(x(LogColumn::qd_w), x(LogColumn::qd_x), x(LogColumn::qd_y), x(LogColumn::qd_z)).normalized();
      qd_a.add(qd_IB.w());
      qd_a.add(qd_IB.x());
      qd_a.add(qd_IB.y());
      qd_a.add(qd_IB.z());
      err_a.add(x(LogColumn::err_m));
      att_a.add(x(LogColumn::att_err_deg));
      wdot_a.add(x(LogColumn::wdot_radps2));
      thrust_a.add(x(LogColumn::thrust_N));
    }
  }
  data += ",\"frames\":{\"t_s\":" + t + ",\"p_I_m\":" + p + ",\"q_IB\":" + q + ",\"v_I_mps\":" + v +
          ",\"a_I_mps2\":" + a + ",\"ref_p_I_m\":" + ref + ",\"qd_IB\":" + qd + ",\"ref_beta_rad\":" + beta +
          ",\"err_m\":" + err + ",\"att_err_deg\":" + att + ",\"wdot_radps2\":" + wdot + ",\"thrust_N\":" + thrust + "}";

  // Time-series strip: min and max of the full log per bin.
  const std::size_t bins = std::min(o.strip_bins, n);
  std::string st, e_lo, e_hi, w_lo, w_hi;
  {
    JsonArray st_a(st, "%.6f"), e_lo_a(e_lo, "%.4g"), e_hi_a(e_hi, "%.4g"), w_lo_a(w_lo, "%.4g"), w_hi_a(w_hi, "%.4g");
    for (std::size_t b = 0; b < bins; ++b) {
      const std::size_t begin = b * n / bins, end = std::max(begin + 1, (b + 1) * n / bins);
      const std::vector<double>& err_m = log.column(LogColumn::err_m), &wdot_radps2 = log.column(LogColumn::wdot_radps2);
      double e_min = err_m[begin], e_max = e_min, w_min = wdot_radps2[begin], w_max = w_min;
      for (std::size_t i = begin; i < end; ++i) {
        e_min = std::min(e_min, err_m[i]);
        e_max = std::max(e_max, err_m[i]);
        w_min = std::min(w_min, wdot_radps2[i]);
        w_max = std::max(w_max, wdot_radps2[i]);
      }
      st_a.add(t_s[begin]);
      e_lo_a.add(e_min);
      e_hi_a.add(e_max);
      w_lo_a.add(w_min);
      w_hi_a.add(w_max);
    }
  }
  data += ",\"strip\":{\"t_s\":" + st + ",\"err_min_m\":" + e_lo + ",\"err_max_m\":" + e_hi +
          ",\"wdot_min_radps2\":" + w_lo + ",\"wdot_max_radps2\":" + w_hi + "}";

  // The airplane: plate outlines and propeller disc in B, relative to the CG.
  const Eigen::Vector3d cg_B_m = planform.mass->cg_B_m;
  data += ",\"airplane\":{\"surfaces\":[";
  bool first = true;
  for (const geometry::Plate* plate : planform.plates()) append_plate(data, *plate, cg_B_m, first);
  data += "]";
  if (planform.propeller) {
    std::string hub;
    {
      JsonArray hub_a(hub, "%.5f");
      hub_a.add(Eigen::Vector3d(planform.propeller->hub_B_m - cg_B_m));
    }
    std::snprintf(buffer, sizeof buffer, ",\"propeller\":{\"hub_B_m\":%s,\"radius_m\":%.5f}", hub.c_str(),
                  planform.propeller->radius_m());
    data += buffer;
  } else {
    data += ",\"propeller\":null";
  }
  data += "}}";

  const std::string title = o.title.empty()
                                ? planform.name + " replay: " + std::filesystem::path(log_path).filename().string()
                                : o.title;
  const std::string importmap = "{\"imports\":{\"three\":\"data:text/javascript;base64," + base64(three_js) +
                                "\",\"three/addons/controls/OrbitControls.js\":\"data:text/javascript;base64," +
                                base64(orbit_js) + "\"}}";
  replace_marker(page, template_path, "/*@AEROBAT_CSS@*/", css);
  replace_marker(page, template_path, "/*@AEROBAT_IMPORTMAP@*/", importmap);
  replace_marker(page, template_path, "/*@AEROBAT_DATA@*/", data);
  replace_marker(page, template_path, "/*@AEROBAT_APP@*/", app_js);
  replace_marker(page, template_path, "@AEROBAT_TITLE@", html_escape(title));  // last: a title holds any text
  if (frames_out) *frames_out = frames;
  return page;
}

ReplayFrames write_replay(const std::string& log_path, const geometry::Planform& planform, const std::string& html_path,
                          const ReplayOptions& options) {
  ReplayFrames frames;
  const std::string page = replay_html(log_path, planform, options, &frames);
  io::write_file_atomically(html_path, page);
  return frames;
}

}  // namespace aerobat::viz
