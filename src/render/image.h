// An 8-bit RGB image in memory, and PNG files (libpng).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jist {

/// Row-major RGB pixels, top row first: rgb[3 * (y * width + x) + c], c = 0 red, 1 green, 2 blue.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  ///< (3 * width * height)

  Image() = default;
  /// A width x height image filled with one colour.
  Image(int width, int height, uint8_t r = 0, uint8_t g = 0, uint8_t b = 0);

  const uint8_t* pixel(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
  uint8_t* pixel(int x, int y) { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
  bool empty() const { return width == 0 || height == 0; }
};

/// Writes an 8-bit RGB PNG (maximum zlib compression). Throws InputError naming the path when
/// the file cannot be written. Requires a non-empty image with rgb.size() == 3 * width * height.
void WritePng(const Image& image, const std::string& path);

/// Writes a 16-bit greyscale PNG of width x height values, row-major, top row first (depth in
/// millimetres, segmentation ids). Throws InputError naming the path when it cannot be written.
void WritePngGray16(const std::vector<uint16_t>& values, int width, int height,
                    const std::string& path);

/// Reads a PNG file of any colour type, converted to 8-bit RGB (alpha dropped, composed over
/// black). Throws InputError naming the path when it is missing or not a valid PNG.
Image ReadPng(const std::string& path);

/// Reverses the row order in place (OpenGL reads pixels bottom row first).
void FlipRows(Image& image);

/// The image shrunk by an integer factor, each pixel the mean of a factor x factor block
/// (a thumbnail for contact sheets). Throws InputError for a factor < 1.
Image Downscale(const Image& image, int factor);

/// Images laid out left to right, top to bottom, `columns` per row, on a `gap`-pixel dark
/// background. All must have the same size; throws InputError otherwise or when empty.
Image Tile(const std::vector<Image>& images, int columns, int gap = 4);

}  // namespace jist
