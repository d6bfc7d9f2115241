# The firmware's cases on the host, under GoogleTest; the same cases run on QEMU (../CMakeLists.txt).
tiki_test(firmware_protocol_test SOURCES gtest_cases.cpp protocol_cases.cpp
          LIBS tiki::firmware_protocol TIMEOUT 60)
target_compile_definitions(firmware_protocol_test PRIVATE TIKI_FW_PROTOCOL_CASES)
tiki_test(firmware_core_test SOURCES gtest_cases.cpp core_cases.cpp
          LIBS tiki::firmware_core TIMEOUT 60)
target_compile_definitions(firmware_core_test PRIVATE TIKI_FW_CORE_CASES)
set_target_properties(firmware_protocol_test firmware_core_test PROPERTIES CXX_STANDARD 17)
