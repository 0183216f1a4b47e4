#pragma once
// A PNG beside an SVG that kpmp wrote (bench charts): the SVG rendered by librsvg into a
// cairo image at twice its size, for documents that take raster images only.
#include <string>

namespace cli
{
    /// Renders `svg` (a whole SVG document) to `pngPath`; false with `error` set when librsvg
    /// cannot read it or the file cannot be written.
    bool writePng(const std::string &svg, const std::string &pngPath, std::string &error);
}  // namespace cli
