// The repository stands alone: a user's clone holds every document the code and the README
// cite, and nothing in it points outside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const fs::path kSource = SENTINEL_SOURCE_DIR;

bool is_project_text(const fs::path& p) {
  static const std::vector<std::string> extensions{".cpp", ".hpp",  ".h",    ".md",   ".txt",
                                                   ".py",  ".yaml", ".json", ".cmake"};
  const std::string name = p.filename().string();
  return std::find(extensions.begin(), extensions.end(), p.extension().string()) !=
             extensions.end() ||
         name == "CMakeLists.txt" || p.parent_path().filename() == "scripts";
}

/// Every text file of the project (build trees and git's own files aside).
std::vector<fs::path> project_files() {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(kSource);
       it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.rfind("build", 0) == 0 || name == ".git")) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && is_project_text(it->path())) files.push_back(it->path());
  }
  return files;
}

TEST(Repository, NothingPointsOutsideIt) {
  // Spelled in pieces, so that this file does not match itself.
  const std::string shared = std::string("..") + "/shared";
  const std::string spec = std::string("SPEC") + ".md";
  const std::string spec_section = std::string("SPEC") + " §";
  const std::vector<fs::path> files = project_files();
  ASSERT_GT(files.size(), 50u) << "the walk found too few files in " << kSource;
  for (const fs::path& f : files) {
    const std::string text = read_text(f);
    EXPECT_EQ(text.find(shared), std::string::npos) << f << " points to " << shared;
    EXPECT_EQ(text.find(spec), std::string::npos) << f << " cites " << spec;
    EXPECT_EQ(text.find(spec_section), std::string::npos) << f << " cites the SPEC, not docs/";
  }
}

TEST(Repository, EveryCitedDocumentExists) {
  // "docs/model.md §2", "(docs/json.md)", README links: each names a file of the repository.
  const std::regex cited(R"(docs/[A-Za-z0-9_.-]+\.(md|json|png))");
  std::size_t citations = 0;
  for (const fs::path& f : project_files()) {
    const std::string text = read_text(f);
    for (std::sregex_iterator m(text.begin(), text.end(), cited), end; m != end; ++m) {
      ++citations;
      EXPECT_TRUE(fs::exists(kSource / m->str())) << f << " cites " << m->str();
    }
  }
  EXPECT_GT(citations, 50u);
}

TEST(Repository, EveryCitedFileOfTheTreeExists) {
  // "bench/scenarios/e03_k1.5_r0.0_thesis.yaml", "scripts/benchmark-suite",
  // "src/planner/tree_planner.cpp": a path into the project's own folders names a file or
  // folder that is there (the folders were renamed once; a stale name misleads a reader and
  // breaks a script's default).
  const std::regex cited(
      R"((?:^|[\s(`'"\[])((?:bench|scripts|src|tests|fuzz|python|examples)/[A-Za-z0-9_.+-]+(?:/[A-Za-z0-9_.+-]+)*))");
  std::size_t citations = 0;
  for (const fs::path& f : project_files()) {
    const std::string text = read_text(f);
    for (std::sregex_iterator m(text.begin(), text.end(), cited), end; m != end; ++m) {
      std::string path = (*m)[1].str();
      while (!path.empty() && (path.back() == '.' || path.back() == '/')) path.pop_back();
      // Placeholders of the docs ("examples/NAME.py", "fuzz/corpus/TARGET", "src/my_method").
      if (std::regex_search(path, std::regex("[A-Z]{4,}|/my_"))) continue;
      ++citations;
      // A scenario may be named without its extension ("bench/scenarios/e02_k1.0_r0.2_thesis").
      EXPECT_TRUE(fs::exists(kSource / path) || fs::exists(kSource / (path + ".yaml")))
          << f << " cites " << path;
    }
  }
  EXPECT_GT(citations, 50u);
}

}  // namespace
