// Reading and validating planform files. The schema is documented in docs/planform-format.md.
//
// Every problem throws aerobat::InputError naming the file, the 1-based line, the dotted field path and
// the value as written. The readers below never use yaml-cpp's as<T>(): it accepts .nan/.inf, quoted
// numbers and hexadecimal integers silently, and reports failures without the field's path.
#include "aerobat/error.h"
#include "aerobat/geometry/planform.h"

#include <Eigen/Cholesky>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace aerobat::geometry {
namespace {

using Keys = std::vector<std::string>;

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinSolverStations = 8;
constexpr int kMaxSolverStations = 2000;
/// Slack of the inertia triangle inequality, as a fraction of the trace: a lamina has Izz = Ixx + Iyy
/// exactly, and moments rounded to three significant figures can miss that by about 0.4 % of the trace.
constexpr double kInertiaTriangleSlack = 5e-3;

// --- Text helpers ----------------------------------------------------------------------------------

/// The value of a node as written: the scalar (quoted if it was quoted), or a one-line flow rendering.
std::string written(const YAML::Node& node) {
  if (node.IsScalar()) return node.Tag() == "!" ? "\"" + node.Scalar() + "\"" : node.Scalar();
  if (!node.IsSequence() && !node.IsMap()) return "";
  YAML::Emitter emitter;
  emitter << YAML::Flow << node;
  std::string text = emitter.c_str();
  constexpr std::size_t kMaxLength = 80;
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength - 3) + "...";
  return text;
}

std::string kind_of(const YAML::Node& node) {
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  if (node.IsScalar()) return node.Tag() == "!" ? "a quoted string" : "a string";
  return "no value";
}

std::string lower(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return text;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string join(const Keys& words) {
  std::string out;
  for (const std::string& word : words) out += (out.empty() ? "" : ", ") + word;
  return out;
}

/// How far `given` is from `candidate`: the edit distance, or 1 if `given` is `candidate` without its
/// end (a key written without its unit suffix, "span" for "span_m").
std::size_t distance(const std::string& given, const std::string& candidate) {
  const std::string a = lower(given);
  const std::string b = lower(candidate);
  if (a.size() >= 3 && a.size() < b.size() && b.compare(0, a.size(), a) == 0) return 1;
  return edit_distance(a, b);
}

/// "did you mean 'chord_m'? allowed: a, b, c" (the suggestion only when one is close enough).
std::string suggest(const std::string& given, const Keys& allowed) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, given.size() / 3) + 1;
  for (const std::string& candidate : allowed) {
    if (distance(given, candidate) < best_distance) best = candidate, best_distance = distance(given, candidate);
  }
  const std::string hint = best.empty() ? "" : "did you mean '" + best + "'? ";
  return hint + "allowed: " + join(allowed);
}

/// The text of 0-based line `index` of `text`, trimmed ("" if there is no such line).
std::string line_text(const std::string& text, int index) {
  std::istringstream lines(text);
  std::string line;
  for (int i = 0; std::getline(lines, line); ++i) {
    if (i < index) continue;
    const auto first = line.find_first_not_of(" \t\r");
    const auto last = line.find_last_not_of(" \t\r");
    return first == std::string::npos ? "" : line.substr(first, last - first + 1);
  }
  return "";
}

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

// --- Numbers (locale-independent, strict) ---------------------------------------------------------

/// True for the spellings of NaN and infinity that YAML or strtod accept (.nan, .inf, -.Inf, inf, ...).
bool names_non_finite(const std::string& text) {
  std::string body = lower(text);
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.erase(0, 1);
  if (!body.empty() && body[0] == '.') body.erase(0, 1);
  return body == "nan" || body == "inf" || body == "infinity";
}

template <typename T>
struct Parsed {
  std::optional<T> value;     ///< set if all of the text is one number of type T
  bool out_of_range = false;  ///< the text is a number, but T cannot hold it
};

/// The number in `text` if all of it is one (an optional leading '+' is allowed).
template <typename T>
Parsed<T> parse_whole(const std::string& text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin == end || *begin == '+' || *begin == '-') return {};  // "+", "++1", "+-1"
  }
  T value{};
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (stop != end) return {};
  if (error == std::errc::result_out_of_range) return {std::nullopt, true};
  if (error != std::errc()) return {};
  return {value, false};
}

