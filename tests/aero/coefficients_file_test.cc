// The coefficients reader's error paths (docs/coefficients-format.md, "Reading the file"): each bad entry
// is refused with an InputError that names the file, the line, the field and the value as written.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "test_support.h"

namespace aerobat::aero {
namespace {

// A small valid file written by hand, one entry per line so that every line number below is known.
// Plausibility (docs/coefficients-format.md): the strips' area is 2 x 0.2 x 0.2 = 0.08 m^2, so each
// simple-model constant may be up to (1.225/2) 0.08 100 = 4.9 kg/m.
const char* const kValid =
    "format: aerobat-coefficients/1\n"                                                      // line 1
    "planform: {aircraft: Test wing, file: w.yaml, fingerprint: 0123456789abcdef}\n"        // 2
    "air_density_kg_m3: 1.225\n"                                                            // 3
    "simple_model: {k_h_kg_m: 0.05, k_hp_kg_m: 0.02, k_v_kg_m: 0, k_vp_kg_m: 0}\n"          // 4
    "plates:\n"                                                                             // 5
    "  horizontal:\n"                                                                       // 6
    "    strips:\n"                                                                         // 7
    "      - {surface: wing, span_m: -0.1, width_m: 0.2, chord_m: 0.2, x_quarter_chord_m: -0.05, offset_m: 0, "
    "k_F: 5, wake_fraction: 0}\n"                                                           // 8
    "      - {surface: wing, span_m: 0.1, width_m: 0.2, chord_m: 0.2, x_quarter_chord_m: -0.05, offset_m: 0, "
    "k_F: 5, wake_fraction: 0.5}\n";                                                        // 9

/// kValid with the first occurrence of `from` (after `after`) replaced by `to`.
std::string with(const std::string& from, const std::string& to, const std::string& after = "") {
  std::string text = kValid;
  const std::size_t at = text.find(from, after.empty() ? 0 : text.find(after));
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// What a refusal must say.
struct Refusal {
  int line;
  std::string field;  ///< the field's dotted path, or its tail
  std::string problem;
  std::string value;  ///< as written in the file; "" for a missing key
};

void expect_refused(const std::string& text, const Refusal& expected) {
  try {
    parse_coefficients(text, "c.yaml");
    ADD_FAILURE() << "accepted; expected a refusal of " << expected.field;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), "c.yaml") << what;
    EXPECT_EQ(e.line(), expected.line) << what;
    EXPECT_NE(e.field().find(expected.field), std::string::npos) << what;
    EXPECT_NE(e.problem().find(expected.problem), std::string::npos) << what;
    EXPECT_EQ(e.value(), expected.value) << what;
    // The one-line message carries all of it: "c.yaml:<line>: <field>: <problem> (got <value>)".
    EXPECT_EQ(what.rfind("c.yaml:" + std::to_string(expected.line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(expected.field), std::string::npos) << what;
    if (!expected.value.empty()) {
      EXPECT_NE(what.find("(got " + expected.value + ")"), std::string::npos) << what;
    }
  }
}

TEST(CoefficientsReader, ReadsTheHandWrittenFileAsWritten) {
  const aero::AerodynamicConstants c = parse_coefficients(kValid, "c.yaml");
  EXPECT_EQ(c.aircraft, "Test wing");
  EXPECT_EQ(c.planform_fingerprint, 0x0123456789abcdefULL);
  EXPECT_EQ(c.air_density_kg_m3, 1.225);
  EXPECT_EQ(c.simple.k_h_kg_m, 0.05);
  EXPECT_EQ(c.simple.k_hp_kg_m, 0.02);
  ASSERT_EQ(c.strips.size(), 2u);
  EXPECT_EQ(c.strips[1].span_m, 0.1);
  EXPECT_EQ(c.strips[1].wake_fraction, 0.5);
  EXPECT_EQ(c.strips[1].k_F, 5.0);
  EXPECT_EQ(c.strips[1].k_cl, 2.5) << "k_F = 2 k (docs/lifting-line.md, section 8)";
}

TEST(CoefficientsReader, RefusesAnotherFormatVersionNamingTheVersionItReads) {
  expect_refused(with("aerobat-coefficients/1", "aerobat-coefficients/2"),
                 {1, "format", "expected aerobat-coefficients/1", "aerobat-coefficients/2"});
  expect_refused(with("aerobat-coefficients/1", "aerobat-coefficient/1"),
                 {1, "format", "unsupported format", "aerobat-coefficient/1"});
}

TEST(CoefficientsReader, RefusesAFingerprintThatIsNotSixteenHexDigits) {
  for (const char* bad : {"0123456789abcde", "0123456789abcdeg", "0123456789abcdef0", "0x0123456789abcd", "-123456789abcdef",
                          "+123456789abcdef"}) {
    expect_refused(with("0123456789abcdef", bad), {2, "planform.fingerprint", "16 hexadecimal digits", bad});
  }
}

TEST(CoefficientsReader, RefusesCoefficientsOfAnotherPlanformNamingBothAircraftAndTheFix) {
  const geometry::Planform wing = aerobat::testing::shipped_planform("rectangular_ar6");
  char own[17];
  std::snprintf(own, sizeof own, "%016llx", static_cast<unsigned long long>(wing.fingerprint()));
  ASSERT_NE(std::string(own), "0123456789abcdef");
  EXPECT_NO_THROW(check_coefficients_match(parse_coefficients(with("0123456789abcdef", own), "c.yaml"), wing, "c.yaml"));
  try {
    check_coefficients_match(parse_coefficients(kValid, "c.yaml"), wing, "c.yaml");
    FAIL() << "a foreign fingerprint was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), "c.yaml");
    EXPECT_EQ(e.field(), "planform.fingerprint");
    EXPECT_EQ(e.value(), "0123456789abcdef");
    EXPECT_NE(what.find("'Test wing'"), std::string::npos) << what;
    EXPECT_NE(what.find("'" + wing.name + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(own), std::string::npos) << what;
    EXPECT_NE(what.find("rerun 'aerobat fit'"), std::string::npos) << what;
  }
}

TEST(CoefficientsReader, RefusesAMissingKeyNamingItAndTheLineOfItsMapping) {
  expect_refused(with(", k_vp_kg_m: 0", ""), {4, "simple_model.k_vp_kg_m", "missing required key 'k_vp_kg_m'", ""});
  expect_refused(with(", fingerprint: 0123456789abcdef", ""),
                 {2, "planform.fingerprint", "missing required key 'fingerprint'", ""});
  expect_refused(with(", wake_fraction: 0.5", ""), {9, "wake_fraction", "missing required key 'wake_fraction'", ""});
  expect_refused(with("air_density_kg_m3: 1.225\n", ""), {1, "air_density_kg_m3", "missing required key", ""});
}

TEST(CoefficientsReader, RefusesNonPositiveWidthsAndChordsWithTheirValue) {
  for (const char* bad : {"0", "-0.2", "-0"}) {
    expect_refused(with("width_m: 0.2", std::string("width_m: ") + bad, "span_m: 0.1"),
                   {9, "strips[1].width_m", "must be > 0", bad});
    expect_refused(with("chord_m: 0.2", std::string("chord_m: ") + bad), {8, "strips[0].chord_m", "must be > 0", bad});
  }
}

TEST(CoefficientsReader, RefusesNegativeForceConstantsWithTheirValue) {
  expect_refused(with("k_F: 5", "k_F: -1"), {8, "strips[0].k_F", "must be >= 0", "-1"});
  expect_refused(with("k_F: 5", "k_F: -1e-9", "span_m: 0.1"), {9, "strips[1].k_F", "must be >= 0", "-1e-9"});
  expect_refused(with("k_hp_kg_m: 0.02", "k_hp_kg_m: -0.02"), {4, "simple_model.k_hp_kg_m", "must be >= 0", "-0.02"});
}

TEST(CoefficientsReader, RefusesANotANumberOrInfiniteWakeFraction) {
  for (const char* bad : {".nan", "nan", "NaN", ".inf", "-.inf"}) {
    expect_refused(with("wake_fraction: 0.5", std::string("wake_fraction: ") + bad),
                   {9, "strips[1].wake_fraction", "must be a finite number", bad});
  }
  expect_refused(with("wake_fraction: 0.5", "wake_fraction: 1.0000001"), {9, "strips[1].wake_fraction", "in [0, 1]", "1.0000001"});
  expect_refused(with("wake_fraction: 0.5", "wake_fraction: -0.1"), {9, "strips[1].wake_fraction", "must be >= 0", "-0.1"});
}

// The writer is the reader's exact inverse (aero/coefficients_file.h).

/// The Nexus's file as `aerobat fit` writes it (its defaults: newton, 0:90:1 deg).
std::string nexus_file_text() {
  FitProvenance provenance;
  provenance.solver = "newton";
  provenance.status = "converged";
  provenance.stations = testing::nexus().solver.stations;
  provenance.section_law = geometry::to_string(testing::nexus().solver.section_law);
  provenance.lifting_line = geometry::to_string(testing::nexus().solver.lifting_line);
  provenance.alpha_stop_deg = 90;
  provenance.alpha_step_deg = 1;
  static const std::vector<PlateCoefficients> plates = fit_planform(testing::nexus());
  return write_coefficients(fitted_coefficients(testing::nexus(), plates, provenance));
}

TEST(CoefficientsFile, WritingWhatWasReadGivesTheFileBackByteForByte) {
  const std::string text = nexus_file_text();
  EXPECT_EQ(write_coefficients(parse_coefficients_file(text, "nexus.yaml")), text);
}

TEST(CoefficientsFile, ReadingWhatWasWrittenGivesTheSameContents) {
  // Numbers of at most kCoefficientsDigits digits survive exactly: those of a file read back.
  const CoefficientsFile c = parse_coefficients_file(nexus_file_text(), "nexus.yaml");
  ASSERT_EQ(c.plates.size(), 2u);
  EXPECT_GT(c.plates[0].strips.size(), 10u);
  EXPECT_GT(c.plates[1].fit.angles, 0);
  EXPECT_EQ(c.provenance.alpha_stop_deg, 90.0);
  EXPECT_TRUE(parse_coefficients_file(write_coefficients(c), "again.yaml") == c);
  // And each field is compared: a change anywhere is seen.
  CoefficientsFile changed = c;
  double& wake = changed.plates[1].strips.back().wake_fraction;
  wake = wake > 0.5 ? wake - 1e-3 : wake + 1e-3;
  EXPECT_FALSE(parse_coefficients_file(write_coefficients(changed), "changed.yaml") == c);
  changed = c;
  changed.plates[0].fit.k_standard_error *= 2;
  EXPECT_FALSE(parse_coefficients_file(write_coefficients(changed), "changed.yaml") == c);
  changed = c;
  changed.provenance.status = "3 angles did not converge";
  EXPECT_FALSE(parse_coefficients_file(write_coefficients(changed), "changed.yaml") == c);
}

TEST(CoefficientsFile, EmptyProvenanceFieldsRoundTripToo) {
  // A caller that leaves the provenance unset (tests, tools) still gets a file that reads back as written.
  CoefficientsFile c = parse_coefficients_file(kValid, "c.yaml");
  c.provenance = FitProvenance{};
  const std::string text = write_coefficients(c);
  EXPECT_TRUE(parse_coefficients_file(text, "empty.yaml") == c);
  EXPECT_EQ(write_coefficients(parse_coefficients_file(text, "empty.yaml")), text);
}

TEST(CoefficientsFile, TheModelsConstantsAreTheFilesSimpleModelAndStrips) {
  const CoefficientsFile c = parse_coefficients_file(nexus_file_text(), "nexus.yaml");
  const AerodynamicConstants k = parse_coefficients(nexus_file_text(), "nexus.yaml");
  EXPECT_EQ(k.aircraft, testing::nexus().name);
  EXPECT_EQ(k.planform_fingerprint, testing::nexus().fingerprint());
  EXPECT_EQ(k.simple.k_hp_kg_m, c.simple.k_hp_kg_m);
  EXPECT_EQ(k.simple.k_h_kg_m, c.plates[0].K_out_wake_kg_m) << "a fit's simple model is the plates' wake split";
  ASSERT_EQ(k.strips.size(), c.plates[0].strips.size() + c.plates[1].strips.size());
  EXPECT_EQ(k.strips.back().k_cl, 0.5 * k.strips.back().k_F);
  EXPECT_EQ(k.strips.back().plate, geometry::PlateKind::kVertical);
}

TEST(CoefficientsFile, AHandWrittenFileWithoutStatisticsReadsThemAsZero) {
  const CoefficientsFile c = parse_coefficients_file(kValid, "c.yaml");
  ASSERT_EQ(c.plates.size(), 1u);
  EXPECT_EQ(c.plates[0].fit.angles, 0);
  EXPECT_EQ(c.plates[0].K_total_kg_m, 0.0);
  EXPECT_EQ(c.planform_file, "w.yaml");
  EXPECT_EQ(c.provenance.solver, "");
}

TEST(CoefficientsFile, ASimpleModelAloneIsWrittenWithoutPlatesAndReadsBackExactly) {
  const SimpleModelConstants k{0.0123456789012, 0.0456, 0.00789, 0.0012};
  const CoefficientsFile c =
      simple_model_coefficients(testing::nexus(), k, "identified from log.csv (output error, huber loss)", "converged");
  EXPECT_TRUE(c.simple_model_only());
  const std::string text = write_coefficients(c);
  for (const char* absent : {"plates", "strips", "stations", "section_law", "lifting_line", "alpha_deg"}) {
    EXPECT_EQ(text.find(absent), std::string::npos) << absent << " in\n" << text;
  }
  const CoefficientsFile back = parse_coefficients_file(text, "id.yaml");
  EXPECT_TRUE(back == c);
  EXPECT_EQ(write_coefficients(back), text);
  const AerodynamicConstants constants = back.constants();
  EXPECT_TRUE(constants.strips.empty());
  EXPECT_EQ(constants.simple.k_h_kg_m, k.k_h_kg_m);
  EXPECT_NO_THROW(check_coefficients_match(constants, testing::nexus(), "id.yaml"));
}

TEST(CoefficientsFile, ASimpleModelAlonesConstantsAreBoundedOnThePlanformsAreaWhenTheyMeetIt) {
  // The Nexus's plates: 0.313 m^2 in all (0.227 + 0.0857, the S that `aerobat fit planforms/nexus.yaml`
  // prints), so (rho/2) S 100 is about 19 kg/m.
  double area_m2 = 0.0;
  for (const geometry::Plate* plate : testing::nexus().plates()) area_m2 += plate->area_m2();
  const double bound = 0.5 * testing::nexus().air_density_kg_m3 * area_m2 * 100.0;
  SimpleModelConstants k{0.01, 0.01, 0.01, 0.01};
  k.k_vp_kg_m = 1.01 * bound;
  const AerodynamicConstants c =
      parse_coefficients_file(write_coefficients(simple_model_coefficients(testing::nexus(), k, "by hand", "")), "id.yaml")
          .constants();
  try {
    check_coefficients_match(c, testing::nexus(), "id.yaml");
    FAIL() << "a constant above the plausibility bound was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "id.yaml");
    EXPECT_EQ(e.field(), "simple_model.k_vp_kg_m");
  }
  k.k_vp_kg_m = 0.99 * bound;
  EXPECT_NO_THROW(check_coefficients_match(
      parse_coefficients_file(write_coefficients(simple_model_coefficients(testing::nexus(), k, "by hand", "")), "id.yaml")
          .constants(),
      testing::nexus(), "id.yaml"));
}

}  // namespace
}  // namespace aerobat::aero
