#include "render/font.h"

#include <stb/stb_rect_pack.h>
#include <stb/stb_truetype.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "render/gl_context.h"

namespace fieldcov::render {

namespace {
// Code point ranges baked into each atlas: ASCII, Latin-1, Greek, and a few symbols.
struct CodeRange {
  std::uint32_t first, count;
};
constexpr CodeRange kRanges[] = {{32, 95},    {160, 96},   {0x391, 57}, {0x2010, 24}, {0x2190, 4},
                                 {0x2212, 1}, {0x2248, 1}, {0x2260, 6}, {0x25A0, 2}};

// The range of kRanges holding `cp`, or std::size(kRanges) when none does (drawn as '?').
std::size_t range_of(std::uint32_t cp) {
  std::size_t range = std::size(kRanges);
  for (std::size_t i = 0; i < std::size(kRanges); ++i) {
    if (cp >= kRanges[i].first && cp < kRanges[i].first + kRanges[i].count) range = i;
  }
  return range;
}
}  // namespace

struct Font::Impl {
  std::vector<unsigned char> ttf;
  stbtt_fontinfo info{};
  std::map<int, std::unique_ptr<FontAtlas>> atlases;
  std::map<int, std::vector<std::vector<stbtt_packedchar>>> chars;
};

std::vector<std::uint32_t> decode_utf8(const std::string& text) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + n >= text.size() + (n == 0 ? 1 : 0)) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    std::uint32_t cp = n == 0 ? c : c & (0x3F >> n);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      ok = ok && (cc >> 6) == 2;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? n + 1 : 1;
  }
  return out;
}

Font::Font(const std::string& path) : m_impl(std::make_unique<Impl>()), m_path(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw RenderError("render: cannot open font " + path +
                      " (install Debian's fonts-dejavu-core: scripts/setup.sh)");
  }
  m_impl->ttf.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (m_impl->ttf.empty() || !stbtt_InitFont(&m_impl->info, m_impl->ttf.data(),
                                             stbtt_GetFontOffsetForIndex(m_impl->ttf.data(), 0))) {
    throw RenderError("render: " + path + " is not a TrueType font");
  }
}

Font::~Font() = default;

const FontAtlas& Font::atlas(int pixel_size) {
  auto& slot = m_impl->atlases[pixel_size];
  if (slot) return *slot;
  auto a = std::make_unique<FontAtlas>();
  a->pixel_size = pixel_size;
  const int oversample = pixel_size <= 36 ? 2 : 1;
  // The smallest square that holds the ~290 glyphs (measured: 114 px^2 per em^2 of oversampled
  // size packs every size from 6 to 60 pixels at the first try): a larger atlas only costs
  // fresh memory, which is slow to touch on small VMs, and texture upload.
  a->size = 256;
  while (a->size < 4096 && static_cast<double>(a->size) * a->size <
                               114.0 * pixel_size * pixel_size * oversample * oversample)
    a->size *= 2;
  auto& chars = m_impl->chars[pixel_size];
  for (;;) {
    a->alpha.assign(static_cast<std::size_t>(a->size) * a->size, 0);
    chars.assign(std::size(kRanges), {});
    std::vector<stbtt_pack_range> ranges;
    for (std::size_t i = 0; i < std::size(kRanges); ++i) {
      chars[i].resize(kRanges[i].count);
      stbtt_pack_range r{};
      r.font_size = static_cast<float>(pixel_size);
      r.first_unicode_codepoint_in_range = static_cast<int>(kRanges[i].first);
      r.num_chars = static_cast<int>(kRanges[i].count);
      r.chardata_for_range = chars[i].data();
      ranges.push_back(r);
    }
    stbtt_pack_context pc;
    stbtt_PackBegin(&pc, a->alpha.data(), a->size, a->size, 0, 1, nullptr);
    stbtt_PackSetOversampling(&pc, oversample, oversample);
    const int ok = stbtt_PackFontRanges(&pc, m_impl->ttf.data(), 0, ranges.data(),
                                        static_cast<int>(ranges.size()));
    stbtt_PackEnd(&pc);
    if (ok || a->size >= 4096) break;
    a->size *= 2;
  }
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&m_impl->info, &ascent, &descent, &gap);
  const float scale = stbtt_ScaleForPixelHeight(&m_impl->info, static_cast<float>(pixel_size));
  a->ascent = ascent * scale;
  a->descent = descent * scale;
  slot = std::move(a);
  return *slot;
}

float Font::layout(const std::string& text, int pixel_size, std::vector<GlyphQuad>* quads) {
  const FontAtlas& a = atlas(pixel_size);
  auto& chars = m_impl->chars[pixel_size];
  float x = 0, y = 0;
  for (std::uint32_t cp : decode_utf8(text)) {
    std::size_t range = range_of(cp);
    if (range == std::size(kRanges)) {
      cp = '?';
      range = 0;
    }
    stbtt_aligned_quad q;
    stbtt_GetPackedQuad(chars[range].data(), a.size, a.size,
                        static_cast<int>(cp - kRanges[range].first), &x, &y, &q, 0);
    if (quads) quads->push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
  }
  return x;
}

float Font::width(const std::string& text, int pixel_size) {
  // stb_truetype's packer stores each glyph's advance as scale * advance (a float) and
  // stbtt_GetPackedQuad adds them up: the same sums in the same order give the same width.
  const float scale = stbtt_ScaleForPixelHeight(&m_impl->info, static_cast<float>(pixel_size));
  float x = 0;
  for (std::uint32_t cp : decode_utf8(text)) {
    if (range_of(cp) == std::size(kRanges)) cp = '?';
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&m_impl->info, stbtt_FindGlyphIndex(&m_impl->info, static_cast<int>(cp)),
                           &advance, &lsb);
    const float xadvance = scale * static_cast<float>(advance);
    x += xadvance;
  }
  return x;
}

}  // namespace fieldcov::render
