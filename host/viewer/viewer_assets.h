#pragma once
// The files a map.html is made of, embedded at build time (cmake/EmbedText.cmake, listed in
// host/CMakeLists.txt): the page and its script from viewer/, and three.js r111 with its orbit
// controls from Debian's libjs-three, with that package's copyright file as the licence notice.
#include <string_view>

namespace odam::viewer::assets {

extern const std::string_view page_html;       // viewer/page.html, with {{...}} slots
extern const std::string_view viewer_css;      // viewer/viewer.css
extern const std::string_view viewer_js;       // viewer/viewer.js
extern const std::string_view three_js;        // three.min.js
extern const std::string_view orbit_controls;  // examples/js/controls/OrbitControls.js
extern const std::string_view three_licence;   // /usr/share/doc/libjs-three/copyright

}  // namespace odam::viewer::assets