// --- Field: a node, its dotted path and its file ---------------------------------------------------

class Field {
 public:
  /// `line` (1-based) overrides the node's own: yaml-cpp marks an empty value on the line after its key.
  Field(YAML::Node node, std::string path, std::string file, int line = 0)
      : node_(std::move(node)),
        path_(std::move(path)),
        file_(std::move(file)),
        line_(line > 0 ? line : line_of(node_.Mark())) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }

  /// A named part of this field: path "<path>.<name>".
  Field child(const std::string& name, const YAML::Node& node, int line = 0) const {
    return Field(node, path_.empty() ? name : path_ + "." + name, file_, line);
  }
  /// Another node under the same path (e.g. a malformed key of this mapping).
  Field at(const YAML::Node& node) const { return Field(node, path_, file_); }
  /// Element i of this sequence: path "<path>[i]".
  Field element(std::size_t i, const YAML::Node& node) const {
    return Field(node, path_ + "[" + std::to_string(i) + "]", file_);
  }

  /// Throws an InputError at this field, with its value as written.
  [[noreturn]] void fail(const std::string& problem) const { fail(problem, written(node_)); }
  [[noreturn]] void fail(const std::string& problem, const std::string& value) const {
    throw InputError(file_, line_, path_, problem, value);
  }

 private:
  YAML::Node node_;
  std::string path_;
  std::string file_;
  int line_;
};

void expect_map(const Field& field) {
  if (!field.node().IsMap()) field.fail("expected a mapping of keys, got " + kind_of(field.node()));
}

std::vector<Field> sequence(const Field& field, std::size_t min_size, const std::string& what) {
  if (!field.node().IsSequence()) field.fail("expected a sequence of " + what + ", got " + kind_of(field.node()));
  if (field.node().size() < min_size) field.fail("needs at least " + std::to_string(min_size) + " " + what);
  std::vector<Field> elements;
  for (std::size_t i = 0; i < field.node().size(); ++i) elements.push_back(field.element(i, field.node()[i]));
  return elements;
}

// --- Map: a mapping checked for duplicate and unknown keys -----------------------------------------

class Map {
 public:
  /// Checks that `field` is a mapping whose keys are plain scalars, distinct, and among `allowed`.
  /// yaml-cpp 0.7 keeps every pair of a mapping, duplicates included, in document order, so a second
  /// occurrence of a key is seen here while iterating (operator[] would silently return the first).
  Map(Field field, const Keys& allowed) : field_(std::move(field)) {
    expect_map(field_);
    for (auto it = field_.node().begin(); it != field_.node().end(); ++it) add(it->first, it->second, allowed);
  }

  const Field& field() const { return field_; }
  bool has(const std::string& key) const { return find(key) != nullptr; }

  Field required(const std::string& key) const {
    if (const Entry* entry = find(key)) return entry->value;
    field_.child(key, field_.node()).fail("missing required key '" + key + "'", "");
  }

  std::optional<Field> optional(const std::string& key) const {
    const Entry* entry = find(key);
    return entry ? std::optional<Field>(entry->value) : std::nullopt;
  }

  /// Rejects keys that are valid for the mapping in general but not in this case (`context`).
  void restrict_to(const Keys& subset, const std::string& context) const {
    for (const Entry& entry : entries_) {
      if (std::find(subset.begin(), subset.end(), entry.key) != subset.end()) continue;
      entry.key_field.fail("key does not apply to " + context + " (allowed: " + join(subset) + ")");
    }
  }

 private:
  struct Entry {
    std::string key;
    Field key_field;  ///< the key node, for messages about the key itself
    Field value;
  };

  void add(const YAML::Node& key, const YAML::Node& value, const Keys& allowed) {
    if (!key.IsScalar()) field_.at(key).fail("keys must be plain names, not " + kind_of(key));
    const Field key_field = field_.child(key.Scalar(), key);
    if (const Entry* first = find(key.Scalar())) {
      key_field.fail("duplicate key (first given on line " + std::to_string(first->key_field.line()) + ")");
    }
    if (std::find(allowed.begin(), allowed.end(), key.Scalar()) == allowed.end()) {
      key_field.fail("unknown key; " + suggest(key.Scalar(), allowed));
    }
    const int value_line = value.IsNull() ? key_field.line() : 0;
    entries_.push_back({key.Scalar(), key_field, field_.child(key.Scalar(), value, value_line)});
  }

