// Triangle meshes for a workcell's obstacles (`shape: mesh, file: cell.stl`
// in a problem file): STL, binary or ASCII, and Wavefront OBJ (its v and f
// lines; a polygon becomes a fan of triangles; everything else is skipped).
#pragma once

#include <string>
#include <string_view>

#include "rdopt/model/obstacle.hpp"

namespace rdopt::problems {

/// Reads the mesh into `o.vertices` and `o.triangles` (STL's repeated
/// vertices kept: FCL takes a triangle soup). Which format: OBJ by a ".obj"
/// name, else STL (binary unless it starts with "solid" and its size is not
/// a binary file's). Throws ProblemError "source[:line]: what is wrong" for
/// a file that does not parse, a face naming a vertex it lacks, a non-finite
/// number, or no triangle at all.
void parse_mesh(std::string_view bytes, const std::string& source, model::Obstacle& o);

}  // namespace rdopt::problems
