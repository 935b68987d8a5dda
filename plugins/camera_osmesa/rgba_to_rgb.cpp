#include "rgba_to_rgb.hpp"

#include <bit>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define CAMERA_OSMESA_HAS_SSSE3_PATH 1
#endif

namespace camera_osmesa {

// Four pixels (16 bytes in, 12 out) at a time in 32-bit words.
void rgba_to_rgb_portable(const uint8_t* in, uint8_t* out, size_t pixels) {
  static_assert(std::endian::native == std::endian::little,
                "the word shuffle assumes little endian");
  size_t i = 0;
  for (; i + 4 <= pixels; i += 4, in += 16, out += 12) {
    uint32_t p[4];
    std::memcpy(p, in, sizeof p);
    const uint32_t w[3] = {(p[0] & 0xffffffu) | (p[1] << 24), (p[1] >> 8 & 0xffffu) | (p[2] << 16),
                           (p[2] >> 16 & 0xffu) | (p[3] << 8)};
    std::memcpy(out, w, sizeof w);
  }
  for (; i < pixels; ++i, in += 4, out += 3) std::memcpy(out, in, 3);
}

#ifdef CAMERA_OSMESA_HAS_SSSE3_PATH
namespace {
// One byte shuffle packs four pixels' colour bytes into the first 12 bytes of a register. The
// 16-byte store writes 4 bytes past them, so the last pixels are left to the portable loop.
__attribute__((target("ssse3"))) void rgba_to_rgb_ssse3(const uint8_t* in, uint8_t* out,
                                                        size_t pixels) {
  const __m128i pack = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  size_t i = 0;
  for (; i + 6 <= pixels; i += 4, in += 16, out += 12) {
    const __m128i p = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_shuffle_epi8(p, pack));
  }
  rgba_to_rgb_portable(in, out, pixels - i);
}
}  // namespace
#endif

void rgba_to_rgb(const std::vector<uint8_t>& rgba, std::vector<uint8_t>& rgb) {
  const size_t pixels = rgba.size() / 4;
  rgb.resize(pixels * 3);
#ifdef CAMERA_OSMESA_HAS_SSSE3_PATH
  static const bool has_ssse3 = __builtin_cpu_supports("ssse3");
  if (has_ssse3) {
    rgba_to_rgb_ssse3(rgba.data(), rgb.data(), pixels);
    return;
  }
#endif
  rgba_to_rgb_portable(rgba.data(), rgb.data(), pixels);
}

}  // namespace camera_osmesa
