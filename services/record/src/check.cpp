#include "tiki/record/check.hpp"

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace tiki::record {

bool well_formed(MessageType type, std::span<const std::uint8_t> data) {
  const int n = static_cast<int>(data.size());
  if (type == MessageType::Vision2014) return ssl::SSL_WrapperPacket().ParseFromArray(data.data(), n);
  if (type == MessageType::Refbox2013) return ssl::Referee().ParseFromArray(data.data(), n);
  return false;
}

}  // namespace tiki::record
