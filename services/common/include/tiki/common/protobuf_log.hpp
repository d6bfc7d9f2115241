// The protobuf library writes its own messages (a parse error: "Can't parse message of type ...
// because it is missing required fields") straight to stderr, past tiki's counted, rate-limited
// bad-input path. route_protobuf_log sends them there instead: kind "protobuf error" or
// "protobuf warning", one log line per kind per second (tiki::BadInput).
#pragma once

#include <string>

namespace tiki {

// Installs the handler for the whole process (protobuf has one); call once, early in main.
// source names the process's inputs in the log, e.g. "vision".
void route_protobuf_log(const std::string& source);

}  // namespace tiki
