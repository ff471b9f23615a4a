// The dataset reader (sim/dataset_io, sim/ground_truth): the three files of a recorded robot
// directory. Input: a mode byte (0 odometry.tum, 1 frames.txt, 2 a KITTI scan), then the file's
// bytes. The readers take paths, so the bytes go to a file of this process first. The text
// readers report bad input with std::runtime_error; readKittiScan returns false.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim/dataset_io.hpp"
#include "sim/ground_truth.hpp"

namespace {

const std::string& scratchPath() {
  // /dev/shm when there is one: the file is rewritten for every input.
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  static const std::string path = dir + "/sgraphs_fuzz_dataset." + std::to_string(getpid());
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::sim;
  if (size < 1) return 0;
  const std::uint8_t mode = data[0] % 3;
  const std::string& path = scratchPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    if (mode == 0) {
      (void)readTum(path);
    } else if (mode == 1) {
      (void)readFrameIndex(path);
    } else {
      Scan scan;
      if (readKittiScan(path, scan) && scan.intensity.size() != scan.points_sensor.size()) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
