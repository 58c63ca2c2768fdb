#include "raycert/fuzz/plot.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <ostream>
#include <map>

#include "raycert/core/error.h"
#include "raycert/scene/output_file.h"

namespace raycert::fuzz {
namespace {

constexpr int W = 720, H = 260, left = 40, right = 10, top = 12, bottom = 28;
using RGB = std::array<unsigned char, 3>;

struct Image {
  std::vector<unsigned char> px = std::vector<unsigned char>(std::size_t(W * H * 3), 255);
  void set(int x, int y, RGB c) {
    if (x < 0 || y < 0 || x >= W || y >= H) return;
    std::copy(c.begin(), c.end(), px.begin() + std::ptrdiff_t((y * W + x) * 3));
  }
  void hline(int x0, int x1, int y, RGB c) {
    for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) set(x, y, c);
  }
  void vline(int x, int y0, int y1, RGB c) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y) set(x, y, c);
  }
};

RGB colour(const std::string& subject) {
  if (subject == "fast") return {214, 39, 40};
  if (subject == "robust") return {255, 127, 14};
  if (subject == "certified") return {44, 160, 44};
  return {31, 119, 180};
}

int x_of(int bin) { return left + int(double(bin) * (W - left - right) / UlpHistogram::bins); }

extern "C" void png_to_stream(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::ostream*>(png_get_io_ptr(png))->write(reinterpret_cast<const char*>(data), std::streamsize(n));
}
extern "C" void png_flush_stream(png_structp png) { static_cast<std::ostream*>(png_get_io_ptr(png))->flush(); }

// Through an OutputFile: a temporary file renamed into place once the picture is whole.
void save(const Image& img, const std::filesystem::path& p) {
  OutputFile file(p.string(), {}, p.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw InputError(p.string(), "libpng failed to write");
  }
  png_set_write_fn(png, &file.stream(), png_to_stream, png_flush_stream);
  png_set_IHDR(png, info, W, H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < H; ++y) png_write_row(png, img.px.data() + std::ptrdiff_t(y * W * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

}  // namespace

std::vector<std::filesystem::path> write_histogram_pngs(const Results& r, const std::filesystem::path& dir) {
  std::map<std::pair<std::string, std::string>, std::vector<const RunStats*>> groups;
  for (const RunStats& s : r.runs) groups[{s.family, s.generator}].push_back(&s);
  std::vector<std::filesystem::path> out;
  for (const auto& [key, runs] : groups) {
    bool any = false;
    for (const RunStats* s : runs) any = any || s->t_ulp.n > 0;
    if (!any) continue;
    Image img;
    const RGB grid{225, 225, 225}, axis{90, 90, 90};
    for (int k = 1; k <= 10; ++k) img.hline(left, W - right, top + (H - top - bottom) * (10 - k) / 10, grid);
    img.hline(left, W - right, H - bottom, axis);
    img.vline(left, top, H - bottom, axis);
    // ticks at 0, 1, 16, 2^8, 2^16, 2^32, 2^48, 2^64 ulp (longer for the powers 2^16k)
    for (const auto& [v, len] : {std::pair<std::uint64_t, int>{0, 4}, {1, 4}, {16, 6}, {256, 6}, {1ull << 16, 9},
                                 {1ull << 32, 9}, {1ull << 48, 9}})
      img.vline(x_of(UlpHistogram::bin_of(v)), H - bottom, H - bottom + len, axis);
    img.vline(W - right, H - bottom, H - bottom + 9, axis);
    for (const RunStats* s : runs) {
      if (s->t_ulp.n == 0) continue;
      const RGB c = colour(s->subject);
      int prev_y = H - bottom;
      std::uint64_t below = 0;
      for (int b = 0; b < UlpHistogram::bins; ++b) {
        below += s->t_ulp.count[std::size_t(b)];
        const double share = double(below) / double(s->t_ulp.n);
        const int y = H - bottom - int(share * (H - top - bottom) + 0.5);
        const int x0 = x_of(b), x1 = x_of(b + 1);
        img.vline(x0, prev_y, y, c);
        img.hline(x0, x1, y, c);
        img.hline(x0, x1, y - 1, c);
        prev_y = y;
      }
    }
    std::string name = key.first + "-" + key.second + ".png";
    for (char& ch : name)
      if (ch == ' ' || ch == '/') ch = '_';
    save(img, dir / name);
    out.push_back(dir / name);
  }
  return out;
}

}  // namespace raycert::fuzz
