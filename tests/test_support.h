// Helpers shared by the tests: where the shipped files are, and small planforms built in code.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/force_model.h"
#include "aerobat/geometry/planform.h"

namespace aerobat::testing {

inline std::string source_path(const std::string& relative) { return std::string(AEROBAT_SOURCE_DIR) + "/" + relative; }

inline geometry::Planform shipped_planform(const std::string& name) {
  return geometry::load_planform(source_path("planforms/" + name + ".yaml"));
}

/// The bundled Nexus (planforms/nexus.yaml), loaded once per test binary.
inline const geometry::Planform& nexus() {
  static const geometry::Planform planform = shipped_planform("nexus");
  return planform;
}

/// Its lifting-line constants (aero::compute_constants), computed once per test binary.
inline const aero::AerodynamicConstants& nexus_constants() {
  static const aero::AerodynamicConstants constants = aero::compute_constants(nexus());
  return constants;
}

/// The controller's force model of the Nexus (its simple-model constants, air density, propeller disc
/// and mass), built once per test binary.
inline const control::ForceModel& nexus_force_model() {
  static const control::ForceModel model{nexus_constants().simple, nexus().air_density_kg_m3,
                                         nexus().propeller->disc_area_m2(), nexus().mass->mass_kg};
  return model;
}

/// True if `dir` holds no temporary directory of the report `name` (.<name>.partial, .<name>.partial-<pid>).
inline bool no_partial_report(const std::filesystem::path& dir, const std::string& name) {
  const std::string stem = "." + name + ".partial";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().compare(0, stem.size(), stem) == 0) return false;
  }
  return true;
}

/// The whole content of a file, byte for byte ("" if it cannot be opened).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The lines of a text, without their line ends.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

constexpr double kPi = 3.14159265358979323846;
inline double deg(double degrees) { return degrees * kPi / 180.0; }

}  // namespace aerobat::testing

// unique_temp_dir and the prerequisites: their headers here, so that they are one block at the end.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "aerobat/report/report_writer.h"
#include "aerobat/viz/replay.h"

namespace aerobat::testing {

/// A new, empty directory `<temporary directory>/<stem>_<pid>_XXXXXX` made by mkdtemp: unique to this
/// process and this call, so two test runs on one machine (or two tests of one run) never share it.
/// The caller removes it. @throws std::runtime_error if it cannot be made.
inline std::filesystem::path unique_temp_dir(const std::string& stem) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot make a temporary directory " + pattern + ": " + std::strerror(errno));
  }
  return pattern;
}

/// The installed tools some tests need, all installed by tools/install-deps.sh. Each returns "" when the
/// tool is there, else one line naming what is missing and how to install it. One test per tool
/// (Prerequisites.*) fails with that line; every test that needs the tool starts with
/// AEROBAT_SKIP_WITHOUT(missing_x(), "Prerequisites.X") and is skipped with a pointer to it, so a missing
/// tool is one failure that says what to install, not a dozen that do not.
/// The npm packages where the replay reads them (viz::viewer_directory: $AEROBAT_VIEWER_DIR or the source
/// tree's tools/viewer) and where the browser test's script finds playwright-core.
inline std::string missing_viewer_node_modules() {
  const std::string page_dir = viz::viewer_directory(viz::ReplayOptions{});
  for (const std::string& file : {page_dir + "/node_modules/three/build/three.module.min.js",
                                  page_dir + "/node_modules/three/examples/jsm/controls/OrbitControls.js",
                                  source_path("tools/viewer/node_modules/playwright-core/package.json")}) {
    if (!std::filesystem::exists(file)) {
      return "the replay viewer's npm packages are not installed (no " + file +
             "): run tools/install-deps.sh (npm ci in tools/viewer)";
    }
  }
  return "";
}

/// The browser of the replay's test: $AEROBAT_CHROMIUM or /usr/bin/chromium.
inline std::string chromium_path() {
  const char* env = std::getenv("AEROBAT_CHROMIUM");
  return env && *env ? env : "/usr/bin/chromium";
}

inline std::string missing_chromium_or_node() {
  if (!std::filesystem::exists(chromium_path())) {
    return "Chromium not found at " + chromium_path() +
           ": run tools/install-deps.sh (Debian package chromium) or set AEROBAT_CHROMIUM";
  }
  if (std::system("command -v node > /dev/null 2>&1") != 0) {
    return "node not found on PATH: run tools/install-deps.sh (Debian packages nodejs npm)";
  }
  return "";
}

/// gnuplot as `aerobat report` finds it ($AEROBAT_GNUPLOT or PATH; report::find_gnuplot).
inline std::string missing_gnuplot() {
  try {
    report::find_gnuplot();
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace aerobat::testing

/// Skips the current test when `missing` (one of the missing_* above) is not empty, pointing to the
/// prerequisite test that fails with the same message.
#define AEROBAT_SKIP_WITHOUT(missing, prerequisite_test)                                                   \
  do {                                                                                                     \
    const std::string aerobat_missing_prerequisite = (missing);                                            \
    if (!aerobat_missing_prerequisite.empty()) {                                                           \
      GTEST_SKIP() << aerobat_missing_prerequisite << " (see the failing test " << (prerequisite_test) << ")"; \
    }                                                                                                      \
  } while (0)
