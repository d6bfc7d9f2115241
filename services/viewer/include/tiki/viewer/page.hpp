// The web page (services/viewer/web/index.html, built into the program).
#pragma once

#include <string>

namespace tiki::viewer {

const std::string& page_html();

}  // namespace tiki::viewer
