#include "aerobat/io/yaml_reader.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "aerobat/error.h"

namespace aerobat::io::yaml {
namespace {

/// The top level of `text`, read as the file "test.yaml".
Field root_of(const std::string& text) {
  return Field(load_document(text, "test.yaml", "format", "a test file"), "", "test.yaml");
}

/// The InputError that `read` throws (a default one, and a test failure, if it throws none).
InputError error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "", "");
}

TEST(YamlReader, UnknownKeySuggestsTheClosest) {
  const InputError error = error_of([] { Map(root_of("span_m: 1\nchrod_m: 2\n"), {"span_m", "chord_m", "x_le_m"}); });
  EXPECT_EQ(error.file(), "test.yaml");
  EXPECT_EQ(error.line(), 2);
  EXPECT_EQ(error.field(), "chrod_m");
  EXPECT_EQ(error.problem(), "unknown key; did you mean 'chord_m'? allowed: span_m, chord_m, x_le_m");
  EXPECT_EQ(error.value(), "chrod_m");
}

TEST(YamlReader, DuplicateKeyNamesTheFirstLine) {
  const InputError error = error_of([] { Map(root_of("a: 1\nb: 2\na: 3\n"), {"a", "b"}); });
  EXPECT_EQ(error.line(), 3);
  EXPECT_EQ(error.field(), "a");
  EXPECT_EQ(error.problem(), "duplicate key (first given on line 1)");
}

TEST(YamlReader, RejectsNaNAndInfinity) {
  for (const std::string spelling : {".nan", "-.inf", "nan", "+.Inf"}) {
    const InputError error = error_of([&] { finite(Map(root_of("x: " + spelling + "\n"), {"x"}).required("x")); });
    EXPECT_EQ(error.line(), 1) << spelling;
    EXPECT_EQ(error.field(), "x") << spelling;
    EXPECT_EQ(error.problem(), "must be a finite number (NaN and infinity are not allowed)") << spelling;
    EXPECT_EQ(error.value(), spelling);
  }
}

TEST(YamlReader, IntegerRejectsADecimalPoint) {
  const Map map(root_of("solver:\n  stations: 8.0\n"), {"solver"});
  const Map solver(map.required("solver"), {"stations"});
  const InputError error = error_of([&] { integer(solver.required("stations"), 1, 100); });
  EXPECT_STREQ(error.what(), "test.yaml:2: solver.stations: must be an integer (no decimal point or exponent) (got 8.0)");
  EXPECT_EQ(integer(Map(root_of("n: 8\n"), {"n"}).required("n"), 1, 100), 8);
}

TEST(YamlReader, MissingRequiredKeyNamesThePath) {
  const Map map(root_of("outer:\n  inner:\n    a: 1\n"), {"outer"});
  const Map outer(map.required("outer"), {"inner"});
  const Map inner(outer.required("inner"), {"a", "b"});
  const InputError error = error_of([&] { inner.required("b"); });
  EXPECT_EQ(error.line(), 3);
  EXPECT_EQ(error.field(), "outer.inner.b");
  EXPECT_EQ(error.problem(), "missing required key 'b'");
  EXPECT_EQ(error.value(), "");
  EXPECT_FALSE(inner.optional("b").has_value());
}

TEST(YamlReader, DocumentMessagesUseTheFileKind) {
  const InputError empty = error_of([] { load_document("# nothing\n", "c.yaml", "coefficients", "a coefficients file"); });
  EXPECT_STREQ(empty.what(), "c.yaml: file is empty: expected a YAML mapping starting with 'coefficients:'");
  const InputError two = error_of([] { load_document("a: 1\n---\nb: 2\n", "c.yaml", "coefficients", "a coefficients file"); });
  EXPECT_EQ(two.line(), 3);
  EXPECT_EQ(two.problem(), "holds more than one YAML document ('---'); a coefficients file holds exactly one");
}

TEST(YamlReader, ChoiceSuggestsTheClosestOption) {
  enum class Law { kFlat, kLinear };
  const Map map(root_of("law: linaer\n"), {"law"});
  const InputError error =
      error_of([&] { choice<Law>(map.required("law"), {{"flat", Law::kFlat}, {"linear", Law::kLinear}}, "law"); });
  EXPECT_EQ(error.problem(), "unknown law; did you mean 'linear'? allowed: flat, linear");
  EXPECT_EQ(error.value(), "linaer");
}

TEST(YamlReader, ReadTextFileNamesAMissingFile) {
  const InputError error = error_of([] { read_text_file("/nonexistent/aerobat/file.yaml"); });
  EXPECT_STREQ(error.what(), "/nonexistent/aerobat/file.yaml: file not found");
}

}  // namespace
}  // namespace aerobat::io::yaml