  const Entry* find(const std::string& key) const {
    for (const Entry& entry : entries_) {
      if (entry.key == key) return &entry;
    }
    return nullptr;
  }

  Field field_;
  std::vector<Entry> entries_;
};

// --- Scalar readers -------------------------------------------------------------------------------

const std::string& plain_scalar(const Field& field, const std::string& expected) {
  if (!field.node().IsScalar() || field.node().Tag() == "!") {
    field.fail("expected " + expected + ", got " + kind_of(field.node()));
  }
  return field.node().Scalar();
}

double finite(const Field& field) {
  const std::string& text = plain_scalar(field, "a number");
  const Parsed<double> parsed = parse_whole<double>(text);
  if (names_non_finite(text) || (parsed.value && !std::isfinite(*parsed.value))) {
    field.fail("must be a finite number (NaN and infinity are not allowed)");
  }
  if (parsed.out_of_range) field.fail("is out of the range of a double-precision number");
  if (!parsed.value) field.fail("expected a number");
  return *parsed.value;
}

double positive(const Field& field) {
  const double value = finite(field);
  if (!(value > 0.0)) field.fail("must be > 0");
  return value;
}

int integer(const Field& field, int min, int max) {
  const std::string& text = plain_scalar(field, "an integer");
  const Parsed<long long> parsed = parse_whole<long long>(text);
  if (parsed.out_of_range) field.fail("must be between " + std::to_string(min) + " and " + std::to_string(max));
  if (!parsed.value) {
    field.fail(parse_whole<double>(text).value ? "must be an integer (no decimal point or exponent)"
                                               : "expected an integer");
  }
  const long long value = *parsed.value;
  if (value < min) field.fail("must be >= " + std::to_string(min));
  if (value > max) field.fail("must be <= " + std::to_string(max));
  return static_cast<int>(value);
}

std::string name(const Field& field) {
  if (!field.node().IsScalar()) field.fail("expected a string, got " + kind_of(field.node()));
  if (field.node().Scalar().empty()) field.fail("must not be empty");
  return field.node().Scalar();
}

/// One of `options` by name; the error lists them (and suggests the closest).
template <typename Enum>
Enum choice(const Field& field, const std::vector<std::pair<std::string, Enum>>& options, const std::string& what) {
  const std::string given = name(field);
  Keys names;
  for (const auto& [option, value] : options) {
    if (option == given) return value;
    names.push_back(option);
  }
  field.fail("unknown " + what + "; " + suggest(given, names));
}

Eigen::Vector3d vector3(const Field& field) {
  const std::vector<Field> parts = sequence(field, 0, "numbers");
  if (parts.size() != 3) field.fail("expected exactly 3 numbers [x, y, z]");
  return {finite(parts[0]), finite(parts[1]), finite(parts[2])};
}

double finite_or(const Map& map, const std::string& key, double fallback) {
  const std::optional<Field> field = map.optional(key);
  return field ? finite(*field) : fallback;
}

std::optional<double> optional_positive(const Map& map, const std::string& key) {
  const std::optional<Field> field = map.optional(key);
  return field ? std::optional<double>(positive(*field)) : std::nullopt;
}

// --- Mass properties and propeller ----------------------------------------------------------------

/// Rejects a tensor that is not positive definite, or whose moments no rigid body can have
/// (I_aa + I_bb >= I_cc for every permutation: I_xx + I_yy - I_zz = 2 sum m z^2 >= 0).
void check_inertia(const Field& field, const Eigen::Matrix3d& inertia) {
  if (Eigen::LLT<Eigen::Matrix3d>(inertia).info() != Eigen::Success) {
    field.fail("inertia tensor is not positive definite (the products of inertia are too large)");
  }
  const char* axes = "xyz";
  for (int c = 0; c < 3; ++c) {
    const int a = (c + 1) % 3;
    const int b = (c + 2) % 3;
    if (inertia(a, a) + inertia(b, b) >= inertia(c, c) - kInertiaTriangleSlack * inertia.trace()) continue;
    field.fail(std::string("violates the triangle inequality I") + axes[a] + axes[a] + " + I" + axes[b] + axes[b] +
               " >= I" + axes[c] + axes[c] + ": no rigid body has these moments of inertia");
  }
}

