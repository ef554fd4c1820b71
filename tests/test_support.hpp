// Helpers the test suites share: one headless GL context per test process, sRGB decoding, and
// running the shadowfit executable.
#pragma once

#include <shadowfit/gl_context.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit::test {

// Created on first use, kept for the life of the process.
HeadlessContext& glContext();

double srgbToLinear(std::uint8_t value);

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Runs the shadowfit executable built alongside the tests with `arguments` (shell-quoted here).
CommandResult runShadowfit(const std::vector<std::string>& arguments);

// A fresh empty folder under the system temp folder.
std::string makeTempFolder(const std::string& stem);

std::vector<char> readFileBytes(const std::string& path);

}  // namespace shadowfit::test
