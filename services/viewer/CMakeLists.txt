# tiki-viewer: the live field as a web page (the page itself is web/index.html, built in).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(READ web/index.html TIKI_VIEWER_PAGE)
configure_file(src/page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS web/index.html)
tiki_service(viewer SOURCES src/view_state.cpp src/log_view.cpp ${CMAKE_CURRENT_BINARY_DIR}/page.cpp
             LIBS tiki::common tiki::record tiki::vision tiki::referee tiki::worldmodel nlohmann_json::nlohmann_json
             PRIVATE_LIBS PkgConfig::HTTPLIB)
