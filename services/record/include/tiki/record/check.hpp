// Whether a datagram is what its port says (a vision wrapper packet, a referee packet): what is
// not is no message of the league and stays out of a log.
#pragma once

#include <cstdint>
#include <span>

#include "tiki/record/log_file.hpp"

namespace tiki::record {

bool well_formed(MessageType type, std::span<const std::uint8_t> data);

}  // namespace tiki::record
