// A file of this fuzzing process that holds the current input, for readers that take a path.
// In /dev/shm when there is one: it is rewritten for every input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace sgraphs::fuzz {

class ScratchFile {
 public:
  // name: the target's name; extension (e.g. ".mcap") for readers that look at it.
  ScratchFile(const std::string& name, const std::string& extension)
      : path_((access("/dev/shm", W_OK) == 0 ? "/dev/shm/" : "/tmp/") + name + "." +
              std::to_string(getpid()) + extension) {}
  ~ScratchFile() { std::remove(path_.c_str()); }

  // Replaces the file's content with the bytes; false if it cannot be written.
  bool write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (f == nullptr) return false;
    const bool written = std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && written;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace sgraphs::fuzz
