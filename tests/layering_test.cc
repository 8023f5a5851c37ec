// The library's boundaries (docs/architecture.md): every #include of an aerobat header, in src/, in
// include/aerobat/ and in the command-line program's apps/aerobat/, against the stage table that CMakeLists.txt links the stage targets by (written to
// the build tree as aerobat_stages.txt). A stage may include its own headers, math/'s (the leaf) and
// those of the earlier stages it is declared to read; error.h belongs to io. The table itself must list
// every source folder and name only stages above it: the data flows one way.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace aerobat {
namespace {

namespace fs = std::filesystem;

struct StageTable {
  std::vector<std::string> order;                    ///< stages in the table's order (the data flow)
  std::map<std::string, std::set<std::string>> reads;  ///< the earlier stages each one may include
};

StageTable read_stage_table() {
  std::ifstream in(AEROBAT_STAGE_TABLE_PATH);
  EXPECT_TRUE(in) << "cannot read " << AEROBAT_STAGE_TABLE_PATH;
  StageTable table;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(':');
    const std::string stage = line.substr(0, colon);
    std::istringstream rest(line.substr(colon + 1));
    std::set<std::string> reads;
    for (std::string read; rest >> read;) reads.insert(read);
    table.order.push_back(stage);
    table.reads[stage] = reads;
  }
  return table;
}

/// The stage a header path under include/aerobat/ belongs to ("aero/fit.h" -> aero; "error.h" -> io).
std::string stage_of_header(const std::string& path) {
  const std::size_t slash = path.find('/');
  return slash == std::string::npos ? "io" : path.substr(0, slash);
}

struct Include {
  std::string file, header;
  int line;
};

/// Every `#include "aerobat/..."` in the files under dir, with the stage of the file.
std::vector<std::pair<std::string, Include>> includes_under(const fs::path& root, const fs::path& dir) {
  static const std::regex include_line(R"re(^\s*#\s*include\s+"aerobat/([^"]+)")re");
  std::vector<std::pair<std::string, Include>> out;
  for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext != ".cc" && ext != ".h") continue;
    const fs::path relative = fs::relative(entry.path(), root / dir);
    // src/error.cc and include/aerobat/error.h are io's; apps/aerobat/main.cc is the executable.
    const std::string first = relative.begin()->string();
    const std::string stage = relative.has_parent_path() ? first : (first == "main.cc" ? "" : "io");
    std::ifstream in(entry.path());
    std::string text;
    int n = 0;
    for (std::smatch m; std::getline(in, text);) {
      ++n;
      if (std::regex_search(text, m, include_line)) out.push_back({stage, {(dir / relative).string(), m[1], n}});
    }
  }
  return out;
}

TEST(Layering, TheStageTableListsEverySourceFolderAndEachStageReadsOnlyStagesAboveIt) {
  const StageTable table = read_stage_table();
  ASSERT_FALSE(table.order.empty());
  std::set<std::string> above;
  for (const std::string& stage : table.order) {
    for (const std::string& read : table.reads.at(stage)) {
      EXPECT_TRUE(above.count(read)) << stage << " reads " << read << ", which is not an earlier stage of the table";
    }
    above.insert(stage);
  }
  for (const char* root : {"src", "apps/aerobat"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(AEROBAT_SOURCE_DIR) / root)) {
      if (entry.is_directory()) {
        EXPECT_TRUE(table.reads.count(entry.path().filename().string()))
            << root << "/" << entry.path().filename().string() << " is not a stage of CMakeLists.txt's table";
      }
    }
  }
}

TEST(Layering, NoFileIncludesAHeaderOfALaterOrUndeclaredStage) {
  const StageTable table = read_stage_table();
  const fs::path root(AEROBAT_SOURCE_DIR);
  std::vector<std::pair<std::string, Include>> all = includes_under(root, "src");
  for (auto& i : includes_under(root, "include/aerobat")) all.push_back(i);
  for (auto& i : includes_under(root, "apps/aerobat")) all.push_back(i);
  ASSERT_GT(all.size(), 100u) << "the scan found too few includes to be reading the tree";
  for (const auto& [stage, include] : all) {
    if (stage.empty()) continue;  // the executable
    const std::string target = stage_of_header(include.header);
    if (target == stage || target == "math") continue;
    ASSERT_TRUE(table.reads.count(stage)) << include.file << " is in no stage of the table";
    EXPECT_TRUE(table.reads.at(stage).count(target))
        << include.file << ":" << include.line << " (stage " << stage << ") includes aerobat/" << include.header
        << " of stage " << target << ", which " << stage << " does not read (CMakeLists.txt, aerobat_stage)";
  }
}

TEST(Layering, TheLibraryIncludesNoHeaderOfTheCommandLineProgram) {
  // apps/aerobat/ is not on the library's include path, so such an include fails to compile; this says
  // where, should a future include path let one through.
  static const std::regex program_include(R"re(^\s*#\s*include\s+"cli/)re");
  const fs::path root(AEROBAT_SOURCE_DIR);
  int files = 0;
  for (const char* dir : {"src", "include/aerobat"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      if (!entry.is_regular_file()) continue;
      ++files;
      std::ifstream in(entry.path());
      int n = 0;
      for (std::string text; std::getline(in, text);) {
        ++n;
        EXPECT_FALSE(std::regex_search(text, program_include)) << entry.path().string() << ":" << n << ": " << text;
      }
    }
  }
  EXPECT_GT(files, 100) << "the scan found too few files to be reading the tree";
}

TEST(Layering, TheMathLeafIncludesNothingOfTheLibrary) {
  const fs::path root(AEROBAT_SOURCE_DIR);
  for (const auto& [stage, include] : includes_under(root, "include/aerobat/math")) {
    (void)stage;
    EXPECT_EQ(stage_of_header(include.header), "math") << include.file << ":" << include.line << " includes aerobat/"
                                                       << include.header;
  }
}

}  // namespace
}  // namespace aerobat
