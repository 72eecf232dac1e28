#include "render/image.h"

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <png.h>

#include "common/check.h"

namespace jist {
namespace {

// libpng reports errors by longjmp; this keeps C++ objects out of the jumped-over frame.
// Returns an empty string on success, else libpng's message.
struct PngErrorState {
  char message[256] = "";
};

void PngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message);
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}

// Plain-C style on purpose: nothing with a destructor lives in this frame across setjmp.
bool WriteRows(std::FILE* file, int width, int height, png_bytep* rows, PngErrorState* state,
               int bit_depth = 8, int color_type = PNG_COLOR_TYPE_RGB) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, state, PngError, PngWarning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof(state->message), "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    if (state->message[0] == '\0') std::snprintf(state->message, sizeof(state->message), "?");
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 9);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // the rows hold host-order (little-endian) words
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Image::Image(int w, int h, uint8_t r, uint8_t g, uint8_t b) : width(w), height(h) {
  JIST_DEMAND(w >= 0 && h >= 0, "negative image size ", w, "x", h);
  rgb.resize(3 * static_cast<size_t>(w) * h);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  }
}

void WritePng(const Image& image, const std::string& path) {
  JIST_DEMAND(!image.empty(), "cannot write an empty image to ", path);
  JIST_DEMAND(image.rgb.size() == 3 * static_cast<size_t>(image.width) * image.height,
              "image buffer holds ", image.rgb.size(), " bytes, not 3 x ", image.width, " x ",
              image.height);
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[y] = const_cast<png_bytep>(image.pixel(0, y));
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw InputError(StrCat("cannot write PNG '", path, "': ", std::strerror(errno)));
  }
  PngErrorState state;
  const bool ok = WriteRows(file, image.width, image.height, rows.data(), &state);
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) {
    std::remove(path.c_str());
    throw InputError(StrCat("cannot write PNG '", path, "': ",
                            ok ? "error closing the file" : state.message));
  }
}

void WritePngGray16(const std::vector<uint16_t>& values, int width, int height,
                    const std::string& path) {
  JIST_DEMAND(width > 0 && height > 0 && values.size() == static_cast<size_t>(width) * height,
              "a ", width, "x", height, " image needs ", width * height, " values, not ",
              values.size());
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) {
    rows[y] = reinterpret_cast<png_bytep>(const_cast<uint16_t*>(&values[static_cast<size_t>(y) * width]));
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw InputError(StrCat("cannot write PNG '", path, "': ", std::strerror(errno)));
  }
  PngErrorState state;
  const bool ok = WriteRows(file, width, height, rows.data(), &state, 16, PNG_COLOR_TYPE_GRAY);
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) {
    std::remove(path.c_str());
    throw InputError(StrCat("cannot write PNG '", path, "': ",
                            ok ? "error closing the file" : state.message));
  }
}

Image ReadPng(const std::string& path) {
  // libpng's simplified API handles its own errors (no longjmp into our frames).
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(StrCat("cannot read PNG '", path, "': ", message));
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  const png_color black = {0, 0, 0};
  if (!png_image_finish_read(&png, &black, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(StrCat("cannot read PNG '", path, "': ", message));
  }
  return image;
}

void FlipRows(Image& image) {
  const size_t stride = 3 * static_cast<size_t>(image.width);
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(image.rgb.begin() + top * stride, image.rgb.begin() + (top + 1) * stride,
                     image.rgb.begin() + bottom * stride);
  }
}

Image Downscale(const Image& image, int factor) {
  if (factor < 1) throw InputError(StrCat("downscale: factor ", factor, ": must be at least 1"));
  Image out(image.width / factor, image.height / factor);
  const int area = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          for (int dx = 0; dx < factor; ++dx) {
            sum += image.pixel(x * factor + dx, y * factor + dy)[c];
          }
        }
        out.pixel(x, y)[c] = static_cast<uint8_t>((sum + area / 2) / area);
      }
    }
  }
  return out;
}

Image Tile(const std::vector<Image>& images, int columns, int gap) {
  if (images.empty()) throw InputError("tile: no images");
  if (columns < 1) throw InputError(StrCat("tile: columns ", columns, ": must be at least 1"));
  const int w = images[0].width, h = images[0].height;
  for (size_t i = 1; i < images.size(); ++i) {
    if (images[i].width != w || images[i].height != h) {
      throw InputError(StrCat("tile: image ", i, " is ", images[i].width, " x ",
                              images[i].height, ", the first is ", w, " x ", h));
    }
  }
  const int n = static_cast<int>(images.size());
  const int cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  Image out(cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap, 32, 32, 32);
  for (int i = 0; i < n; ++i) {
    const int x0 = gap + (i % cols) * (w + gap), y0 = gap + (i / cols) * (h + gap);
    for (int y = 0; y < h; ++y) {
      std::copy_n(images[i].pixel(0, y), 3 * w, out.pixel(x0, y0 + y));
    }
  }
  return out;
}

}  // namespace jist
