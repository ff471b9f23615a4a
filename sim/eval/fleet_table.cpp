#include "sim/eval/fleet_table.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace sgraphs::eval {
namespace {

using Json = nlohmann::json;

std::string format(const char* spec, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), spec, v);
  return b;
}

// "-" for a figure the report does not hold (null or absent).
std::string figure(const Json& agent, const char* key, const char* spec) {
  if (!agent.contains(key) || !agent[key].is_number()) return "-";
  return format(spec, agent[key].get<double>());
}

std::string count(const Json& agent, const char* key, const char* missing) {
  if (!agent.contains(key) || agent[key].is_null()) return missing;
  return agent[key].dump();
}

// Width on screen: UTF-8 continuation bytes take no column.
std::size_t columns(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

}  // namespace

std::string fleetTable(const Json& report) {
  std::vector<std::vector<std::string>> rows{{"agent", "rooms own/imp/gt", "in map", "align err",
                                              "aligned at", "complete at", "ATE / odom", "sent",
                                              "received"}};
  for (const auto& [name, a] : report.at("agents").items()) {
    std::string err;
    if (a.contains("alignment_error_m")) {
      for (const auto& [peer, m] : a["alignment_error_m"].items()) {  // sorted by peer
        if (!err.empty()) err += ", ";
        err += peer + ": " + format("%.1f", m.get<double>() * 100.0) + " cm " +
               format("%.2f", a["alignment_error_deg"].value(peer, 0.0)) + "\u00b0";
      }
    }
    if (err.empty()) err = "not aligned";
    const auto kib = [&](const char* key) { return format("%.0f", a.value(key, 0.0) / 1024.0) + " KiB"; };
    rows.push_back({name,
                    count(a, "rooms_detected", "0") + "/" + count(a, "rooms_imported", "0") + "/" +
                        count(a, "rooms_gt", "?"),
                    count(a, "rooms_in_map", "?"), err,
                    figure(a, "time_to_align_s", "%.1f") + " s",
                    figure(a, "time_to_complete_map_s", "%.1f") + " s",
                    figure(a, "ate_rmse_m", "%.3f") + " / " + figure(a, "odometry_ate_rmse_m", "%.3f") + " m",
                    kib("bytes_sent"), kib("bytes_received")});
  }
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], columns(row[i]));
  std::string out;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += "  ";
      out += row[i] + std::string(widths[i] - columns(row[i]), ' ');
    }
    out += '\n';
  }
  return out;
}

}  // namespace sgraphs::eval
