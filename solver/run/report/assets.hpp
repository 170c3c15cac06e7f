// What report.html inlines, so it works offline: three.js and its orbit
// controls (Debian's libjs-three), and the front explorer's script and style.
#pragma once

namespace rdopt::cli::assets {

const char* three_js();
const char* orbit_controls_js();
const char* app_js();   ///< cli/report/app.js
const char* app_css();  ///< cli/report/app.css

}  // namespace rdopt::cli::assets
