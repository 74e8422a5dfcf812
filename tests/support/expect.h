#pragma once
// Assertions the tests share.
#include <gtest/gtest.h>

#include <string>

/// Expects `haystack` (a std::string: an error message, a file, a program's output) to contain
/// `needle`, printing the whole text when it does not.
#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "text: " << (haystack)
