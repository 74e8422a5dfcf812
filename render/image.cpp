#include "render/image.h"

#include <stb/stb_image_write.h>
#include <zlib.h>

#include <array>
#include <cstdint>

#include "core/io.h"
#include "render/gl_context.h"

namespace fieldcov::render {

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xff);
}

// One PNG chunk: length, type, data, CRC of type and data.
void put_chunk(std::string& out, const char (&type)[5], const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const auto* p = reinterpret_cast<const Bytef*>(out.data() + start);
  put_u32(out, static_cast<std::uint32_t>(crc32(0L, p, static_cast<uInt>(out.size() - start))));
}

// The rows as PNG's filtered scanlines: filter type 0 (none) before each row.
std::string raw_scanlines(const Image& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  std::string raw;
  raw.reserve((row + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    raw += '\0';
    raw.append(reinterpret_cast<const char*>(image.rgba.data()) + row * y, row);
  }
  return raw;
}

std::string encode_png_fast(const Image& image) {
  const std::string raw = raw_scanlines(image);
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                Z_BEST_SPEED) != Z_OK) {
    throw RenderError("render: PNG encoding failed (zlib)");
  }
  z.resize(size);
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA, deflate, no interlace
  std::string out("\x89PNG\r\n\x1a\n", 8);
  put_chunk(out, "IHDR", header);
  put_chunk(out, "IDAT", z);
  put_chunk(out, "IEND", "");
  return out;
}

}  // namespace

std::string encode_png(const Image& image, PngCompression compression) {
  if (compression == PngCompression::Fast) return encode_png_fast(image);
  std::string out;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data),
                                           static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    throw RenderError("render: PNG encoding failed");
  }
  return out;
}

void write_png(const std::string& path, const Image& image, PngCompression compression) {
  core::write_file_atomic(path, encode_png(image, compression));
}

}  // namespace fieldcov::render
