# The contracts: DDS types (dds/*.idl -> tiki::idl), the league's wire protocols (proto/*.proto ->
# tiki::proto), and the one table of topic names and QoS (include/tiki/idl/topics.hpp).

# --- DDS types -------------------------------------------------------------------------------------
file(GLOB TIKI_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dds/*.idl)
idlc_generate(TARGET tiki_idl_generated FILES ${TIKI_IDL_FILES} DEFAULT_EXTENSIBILITY appendable)
add_library(tiki_idl STATIC src/idl.c)
target_link_libraries(tiki_idl PRIVATE tiki_idl_generated)
target_link_libraries(tiki_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(tiki_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(tiki::idl ALIAS tiki_idl)

# --- League wire protocols -------------------------------------------------------------------------
file(GLOB TIKI_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/*.proto)
# src/sim_replies.cpp: reading a simulator's replies in the deployed and the league's form.
add_library(tiki_proto STATIC ${TIKI_PROTO_FILES} src/sim_replies.cpp)
# APPEND_PATH: protoc's root is proto/ itself, so the files are named as they import each other
# ("ssl_gc_common.proto", not "proto/ssl_gc_common.proto") and the headers land in proto/ directly.
# protoc writes into this folder but does not make it (Ninja makes it; Make does not).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/proto)
protobuf_generate(TARGET tiki_proto LANGUAGE cpp APPEND_PATH
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/proto
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/proto)
target_include_directories(tiki_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/proto
                           ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tiki_proto PUBLIC protobuf::libprotobuf)
add_library(tiki::proto ALIAS tiki_proto)

add_subdirectory(tests)
