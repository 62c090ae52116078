#include "skinpose/render/image.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

#include <string>

#include <fmt/format.h>

#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {
void append(void* context, void* data, int size) { static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size)); }
}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  std::string bytes;
  if (stbi_write_png_to_func(&append, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3) == 0) {
    throw IoError(fmt::format("{}: PNG encoding failed", path.string()));
  }
  write_file_atomically(path, [&](std::ostream& stream) { stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace skinpose
