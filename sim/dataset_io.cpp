#include "sim/dataset_io.hpp"

#include "sim/text_lines.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sgraphs::sim {

std::string scanFileName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu.bin", index);
  return name;
}

std::string scanTimesFileName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu.times", index);
  return name;
}

bool writeScanTimes(const std::vector<float>& time_s, const std::string& path, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  bool ok = f != nullptr;
  if (ok && !time_s.empty()) ok = std::fwrite(time_s.data(), sizeof(float), time_s.size(), f) == time_s.size();
  if (f) ok = (std::fclose(f) == 0) && ok;
  if (!ok && error) *error = "cannot write " + path;
  return ok;
}

bool readScanTimes(const std::string& path, std::vector<float>& time_s) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamsize bytes = in.tellg();
  if (bytes < 0 || bytes % 4 != 0) return false;
  time_s.assign(static_cast<std::size_t>(bytes) / sizeof(float), 0.0f);
  in.seekg(0);
  return static_cast<bool>(in.read(reinterpret_cast<char*>(time_s.data()), bytes));
}

bool writeKittiScan(const Scan& scan, const std::string& path, std::string* error) {
  std::vector<float> data;
  data.reserve(scan.points_sensor.size() * 4);
  for (std::size_t i = 0; i < scan.points_sensor.size(); ++i) {
    const auto& p = scan.points_sensor[i];
    data.insert(data.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                             i < scan.intensity.size() ? scan.intensity[i] : 0.0f});
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  bool ok = f != nullptr;
  if (ok && !data.empty()) ok = std::fwrite(data.data(), sizeof(float), data.size(), f) == data.size();
  if (f) ok = (std::fclose(f) == 0) && ok;
  if (!ok && error) *error = "cannot write " + path;
  return ok;
}

bool readKittiScan(const std::string& path, Scan& scan) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamsize bytes = in.tellg();
  if (bytes < 0 || bytes % 16 != 0) return false;
  std::vector<float> data(static_cast<std::size_t>(bytes) / sizeof(float));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(data.data()), bytes)) return false;
  scan.points_sensor.clear();
  scan.intensity.clear();
  scan.points_sensor.reserve(data.size() / 4);
  scan.intensity.reserve(data.size() / 4);
  for (std::size_t i = 0; i + 3 < data.size(); i += 4) {
    scan.points_sensor.emplace_back(data[i], data[i + 1], data[i + 2]);
    scan.intensity.push_back(data[i + 3]);
  }
  return true;
}

bool writeFrameIndex(const std::vector<FrameEntry>& frames, const std::string& path, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  std::fprintf(f, "# index stamp_s has_scan (scans/NNNNNN.bin named by index)\n");
  for (const auto& e : frames) std::fprintf(f, "%zu %.9f %d\n", e.index, e.stamp_s, e.has_scan ? 1 : 0);
  const bool ok = std::fclose(f) == 0;
  if (!ok && error) *error = "cannot write " + path;
  return ok;
}

std::vector<FrameEntry> readFrameIndex(const std::string& path) {
  std::vector<FrameEntry> frames;
  forEachDataLine(path, [&](std::istringstream& s, const std::string& where) {
    FrameEntry e;
    int has = 0;
    if (!(s >> e.index >> e.stamp_s >> has))
      throw std::runtime_error(where + ": expected 'index stamp_s has_scan'");
    e.has_scan = has != 0;
    frames.push_back(e);
  });
  return frames;
}

}  // namespace sgraphs::sim
