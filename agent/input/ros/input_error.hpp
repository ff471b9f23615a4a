// What every ROS input (recordings, live topics, their decoders) throws on bad data: a message
// that names the file or topic and what is wrong. sgraphs-agent ends with exit 3 on it.
#pragma once

#include <stdexcept>

namespace sgraphs::input {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sgraphs::input