/// The six entries of the symmetric tensor about the CG; xy, xz, yz are the tensor's off-diagonal
/// entries I_xy = -sum m x y (etc.), not the positive products of inertia.
Eigen::Matrix3d read_inertia(const Field& field) {
  const Map map(field, {"xx", "yy", "zz", "xy", "xz", "yz"});
  const double xx = positive(map.required("xx"));
  const double yy = positive(map.required("yy"));
  const double zz = positive(map.required("zz"));
  const double xy = finite(map.required("xy"));
  const double xz = finite(map.required("xz"));
  const double yz = finite(map.required("yz"));
  Eigen::Matrix3d inertia;
  inertia << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  check_inertia(field, inertia);
  return inertia;
}

MassProperties read_mass_properties(const Field& field) {
  const Map map(field, {"mass_kg", "cg_m", "inertia_kg_m2"});
  MassProperties mass;
  mass.mass_kg = positive(map.required("mass_kg"));
  mass.cg_B_m = vector3(map.required("cg_m"));
  mass.inertia_B_kg_m2 = read_inertia(map.required("inertia_kg_m2"));
  return mass;
}

Propeller read_propeller(const Field& field) {
  const Map map(field, {"diameter_m", "hub_m", "max_thrust_N", "rotor_inertia_kg_m2", "mass_kg"});
  Propeller propeller;
  propeller.diameter_m = positive(map.required("diameter_m"));
  propeller.hub_B_m = vector3(map.required("hub_m"));
  propeller.max_thrust_N = positive(map.required("max_thrust_N"));
  propeller.rotor_inertia_kg_m2 = optional_positive(map, "rotor_inertia_kg_m2");
  propeller.mass_kg = optional_positive(map, "mass_kg");
  return propeller;
}

// --- Surfaces -------------------------------------------------------------------------------------

const Keys kSurfaceKeys = {"name",         "stations",    "shape",       "span_m",
                           "chord_m",      "x_le_m",      "center_m",    "root_chord_m",
                           "tip_chord_m",  "x_le_root_m", "sweep_le_deg", "x_quarter_chord_m"};
const Keys kStationsKeys = {"name", "stations"};
const Keys kRectangularKeys = {"name", "shape", "span_m", "chord_m", "x_le_m", "center_m"};
const Keys kTaperedKeys = {"name",        "shape",       "span_m",       "root_chord_m",
                           "tip_chord_m", "x_le_root_m", "sweep_le_deg", "center_m"};
const Keys kEllipticKeys = {"name", "shape", "span_m", "root_chord_m", "x_quarter_chord_m", "center_m"};

enum class Shape { kRectangular, kTapered, kElliptic };

/// One [span_m, x_le_m, chord_m] station; `previous` (if any) must lie strictly before it in span.
Station read_station(const Field& field, const Station* previous) {
  const std::vector<Field> parts = sequence(field, 0, "numbers");
  if (parts.size() != 3) field.fail("expected exactly 3 numbers [span_m, x_le_m, chord_m]");
  const Field span = field.child("span_m", parts[0].node());
  Station station{finite(span), finite(field.child("x_le_m", parts[1].node())),
                  positive(field.child("chord_m", parts[2].node()))};
  if (!previous) return station;
  if (station.span_m == previous->span_m) {
    span.fail("equals the previous station's span_m: stations of one surface may not overlap");
  }
  if (!(station.span_m > previous->span_m)) {
    span.fail("is less than the previous station's span_m: stations must be in strictly increasing span order");
  }
  return station;
}

std::vector<Station> read_stations(const Field& field) {
  std::vector<Station> stations;
  for (const Field& element : sequence(field, 2, "stations [span_m, x_le_m, chord_m]")) {
    stations.push_back(read_station(element, stations.empty() ? nullptr : &stations.back()));
  }
  return stations;
}

double sweep_le_rad(const Map& map) {
  const std::optional<Field> field = map.optional("sweep_le_deg");
  const double sweep_deg = field ? finite(*field) : 0.0;
  if (!(std::abs(sweep_deg) < 90.0)) field->fail("must be between -90 and 90 (exclusive)");
  return sweep_deg * kPi / 180.0;
}

