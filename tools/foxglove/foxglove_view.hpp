// The live view of sgraphs-monitor --foxglove: a FoxgloveServer whose channels follow the
// scenes it is given (viz::foxgloveChannels / viz::foxgloveMessages), so that a Foxglove client
// connected to ws://ADDRESS:PORT sees each agent's map and the merged one. Every channel is
// latched: a client that connects late gets the last scene at once.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/viz/foxglove_json.hpp"
#include "common/viz/scene.hpp"
#include "tools/foxglove/foxglove_server.hpp"

namespace sgraphs::foxglove {

struct ViewOptions {
  std::string address = "127.0.0.1";
  int port = 8765;  // 0: an ephemeral port
  std::string name = "sgraphs-monitor";
};

class FoxgloveView {
 public:
  // Throws std::runtime_error "foxglove: cannot listen on ADDR:PORT: reason".
  explicit FoxgloveView(const ViewOptions& options);
  ~FoxgloveView();

  int port() const;     // the bound port
  int clients() const;  // connected clients

  // Publishes the scenes (one per frame: each agent's, and the merged one). Channels of
  // viz::foxgloveChannels(scene) are advertised when first seen and unadvertised when no
  // scene of an update has them any more; messages from viz::foxgloveMessages(scene).
  void update(const std::vector<viz::Scene>& scenes);

 private:
  struct Advertised {
    ChannelId id = 0;
    viz::FoxgloveChannel channel;
  };

  std::unique_ptr<FoxgloveServer> server_;
  std::mutex mutex_;                            // update() from several threads in turn
  std::map<std::string, Advertised> channels_;  // by topic
};

}  // namespace sgraphs::foxglove
