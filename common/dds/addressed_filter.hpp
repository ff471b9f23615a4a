// Writer-side filtering of samples addressed to one agent (room geometry to its requester,
// geometry requests to the room's owner). A reader subscribes through a ContentFilteredTopic
// of this filter class with its own name as the parameter; a Fast DDS writer that knows the
// class evaluates the filter per matched reader and sends an addressed sample only to the
// reader it is addressed to (docs/BANDWIDTH.md). A custom class because Fast DDS' default SQL
// filter needs TypeObjects, which our types are generated without (DESIGN §5). Readers whose
// writers do not filter (other vendors) filter on receipt with the same class.
#pragma once

#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace sgraphs::dds {

inline constexpr const char* kAddressedFilterClass = "SGRAPHS_ADDRESSED";

class AddressedFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  // The address of a serialized sample of one type, or "" if it cannot be read.
  using AddressOf = std::function<std::string(
      const eprosima::fastrtps::rtps::SerializedPayload_t&, eprosima::fastdds::dds::TopicDataType&)>;

  // Makes samples of T filterable by `address(sample)` (e.g. &RoomGeometry::requester).
  template <class T, class Address>
  void add(const std::string& type_name, Address address) {
    std::lock_guard<std::mutex> lock(mutex_);
    types_[type_name] = [address](const eprosima::fastrtps::rtps::SerializedPayload_t& payload,
                                  eprosima::fastdds::dds::TopicDataType& type) {
      T sample;
      auto* mutable_payload = const_cast<eprosima::fastrtps::rtps::SerializedPayload_t*>(&payload);
      if (!type.deserialize(mutable_payload, &sample)) return std::string();
      return std::string(address(sample));
    };
  }

  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;

 private:
  std::mutex mutex_;
  std::map<std::string, AddressOf> types_;
};

}  // namespace sgraphs::dds
