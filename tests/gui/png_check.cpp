// Checks a screenshot: `png_check size F W H` (exact size and not blank) or
// `png_check differ A B X0 Y0 X1 Y1 MIN_FRACTION` (that share of the region's pixels changed).
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

namespace {

struct Image {
  int w = 0, h = 0;
  unsigned char* px = nullptr;
  explicit Image(const char* path) {
    int n = 0;
    px = stbi_load(path, &w, &h, &n, 4);
    if (!px) {
      std::fprintf(stderr, "png_check: %s: cannot read PNG\n", path);
      std::exit(1);
    }
  }
  ~Image() { stbi_image_free(px); }
  const unsigned char* at(int x, int y) const { return px + (static_cast<long>(y) * w + x) * 4; }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "size" && argc == 5) {
    Image img(argv[2]);
    const int w = std::atoi(argv[3]), h = std::atoi(argv[4]);
    if (img.w != w || img.h != h) {
      std::fprintf(stderr, "png_check: %s is %dx%d, expected %dx%d\n", argv[2], img.w, img.h, w, h);
      return 1;
    }
    // Not blank: many colours and a real spread of brightness.
    std::set<unsigned> colours;
    double sum = 0, sum2 = 0;
    for (int y = 0; y < img.h; y += 2) {
      for (int x = 0; x < img.w; x += 2) {
        const unsigned char* p = img.at(x, y);
        colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
        const double l = 0.3 * p[0] + 0.59 * p[1] + 0.11 * p[2];
        sum += l;
        sum2 += l * l;
      }
    }
    const double n = (img.w / 2.0) * (img.h / 2.0);
    const double sd = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
    std::printf("%s: %dx%d, %zu colours, luminance sd %.1f\n", argv[2], img.w, img.h,
                colours.size(), sd);
    if (colours.size() < 100 || sd < 10) {
      std::fprintf(stderr, "png_check: %s looks blank\n", argv[2]);
      return 1;
    }
    return 0;
  }
  if (mode == "differ" && argc == 9) {
    Image a(argv[2]), b(argv[3]);
    const int x0 = std::atoi(argv[4]), y0 = std::atoi(argv[5]), x1 = std::atoi(argv[6]),
              y1 = std::atoi(argv[7]);
    const double min_fraction = std::atof(argv[8]);
    if (a.w != b.w || a.h != b.h || x1 > a.w || y1 > a.h || x0 >= x1 || y0 >= y1) {
      std::fprintf(stderr, "png_check: sizes or region do not fit\n");
      return 1;
    }
    long changed = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const unsigned char *p = a.at(x, y), *q = b.at(x, y);
        if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) ++changed;
      }
    }
    const double fraction =
        static_cast<double>(changed) / ((x1 - x0) * static_cast<double>(y1 - y0));
    std::printf("region %d,%d-%d,%d: %.2f %% of pixels changed (at least %.2f %% expected)\n", x0,
                y0, x1, y1, 100 * fraction, 100 * min_fraction);
    return fraction >= min_fraction ? 0 : 1;
  }
  if (mode == "count" && argc == 11) {
    // Pixels within TOL (sum of channel differences) of colour R G B inside a region.
    Image img(argv[2]);
    const int x0 = std::atoi(argv[3]), y0 = std::atoi(argv[4]), x1 = std::atoi(argv[5]),
              y1 = std::atoi(argv[6]);
    const int r = std::atoi(argv[7]), g = std::atoi(argv[8]), b = std::atoi(argv[9]);
    const long min_count = std::atol(argv[10]);
    if (x1 > img.w || y1 > img.h || x0 >= x1 || y0 >= y1) {
      std::fprintf(stderr, "png_check: region does not fit\n");
      return 1;
    }
    long count = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const unsigned char* p = img.at(x, y);
        if (std::abs(p[0] - r) + std::abs(p[1] - g) + std::abs(p[2] - b) <= 60) ++count;
      }
    }
    std::printf("region %d,%d-%d,%d: %ld pixels near (%d, %d, %d), at least %ld expected\n", x0, y0,
                x1, y1, count, r, g, b, min_count);
    return count >= min_count ? 0 : 1;
  }
  std::fprintf(stderr,
               "usage: png_check size F W H | png_check differ A B X0 Y0 X1 Y1 MIN_FRACTION | "
               "png_check count F X0 Y0 X1 Y1 R G B MIN_COUNT\n");
  return 2;
}
