// Reading the project's whitespace-separated text files (TUM trajectories, frame indexes):
// every line that is neither empty nor a '#' comment, with "path:line" for error messages.
#pragma once

#include <cstddef>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sgraphs::sim {

// Calls parse(fields, where) for each data line; throws std::runtime_error if the file
// cannot be read. `where` is "path:line", for the caller's own parse errors.
template <class Parse>
void forEachDataLine(const std::string& path, Parse&& parse) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    parse(fields, path + ":" + std::to_string(number));
  }
}

}  // namespace sgraphs::sim
