// The type support registered for every topic: the generated PubSubType, except that
// deserialize() never throws. fastddsgen's deserialize() catches only NotEnoughMemoryException;
// any other fastcdr exception raised by a peer's bytes (a bad encapsulation header, ...) would
// escape take_next_sample() on a Fast DDS thread and end the process. Here every fastcdr
// exception makes the sample rejected, as a short buffer does.
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace sgraphs::dds {

template <class PubSubType>
class SampleType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace sgraphs::dds
