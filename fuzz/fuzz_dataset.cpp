// The dataset reader (sim/dataset_io, sim/ground_truth): the three files of a recorded robot
// directory. Input: a mode byte (0 odometry.tum, 1 frames.txt, 2 a KITTI scan), then the file's
// bytes. The readers take paths, so the bytes go to a file of this process first. The text
// readers report bad input with std::runtime_error; readKittiScan returns false.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz/scratch_file.hpp"
#include "sim/dataset_io.hpp"
#include "sim/ground_truth.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::sim;
  if (size < 1) return 0;
  const std::uint8_t mode = data[0] % 3;
  static const sgraphs::fuzz::ScratchFile scratch("sgraphs_fuzz_dataset", "");
  if (!scratch.write(data + 1, size - 1)) return 0;
  const std::string& path = scratch.path();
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
