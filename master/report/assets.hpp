// The files the report page is made of, embedded in the program at build time
// (master/CMakeLists.txt, report/assets.cpp.in): Debian's three.js (libjs-three, with its
// OrbitControls) and Chart.js (libjs-chart.js), and our page template, style and glue script.
#pragma once

#include <string_view>

namespace mowersim::report::assets {

std::string_view three_js();
std::string_view orbit_controls_js();
std::string_view chart_js();
std::string_view page_html();  // template with the slots @TITLE@, @CSS@, @THREE_JS@, ... @DATA@
std::string_view page_css();
std::string_view page_js();

}  // namespace mowersim::report::assets
