// The malformed-scene corpus: each file in tests/scene/malformed/ starts with
//   <!-- expect: [file:]LINE: MESSAGE -->
// and loading it must fail with a LoadError at that line (of that file,
// relative to the corpus; the scene itself by default) whose message
// contains MESSAGE. Every file gives an error of its own.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"

namespace reach {
namespace {

const std::string kCorpus = REACH_SOURCE_DIR "/tests/scene/malformed";

struct Expectation {
  std::string file;  // absolute
  int line = 0;
  std::string message;
};

Expectation ReadExpectation(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string open = "<!-- expect: ", close = " -->";
  EXPECT_EQ(first.rfind(open, 0), 0u) << path << ": no expectation comment";
  std::string spec = first.substr(open.size(), first.size() - open.size() - close.size());
  // Dashes are doubled in XML comments as "- -".
  for (size_t at; (at = spec.find("- -")) != std::string::npos;) spec.replace(at, 3, "--");
  Expectation e;
  e.file = path;
  size_t colon = spec.find(": ");
  std::string where = spec.substr(0, colon);
  const size_t file_colon = where.rfind(':');
  if (file_colon != std::string::npos) {
    e.file = kCorpus + "/" + where.substr(0, file_colon);
    where = where.substr(file_colon + 1);
  }
  e.line = std::stoi(where);
  e.message = spec.substr(colon + 2);
  return e;
}

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus))
    if (entry.path().extension() == ".xml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MalformedScenes, CorpusHasAtLeastThirtyFiles) { EXPECT_GE(CorpusFiles().size(), 30u); }

TEST(MalformedScenes, EachFailsWithItsMessageAtItsLine) {
  std::set<std::string> messages;
  for (const std::string& file : CorpusFiles()) {
    SCOPED_TRACE(file);
    const Expectation expected = ReadExpectation(file);
    try {
      LoadScene(file);
      ADD_FAILURE() << "loaded without an error";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.file(), expected.file) << e.what();
      EXPECT_EQ(e.line(), expected.line) << e.what();
      EXPECT_NE(e.message().find(expected.message), std::string::npos)
          << "expected: " << expected.message << "\n     got: " << e.what();
      // what() is "file:line: message".
      EXPECT_EQ(std::string(e.what()), e.file() + ":" + std::to_string(e.line()) + ": " + e.message());
      EXPECT_TRUE(messages.insert(e.message()).second) << "the same error as another file: " << e.what();
    }
  }
}

}  // namespace
}  // namespace reach
