#include "common/dds/addressed_filter.hpp"

#include <fastdds/dds/topic/IContentFilter.hpp>

namespace sgraphs::dds {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

// final: IContentFilter has no virtual destructor, so instances are deleted as this type.
class AddressedFilter final : public fdds::IContentFilter {
 public:
  AddressedFilter(AddressedFilterFactory::AddressOf address_of, fdds::TopicDataType* type,
                  std::string address)
      : address_of_(std::move(address_of)), type_(type), address_(std::move(address)) {}

  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    return address_of_(payload, *type_) == address_;
  }
  fdds::TopicDataType* type() const { return type_; }

 private:
  AddressedFilterFactory::AddressOf address_of_;
  fdds::TopicDataType* type_;
  std::string address_;
};

}  // namespace

ReturnCode AddressedFilterFactory::create_content_filter(
    const char*, const char* type_name, const fdds::TopicDataType* data_type, const char*,
    const ParameterSeq& filter_parameters, fdds::IContentFilter*& filter_instance) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Updating the parameters of an existing filter passes no data type: keep the old one. On
  // failure the existing instance is left as it was.
  auto* previous = static_cast<AddressedFilter*>(filter_instance);  // ours, or nullptr
  auto* type = const_cast<fdds::TopicDataType*>(data_type);  // deserialize() is not const
  if (type == nullptr && previous != nullptr) type = previous->type();
  const auto it = type_name == nullptr ? types_.end() : types_.find(type_name);
  if (it == types_.end() || type == nullptr || filter_parameters.length() != 1) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  // Parameters come as given, or quoted ('name') when they cross the wire: strip the quotes.
  std::string address = filter_parameters[0];
  if (address.size() >= 2 && address.front() == '\'' && address.back() == '\'') {
    address = address.substr(1, address.size() - 2);
  }
  delete previous;
  filter_instance = new AddressedFilter(it->second, type, std::move(address));
  return ReturnCode::RETCODE_OK;
}

ReturnCode AddressedFilterFactory::delete_content_filter(const char*,
                                                         fdds::IContentFilter* filter_instance) {
  delete static_cast<AddressedFilter*>(filter_instance);  // only this factory makes them
  return ReturnCode::RETCODE_OK;
}

}  // namespace sgraphs::dds
