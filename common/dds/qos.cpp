#include "common/dds/qos.hpp"

#include <fastrtps/utils/IPLocator.h>

#include "common/dds/participant.hpp"

namespace sgraphs::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Keyed topics: the default ResourceLimitsQosPolicy allows only 10 instances, and writes past
// it fail silently, so the limits are explicit. Depth 1 per key: the latest revision wins.
template <class Qos>
void applyCommon(Qos& qos, TopicKind kind, const DdsConfig& config) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1.0);
  const bool durable = kind == TopicKind::kStatus || kind == TopicKind::kState;
  qos.durability().kind =
      durable ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kind == TopicKind::kRequest ? 8 : 1;
  const auto instances = static_cast<int32_t>(config.max_instances);
  qos.resource_limits().max_instances = instances;
  qos.resource_limits().max_samples_per_instance = qos.history().depth;
  qos.resource_limits().max_samples = instances * qos.history().depth;
  qos.resource_limits().allocated_samples = 64;
  // A silent peer must be noticed within the lease. Automatic liveliness in Fast DDS 2.9 only
  // showed a killed peer when its participant lease ran out (seen: 8 s for a 2 s lease), so the
  // status topic asserts liveliness manually: every status sample (1 Hz) renews it.
  if (kind == TopicKind::kStatus) {
    qos.liveliness().kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(config.liveliness_lease_s);
  }
}

}  // namespace

fdds::DataWriterQos writerQos(TopicKind kind, const DdsConfig& config) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  applyCommon(qos, kind, config);
  if (kind == TopicKind::kBulk) {
    qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    qos.publish_mode().flow_controller_name = kBulkFlowController;
  }
  // Unbounded sequences need reallocation for large samples (PREALLOCATED_MEMORY_MODE rejects
  // them); this is Fast DDS' default, set here so that nobody "optimises" it away.
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

fdds::DataReaderQos readerQos(TopicKind kind, const DdsConfig& config) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  applyCommon(qos, kind, config);
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  if (!config.user_multicast.empty()) {
    // Every reader of the group on the domain's user multicast port: a writer then sends each
    // sample once for all of them instead of once per reader (docs/BANDWIDTH.md).
    eprosima::fastrtps::rtps::Locator_t group;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(group, config.user_multicast);
    group.port = static_cast<uint32_t>(7401 + 250 * config.domain_id);
    qos.endpoint().multicast_locator_list.push_back(group);
  }
  return qos;
}

}  // namespace sgraphs::dds
