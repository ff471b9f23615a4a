#include "tools/foxglove/foxglove_view.hpp"

#include <set>

namespace sgraphs::foxglove {

FoxgloveView::FoxgloveView(const ViewOptions& options)
    : server_(std::make_unique<FoxgloveServer>(
          ServerOptions{options.address, options.port, options.name})) {}

FoxgloveView::~FoxgloveView() = default;

int FoxgloveView::port() const { return server_->port(); }

int FoxgloveView::clients() const { return server_->clients(); }

void FoxgloveView::update(const std::vector<viz::Scene>& scenes) {
  std::lock_guard<std::mutex> lock(mutex_);

  // The channels of this update, by topic; a topic that several scenes draw on (/tf) is one.
  std::map<std::string, viz::FoxgloveChannel> wanted;
  for (const auto& scene : scenes) {
    for (auto& channel : viz::foxgloveChannels(scene))
      wanted.emplace(channel.topic, std::move(channel));
  }

  // Gone, or changed schema: unadvertise (a changed one is advertised again below).
  for (auto it = channels_.begin(); it != channels_.end();) {
    const auto want = wanted.find(it->first);
    const bool same = want != wanted.end() &&
                      want->second.schema_name == it->second.channel.schema_name &&
                      want->second.schema == it->second.channel.schema;
    if (same) {
      ++it;
      continue;
    }
    server_->unadvertise(it->second.id);
    it = channels_.erase(it);
  }
  for (const auto& [topic, channel] : wanted) {
    if (channels_.count(topic)) continue;
    const ChannelId id = server_->advertise({channel.topic, channel.schema_name, channel.schema});
    channels_.emplace(topic, Advertised{id, channel});
  }

  for (const auto& scene : scenes) {
    for (const auto& message : viz::foxgloveMessages(scene)) {
      const auto it = channels_.find(message.topic);
      if (it != channels_.end()) server_->publish(it->second.id, message.log_time_ns, message.json);
    }
  }
}

}  // namespace sgraphs::foxglove
