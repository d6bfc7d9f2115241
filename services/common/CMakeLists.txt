# services/common: the runtime every process shares (DDS layer, loop, config, logs, status).
add_library(tiki_common STATIC
  src/bad_input.cpp src/config.cpp src/dds.cpp src/json.cpp src/json_topics.cpp src/loop.cpp src/pass_merge.cpp
  src/physics.cpp
  src/service.cpp src/udp.cpp src/utf8.cpp)
target_include_directories(tiki_common PUBLIC include)
target_link_libraries(tiki_common PUBLIC tiki::idl tiki::model CycloneDDS::ddsc spdlog::spdlog yaml-cpp
                      nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(tiki_common PUBLIC TIKI_DEPLOY_DIR="${TIKI_DEPLOY_DIR}")
tiki_warnings(tiki_common)
add_library(tiki::common ALIAS tiki_common)

# The protobuf library's messages into BadInput: for the programs that decode protobuf.
add_library(tiki_protobuf_log STATIC src/protobuf_log.cpp)
target_link_libraries(tiki_protobuf_log PUBLIC tiki_common PRIVATE protobuf::libprotobuf)
tiki_warnings(tiki_protobuf_log)
add_library(tiki::protobuf_log ALIAS tiki_protobuf_log)

# Prints the physics file the declarations make (deploy/config-files.sh).
add_executable(tiki-physics-file tools/physics_file.cpp)
target_link_libraries(tiki-physics-file PRIVATE tiki::common)
tiki_warnings(tiki-physics-file)

add_subdirectory(tests)