void read_rectangular(const Map& map, Surface& surface) {
  map.restrict_to(kRectangularKeys, "shape rectangular");
  const double half_span_m = 0.5 * positive(map.required("span_m"));
  const double chord_m = positive(map.required("chord_m"));
  const double x_le_m = finite(map.required("x_le_m"));
  const double centre_m = finite_or(map, "center_m", 0.0);
  surface.stations = {{centre_m - half_span_m, x_le_m, chord_m}, {centre_m + half_span_m, x_le_m, chord_m}};
}

/// Three stations: tip, root, tip. A positive sweep puts the tips' leading edge further aft (-x).
void read_tapered(const Map& map, Surface& surface) {
  map.restrict_to(kTaperedKeys, "shape tapered");
  const double half_span_m = 0.5 * positive(map.required("span_m"));
  const double root_chord_m = positive(map.required("root_chord_m"));
  const double tip_chord_m = positive(map.required("tip_chord_m"));
  const double x_le_root_m = finite(map.required("x_le_root_m"));
  const double x_le_tip_m = x_le_root_m - half_span_m * std::tan(sweep_le_rad(map));
  const double centre_m = finite_or(map, "center_m", 0.0);
  surface.stations = {{centre_m - half_span_m, x_le_tip_m, tip_chord_m},
                      {centre_m, x_le_root_m, root_chord_m},
                      {centre_m + half_span_m, x_le_tip_m, tip_chord_m}};
}

/// Two end stations carrying the true tip values (chord 0, leading edge on the quarter-chord line).
void read_elliptic(const Map& map, Surface& surface) {
  map.restrict_to(kEllipticKeys, "shape elliptic");
  const double half_span_m = 0.5 * positive(map.required("span_m"));
  surface.law = ChordLaw::kElliptic;
  surface.elliptic_root_chord_m = positive(map.required("root_chord_m"));
  surface.elliptic_quarter_chord_x_m = finite(map.required("x_quarter_chord_m"));
  const double centre_m = finite_or(map, "center_m", 0.0);
  const double x_m = surface.elliptic_quarter_chord_x_m;
  surface.stations = {{centre_m - half_span_m, x_m, 0.0}, {centre_m + half_span_m, x_m, 0.0}};
}

Surface read_surface(const Field& field, std::size_t index) {
  const Map map(field, kSurfaceKeys);
  Surface surface;
  surface.name = map.has("name") ? name(map.required("name")) : "surface" + std::to_string(index);
  if (map.has("stations") && map.has("shape")) {
    map.required("shape").fail("a surface has either 'stations' or 'shape', not both");
  }
  if (map.has("stations")) {
    map.restrict_to(kStationsKeys, "a surface given by stations");
    surface.stations = read_stations(map.required("stations"));
    return surface;
  }
  if (!map.has("shape")) field.fail("a surface needs either 'stations' or 'shape' (rectangular, tapered, elliptic)", "");
  const Shape shape = choice<Shape>(
      map.required("shape"),
      {{"rectangular", Shape::kRectangular}, {"tapered", Shape::kTapered}, {"elliptic", Shape::kElliptic}}, "shape");
  if (shape == Shape::kRectangular) read_rectangular(map, surface);
  if (shape == Shape::kTapered) read_tapered(map, surface);
  if (shape == Shape::kElliptic) read_elliptic(map, surface);
  return surface;
}

// --- Plates, solver, planform ---------------------------------------------------------------------

/// The lifting line of a plate runs over one continuous span: surfaces may overlap but leave no gap.
void check_no_gaps(const std::vector<Field>& fields, const std::vector<Surface>& surfaces) {
  std::vector<std::size_t> order(surfaces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return surfaces[a].span_min_m() < surfaces[b].span_min_m(); });
  double covered_to_m = surfaces[order.front()].span_max_m();
  for (const std::size_t i : order) {
    const Surface& surface = surfaces[i];
    if (surface.span_min_m() > covered_to_m) {
      std::ostringstream problem;
      problem << "leaves a gap in the plate's span between " << covered_to_m << " m and " << surface.span_min_m()
              << " m; the surfaces of one plate must cover one continuous span";
      fields[i].fail(problem.str(), "");
    }
    covered_to_m = std::max(covered_to_m, surface.span_max_m());
  }
}

