#include "rdopt/problems/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "rdopt/problems/problem_error.hpp"

namespace rdopt::problems {

namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw ProblemError(source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

bool ends_with_obj(const std::string& source) {
  if (source.size() < 4) return false;
  std::string ext = source.substr(source.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj";
}

void check_finite(const Eigen::Vector3d& v, const std::string& source, std::size_t line) {
  if (!v.allFinite()) fail(source, line, "a vertex coordinate is not a finite number");
}

// Binary STL: an 80-byte header, a uint32 count, then 50 bytes a triangle
// (normal, three vertices as float32, a uint16 attribute).
void parse_binary_stl(std::string_view b, const std::string& source, model::Obstacle& o) {
  if (b.size() < 84) fail(source, 0, "not an STL file (" + std::to_string(b.size()) + " bytes, less than a header)");
  std::uint32_t count = 0;
  std::memcpy(&count, b.data() + 80, 4);
  if (b.size() != 84 + 50 * static_cast<std::uint64_t>(count)) {
    fail(source, 0,
         "binary STL of " + std::to_string(count) + " triangles must be " + std::to_string(84 + 50ull * count) +
             " bytes, the file has " + std::to_string(b.size()));
  }
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* at = b.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, at + 12 * k, 12);
      const Eigen::Vector3d v(xyz[0], xyz[1], xyz[2]);
      check_finite(v, source, 0);
      tri[k] = static_cast<int>(o.vertices.size());
      o.vertices.push_back(v);
    }
    o.triangles.push_back(tri);
  }
}

// ASCII STL: "vertex x y z" lines, three a facet; the rest is structure.
void parse_ascii_stl(std::string_view text, const std::string& source, model::Obstacle& o) {
  std::istringstream in{std::string(text)};
  std::string line;
  std::size_t n = 0, in_facet = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    if (word == "vertex") {
      Eigen::Vector3d v;
      if (!(words >> v.x() >> v.y() >> v.z())) fail(source, n, "a vertex line needs three numbers");
      check_finite(v, source, n);
      o.vertices.push_back(v);
      if (++in_facet == 3) {
        const int last = static_cast<int>(o.vertices.size());
        o.triangles.push_back({last - 3, last - 2, last - 1});
        in_facet = 0;
      }
    } else if (word == "endfacet" && in_facet != 0) {
      fail(source, n, "a facet has " + std::to_string(in_facet) + " vertices, not 3");
    }
  }
}

// OBJ: "v x y z" and "f a b c ..." (a/b/c and negative, relative indices too).
void parse_obj(std::string_view text, const std::string& source, model::Obstacle& o) {
  std::istringstream in{std::string(text)};
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    if (word == "v") {
      Eigen::Vector3d v;
      if (!(words >> v.x() >> v.y() >> v.z())) fail(source, n, "a v line needs three numbers");
      check_finite(v, source, n);
      o.vertices.push_back(v);
    } else if (word == "f") {
      std::vector<int> face;
      for (std::string ref; words >> ref;) {
        const std::string index = ref.substr(0, ref.find('/'));
        long long k = 0;
        try {
          std::size_t used = 0;
          k = std::stoll(index, &used);
          if (used != index.size()) throw std::invalid_argument(index);
        } catch (const std::exception&) {
          fail(source, n, "face vertex '" + ref + "' is not a vertex number");
        }
        const long long count = static_cast<long long>(o.vertices.size());
        const long long at = k > 0 ? k - 1 : count + k;
        if (k == 0 || at < 0 || at >= count) {
          fail(source, n, "face names vertex " + std::to_string(k) + " of the " + std::to_string(count) + " before it");
        }
        face.push_back(static_cast<int>(at));
      }
      if (face.size() < 3) fail(source, n, "a face needs at least three vertices");
      for (std::size_t k = 2; k < face.size(); ++k) o.triangles.push_back({face[0], face[k - 1], face[k]});
    }
  }
}

}  // namespace

void parse_mesh(std::string_view bytes, const std::string& source, model::Obstacle& o) {
  o.vertices.clear();
  o.triangles.clear();
  if (ends_with_obj(source)) {
    parse_obj(bytes, source, o);
  } else {
    std::uint32_t count = 0;
    if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
    const bool binary_size = bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
    if (bytes.substr(0, 5) == "solid" && !binary_size) {
      parse_ascii_stl(bytes, source, o);
    } else {
      parse_binary_stl(bytes, source, o);
    }
  }
  if (o.triangles.empty()) fail(source, 0, "the mesh has no triangles");
}

}  // namespace rdopt::problems
