// The text of the documents `fenyx import` writes: indented as graphs/*.json are, with arrays of
// numbers and strings and small flat objects (a node, a sampler) on one line, so a graph reads as
// one node per line rather than one number per line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace fenyx::import {

std::string documentText(const nlohmann::ordered_json& doc);

}  // namespace fenyx::import
