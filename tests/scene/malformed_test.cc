// The malformed-scene corpus: each file in tests/scene/malformed/ starts with
//   <!-- expect: [file:]LINE: MESSAGE -->
// and loading it must fail with a LoadError at that line (of that file,
// relative to the corpus; the scene itself by default) whose message
// contains MESSAGE; " | " in MESSAGE separates words that must all be in
// it, in any order. Every file gives an error of its own. The comment is
// read as the loader reads the file: UTF-16 files (ASCII content) and CR,
// LF or CRLF line ends.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// The file's first line, its bytes taken as ASCII in UTF-8 or UTF-16.
std::string FirstLine(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 2 && (bytes[0] == '\0' || bytes[1] == '\0' || bytes.rfind("\xFF\xFE", 0) == 0 ||
                            bytes.rfind("\xFE\xFF", 0) == 0)) {
    std::string ascii;
    for (char c : bytes)
      if (c != '\0' && static_cast<unsigned char>(c) < 0x80) ascii += c;
    bytes = ascii;
  }
  if (bytes.rfind("\xEF\xBB\xBF", 0) == 0) bytes = bytes.substr(3);
  return bytes.substr(0, bytes.find_first_of("\r\n"));
}

std::vector<std::string> Words(const std::string& message) {
  std::vector<std::string> words;
  size_t from = 0;
  for (size_t at; (at = message.find(" | ", from)) != std::string::npos; from = at + 3)
    words.push_back(message.substr(from, at - from));
  words.push_back(message.substr(from));
  return words;
}

Expectation ReadExpectation(const std::string& path) {
  const std::string first = FirstLine(path);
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

TEST(MalformedScenes, CorpusHasAtLeast150Files) { EXPECT_GE(CorpusFiles().size(), 150u); }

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
      for (const std::string& word : Words(expected.message))
        EXPECT_NE(e.message().find(word), std::string::npos)
            << "expected: " << word << "\n     got: " << e.what();
      // what() is "file:line: message" ("file: message" for line 0).
      EXPECT_EQ(std::string(e.what()),
                e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " + e.message());
      EXPECT_TRUE(messages.insert(e.message()).second) << "the same error as another file: " << e.what();
    }
  }
}

}  // namespace
}  // namespace reach
