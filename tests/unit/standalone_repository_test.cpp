// Requirement: the repository stands on its own. No file of the source tree may refer to the
// team's design and data folder beside the repository (a user's clone does not have it), and the
// reference data the product and the tests read is in data/ with its sources and licences.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using talus::testing::TemporaryFolder;

// The patterns are assembled so that this file does not match itself.
const std::string parent_folder_reference = std::string("..") + "/" + "shared";
const std::string design_folder_reference = std::string("shared") + "/" + "design";
const std::string data_folder_reference = std::string("shared") + "/" + "data";

/// Whether `text` names `pattern` as a folder: an occurrence not followed by a letter, digit or
/// underscore (so a header named shared_ptr.hpp one folder up is not the folder).
bool names_folder(const std::string& text, const std::string& pattern) {
  for (size_t at = text.find(pattern); at != std::string::npos; at = text.find(pattern, at + 1)) {
    const size_t next = at + pattern.size();
    if (next == text.size() || !(std::isalnum(static_cast<unsigned char>(text[next])) || text[next] == '_'))
      return true;
  }
  return false;
}

/// The files of the repository under `root`: what git tracks when `root` is a checkout (so that
/// untracked local files do not count), else every file below it but build folders (any folder
/// holding a CMakeCache.txt), .git and results/, as in a copy made by `git archive`.
std::vector<std::filesystem::path> repository_files(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::exists(root / ".git")) {
    const std::string command = "git -C '" + root.string() + "' ls-files -z 2>/dev/null";
    if (FILE* pipe = popen(command.c_str(), "r")) {
      std::string name;
      for (int c = std::fgetc(pipe); c != EOF; c = std::fgetc(pipe)) {
        if (c != '\0') {
          name += static_cast<char>(c);
          continue;
        }
        files.push_back(root / name);
        name.clear();
      }
      if (pclose(pipe) == 0 && !files.empty()) return files;
      files.clear();
    }
  }
  auto entry = std::filesystem::recursive_directory_iterator(root);
  for (; entry != std::filesystem::recursive_directory_iterator(); ++entry) {
    const std::filesystem::path& path = entry->path();
    if (entry->is_directory()) {
      const std::string name = path.filename().string();
      if (name == ".git" || name == "results" || std::filesystem::exists(path / "CMakeCache.txt"))
        entry.disable_recursion_pending();
      continue;
    }
    if (entry->is_regular_file() && !entry->is_symlink()) files.push_back(path);
  }
  return files;
}

/// "path:line: text" for every line of the repository under `root` that names the folder beside
/// the repository. Binary files (a NUL byte in them) are skipped.
std::vector<std::string> references_outside(const std::filesystem::path& root) {
  std::vector<std::string> found;
  for (const std::filesystem::path& path : repository_files(root)) {
    if (!std::filesystem::is_regular_file(path) || std::filesystem::is_symlink(path)) continue;
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find('\0') != std::string::npos) continue;
    size_t line_start = 0;
    for (int line = 1; line_start < text.size(); ++line) {
      size_t line_end = text.find('\n', line_start);
      if (line_end == std::string::npos) line_end = text.size();
      const std::string content = text.substr(line_start, line_end - line_start);
      for (const std::string* pattern :
           {&parent_folder_reference, &design_folder_reference, &data_folder_reference})
        if (names_folder(content, *pattern)) {
          found.push_back(std::filesystem::relative(path, root).string() + ":" + std::to_string(line) + ": " +
                          content);
          break;
        }
      line_start = line_end + 1;
    }
  }
  return found;
}

TEST(StandaloneRepository, TheSearchFindsAReferenceToTheFolderBesideTheRepository) {
  // The scan must see what it is meant to refuse, or the next test would pass vacuously.
  TemporaryFolder folder("standalone_scan");
  std::filesystem::create_directories(folder / "docs");
  std::ofstream(folder / "docs" / "notes.md") << "first line\nsee " << parent_folder_reference << "/x.md\n";
  std::ofstream(folder / "code.cpp") << "// rules in " << design_folder_reference << "/KEYWORDS.md\n";
  std::filesystem::create_directories(folder / "build-any");
  std::ofstream(folder / "build-any" / "CMakeCache.txt") << parent_folder_reference << "\n";
  // A name that only begins like the folder is not a reference to it.
  std::ofstream(folder / "pointer.cpp") << "#include \"" << parent_folder_reference << "_ptr.hpp\"\n";
  const auto found = references_outside(folder.path());
  ASSERT_EQ(found.size(), 2u);
  EXPECT_TRUE(std::find(found.begin(), found.end(),
                        "docs/notes.md:2: see " + parent_folder_reference + "/x.md") != found.end());
}

TEST(StandaloneRepository, NoFileRefersToTheFolderBesideTheRepository) {
  const auto found = references_outside(TALUS_SOURCE_DIRECTORY);
  std::string listing;
  for (const std::string& line : found) listing += "\n  " + line;
  EXPECT_TRUE(found.empty()) << found.size()
                             << " lines refer to a folder beside the repository, which a clone "
                             << "does not have; use data/ and docs/ instead:" << listing;
}

TEST(StandaloneRepository, TheReferenceDataIsInTheRepositoryWithItsSourcesAndLicences) {
  const std::filesystem::path data = std::filesystem::path(TALUS_SOURCE_DIRECTORY) / "data";
  ASSERT_TRUE(std::filesystem::is_regular_file(data / "README.md"));
  std::ifstream readme_file(data / "README.md");
  const std::string readme((std::istreambuf_iterator<char>(readme_file)), std::istreambuf_iterator<char>());
  int data_files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(data)) {
    if (entry.path().extension() != ".csv") continue;
    ++data_files;
    // Each data file names its source in its first line, and its folder is in the README.
    std::ifstream in(entry.path());
    std::string first_line;
    std::getline(in, first_line);
    EXPECT_EQ(first_line.rfind("# SOURCE:", 0), 0u) << entry.path() << " does not begin with its source";
    const std::string folder = entry.path().parent_path().filename().string();
    EXPECT_NE(readme.find("`" + folder + "/`"), std::string::npos) << folder << "/ is not in data/README.md";
  }
  EXPECT_GT(data_files, 0);
  // Files under a licence of their origin carry a note beside them and the licence's text.
  for (const char* folder : {"bone", "corridors", "tissue"})
    EXPECT_TRUE(std::filesystem::is_regular_file(data / folder / "LICENCE.md")) << folder;
  for (const char* text : {"Apache-2.0.txt", "LGPL-3.0.txt", "GPL-3.0.txt"})
    EXPECT_TRUE(std::filesystem::is_regular_file(data / "licences" / text)) << text;
}

}  // namespace
