// markup.h - escaping text for SVG and HTML (the atlas and the drawings).
#pragma once

#include <string>

namespace hexnode {

/// Text safe inside XML/HTML elements and double-quoted attributes:
/// & < > " replaced by entities. Cost: O(|s|).
std::string xml_escape(const std::string& s);

}  // namespace hexnode