Plate read_plate(const Field& field, PlateKind kind) {
  const Map map(field, {"offset_m", "surfaces"});
  Plate plate;
  plate.kind = kind;
  plate.offset_m = finite_or(map, "offset_m", 0.0);
  const std::vector<Field> fields = sequence(map.required("surfaces"), 1, "surfaces");
  for (std::size_t i = 0; i < fields.size(); ++i) plate.surfaces.push_back(read_surface(fields[i], i));
  check_no_gaps(fields, plate.surfaces);
  return plate;
}

/// A Fourier-term count: 1 <= n <= the number of stations.
int read_terms(const Map& map, const std::string& key, int fallback, int stations) {
  const std::optional<Field> field = map.optional(key);
  if (!field) return fallback;
  const int terms = integer(*field, 1, kMaxSolverStations);
  if (terms > stations) field->fail("must be <= solver.stations (" + std::to_string(stations) + ")");
  return terms;
}

SolverSettings read_solver(const Field& field) {
  const Map map(field, {"stations", "fourier_terms", "regularised_terms", "section_law"});
  SolverSettings solver;
  if (const auto stations = map.optional("stations")) {
    solver.stations = integer(*stations, kMinSolverStations, kMaxSolverStations);
  }
  solver.fourier_terms = read_terms(map, "fourier_terms", solver.fourier_terms, solver.stations);
  solver.regularised_terms = read_terms(map, "regularised_terms", solver.regularised_terms, solver.stations);
  if (const auto law = map.optional("section_law")) {
    solver.section_law = choice<SectionLawKind>(
        *law, {{"flat_plate", SectionLawKind::kFlatPlate}, {"linear", SectionLawKind::kLinear}}, "section law");
  }
  return solver;
}

void check_units(const Field& field) {
  if (!field.node().IsScalar() || field.node().Scalar() != "SI") {
    field.fail("must be exactly SI (metres, kilograms, seconds, newtons; each key names its unit)");
  }
}

const Keys kTopLevelKeys = {"aircraft",  "units",            "air_density_kg_m3", "mass_properties",
                            "propeller", "horizontal_plate", "vertical_plate",    "solver"};

Planform read_planform(const Field& root) {
  const Map map(root, kTopLevelKeys);
  Planform planform;
  planform.name = name(map.required("aircraft"));
  check_units(map.required("units"));
  if (const auto density = map.optional("air_density_kg_m3")) planform.air_density_kg_m3 = positive(*density);
  if (const auto mass = map.optional("mass_properties")) planform.mass = read_mass_properties(*mass);
  if (const auto propeller = map.optional("propeller")) planform.propeller = read_propeller(*propeller);
  planform.horizontal = read_plate(map.required("horizontal_plate"), PlateKind::kHorizontal);
  if (const auto vertical = map.optional("vertical_plate")) planform.vertical = read_plate(*vertical, PlateKind::kVertical);
  if (const auto solver = map.optional("solver")) planform.solver = read_solver(*solver);
  return planform;
}

/// The one YAML document in `text`.
YAML::Node load_document(const std::string& text, const std::string& source_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& error) {
    throw InputError(source_name, line_of(error.mark), "", "YAML syntax error: " + error.msg,
                     line_text(text, error.mark.line));
  }
  if (documents.empty() || (documents.size() == 1 && documents.front().IsNull())) {
    throw InputError(source_name, 0, "", "file is empty: expected a YAML mapping starting with 'aircraft:'");
  }
  if (documents.size() > 1) {
    throw InputError(source_name, line_of(documents[1].Mark()), "",
                     "holds more than one YAML document ('---'); a planform file holds exactly one");
  }
  return documents.front();
}

}  // namespace

Planform parse_planform(const std::string& yaml_text, const std::string& source_name) {
  const Field root(load_document(yaml_text, source_name), "", source_name);
  if (!root.node().IsMap()) root.fail("the top level must be a mapping starting with 'aircraft:'");
  try {
    Planform planform = read_planform(root);
    planform.source_file = source_name;
    return planform;
  } catch (const YAML::Exception& error) {  // a safety net: the readers above do not use as<T>()
    throw InputError(source_name, line_of(error.mark), "", "cannot read YAML: " + error.msg);
  }
}

Planform load_planform(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(path, 0, "", "file not found");
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(path, 0, "", "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_planform(text.str(), path);
}

}  // namespace aerobat::geometry
