// The one error type of asset loading: a bad, truncated or hostile file. Its message names the
// problem (the loaders prefix the file name), and the command line turns it into one line and
// exit code 1.
#pragma once

#include <stdexcept>
#include <string>

namespace shadowfit {

class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shadowfit
