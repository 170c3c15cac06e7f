// Module catalog files (YAML; schema: docs/spec.md, "Module catalogs") and the
// default catalog, problems/modules/paper.yaml, compiled into the library.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "rdopt/model/catalog.hpp"
#include "rdopt/problems/problem_error.hpp"

namespace rdopt::problems {

/// Reads a catalog file. Throws ProblemError ("file:line: what is wrong").
model::CatalogPtr load_catalog(const std::filesystem::path& file);
/// Parses catalog text; `source` names it in error messages and in the catalog.
model::CatalogPtr parse_catalog(std::string_view yaml, const std::string& source);
/// The paper's six modules R P Y O S F (problems/modules/paper.yaml); one
/// shared instance.
const model::CatalogPtr& paper_catalog();

}  // namespace rdopt::problems
