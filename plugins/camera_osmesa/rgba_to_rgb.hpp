// OSMesa draws RGBA; the cameras publish RGB: the alpha byte of every pixel dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace camera_osmesa {

// rgb is resized to 3 bytes per pixel of rgba (4 bytes each). Uses SSSE3's byte shuffle where the
// processor has it; the result is the same either way.
void rgba_to_rgb(const std::vector<uint8_t>& rgba, std::vector<uint8_t>& rgb);

// The portable version, 32-bit words at a time: what the shuffle must equal.
void rgba_to_rgb_portable(const uint8_t* rgba, uint8_t* rgb, size_t pixels);

}  // namespace camera_osmesa
