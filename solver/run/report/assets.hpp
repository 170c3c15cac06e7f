// Internal to solver/run. What report.html inlines, so it works offline: three.js and its orbit
// controls (Debian's libjs-three), and the front explorer's script and style.
#pragma once

namespace rdopt::solver::assets {

const char* three_js();
const char* orbit_controls_js();
const char* app_js();   ///< solver/run/report/app.js
const char* app_css();  ///< solver/run/report/app.css

}  // namespace rdopt::solver::assets
