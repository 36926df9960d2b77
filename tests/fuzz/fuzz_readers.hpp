#pragma once
// Shared by the fuzz targets: feed bytes to a reader; bad input must end in InputError (or
// std::invalid_argument from a model's validation), never a crash or another exception.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "dqsd/io/input_error.hpp"

namespace dqsd::fuzz {

inline std::string write_input(const uint8_t* data, size_t size, const char* suffix) {
  const std::string path = "/tmp/dqsd_fuzz_" + std::to_string(getpid()) + suffix;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

template <class F>
void expect_only_input_errors(F&& f) {
  try {
    f();
  } catch (const dqsd::io::InputError&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace dqsd::fuzz
