// Error types shared by every command. An InputError is the user's bad input
// (a file, a field, a value); commands turn it into exit code 2.
#pragma once

#include <stdexcept>

namespace ssao {

class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace ssao
