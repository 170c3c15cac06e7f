// libFuzzer target: the mesh reader (problems::parse_mesh), as STL and as
// OBJ. Any input either parses into triangles whose vertex indices are in
// range or is refused with a ProblemError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rdopt/problems/mesh_file.hpp"
#include "rdopt/problems/problem_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const char* name : {"fuzz.stl", "fuzz.obj"}) {
    rdopt::model::Obstacle o;
    try {
      rdopt::problems::parse_mesh(bytes, name, o);
    } catch (const rdopt::problems::ProblemError&) {
      continue;
    }
    if (o.triangles.empty()) std::abort();
    for (const auto& t : o.triangles) {
      for (int v : t) {
        if (v < 0 || static_cast<std::size_t>(v) >= o.vertices.size()) std::abort();
      }
    }
  }
  return 0;
}
