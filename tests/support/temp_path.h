// Scratch paths for tests that write files: one per process, test and name,
// so that parallel ctest runs and other checkouts' runs never share a file.
//
// Header-only, GoogleTest.
#pragma once

#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace reach::testing {

// GoogleTest's temporary directory + "reach_<pid>_<suite>_<test>_<name>";
// outside a test, "reach_<pid>_<name>". Nothing is created.
inline std::string TempPath(const std::string& name) {
  std::string path = ::testing::TempDir() + "reach_" + std::to_string(::getpid()) + "_";
  if (const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    std::string test = std::string(info->test_suite_name()) + "_" + info->name() + "_";
    for (char& c : test) {
      if (c == '/') c = '_';  // parameterized tests: "Prefix/Suite", "Name/0"
    }
    path += test;
  }
  return path + name;
}

}  // namespace reach::testing
