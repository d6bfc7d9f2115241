tiki_test(viewer_test SOURCES view_state_test.cpp log_view_test.cpp LIBS tiki::viewer)

# The page in headless Chromium (Debian's package), in the test's private network namespace.
tiki_test(viewer_browser_test NETNS TIMEOUT 180 SOURCES viewer_browser_test.cpp
          LIBS tiki::common tiki::record tiki::proto PkgConfig::HTTPLIB)
target_compile_definitions(viewer_browser_test PRIVATE TIKI_VIEWER_BIN="$<TARGET_FILE:tiki-viewer>"
                           TIKI_CHROMIUM="/usr/bin/chromium")
add_dependencies(viewer_browser_test tiki-viewer)
