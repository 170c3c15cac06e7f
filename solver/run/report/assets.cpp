// The report's scripts and styles, in the binary (the assembler's .incbin at
// build time): three.js r111 and its OrbitControls from Debian's libjs-three,
// and the report's own app.js and app.css. Each ends with a NUL.
#include "rdopt/solver/run/report/assets.hpp"

#define RDOPT_INCBIN(symbol, file)                                                                       \
  asm(".section .rodata\n.global " #symbol "\n.type " #symbol ", @object\n" #symbol ":\n.incbin \"" file \
      "\"\n.byte 0\n.previous\n");                                                                       \
  extern "C" const char symbol[];

RDOPT_INCBIN(rdopt_asset_three_js, RDOPT_THREE_JS)
RDOPT_INCBIN(rdopt_asset_orbit_controls_js, RDOPT_ORBIT_CONTROLS_JS)
RDOPT_INCBIN(rdopt_asset_app_js, RDOPT_APP_JS)
RDOPT_INCBIN(rdopt_asset_app_css, RDOPT_APP_CSS)

namespace rdopt::solver::assets {

const char* three_js() { return rdopt_asset_three_js; }
const char* orbit_controls_js() { return rdopt_asset_orbit_controls_js; }
const char* app_js() { return rdopt_asset_app_js; }
const char* app_css() { return rdopt_asset_app_css; }

}  // namespace rdopt::solver::assets
