#include "render/image.h"

#include <stb/stb_image_write.h>

#include "core/io.h"
#include "render/gl_context.h"

namespace fieldcov::render {

std::string encode_png(const Image& image) {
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

void write_png(const std::string& path, const Image& image) {
  core::write_file_atomic(path, encode_png(image));
}

}  // namespace fieldcov::render
