// raycert render (docs/pictures.md). One primary ray per pixel from a pinhole camera.
//   picture    the tier's first hit with its normal, each object its own colour, lit from
//              the eye (a headlight: brightness 0.25 + 0.75·|n·d|);
//   --error-map  the tier's t against exact's per pixel: bits of error log2(1 + ulp) on a
//              colour scale, pixels the tier misclassified (a hit where exact misses, or
//              the reverse) in magenta, both missing white.
// Drawn by gnuplot (fuzz/raycert/fuzz/plot.h): a title, pixel axes, a labelled colour bar;
// OUT.dat and OUT.gp are left beside OUT.png and OUT.svg.
#include "render_cmd.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "raycert/core/error.h"
#include "raycert/core/parallel.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/scene.h"
#include "raycert/exact/trace.h"
#include "raycert/fuzz/plot.h"
#include "raycert/scene/bounds.h"
#include "raycert/scene/output_file.h"
#include "raycert/scene/scene_io.h"

namespace raycert::cli {
namespace {

std::vector<double> numbers(const std::string& s, std::size_t n, const std::string& field) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string w;
  while (std::getline(ss, w, ',')) {
    double x = 0;
    if (const std::string e = read_csv_number(w, x); !e.empty()) throw InputError(field, e);
    if (!std::isfinite(x)) throw InputError(field, "not finite '" + w + "'");
    v.push_back(x);
  }
  if (v.size() != n) throw InputError(field, "expected " + std::to_string(n) + " comma-separated numbers, got " + std::to_string(v.size()));
  return v;
}

Vec3d unit(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return {v.x / l, v.y / l, v.z / l};
}

constexpr unsigned char palette[][3] = {{70, 130, 180}, {214, 96, 77}, {102, 166, 30}, {231, 171, 2},
                                        {117, 112, 179}, {27, 158, 119}, {166, 118, 29}, {231, 41, 138}};

}  // namespace

int run_render(const RenderOptions& opt) {
  const Tier tier = parse_tier(opt.tier);
  const std::filesystem::path out(opt.out);
  if (out.extension() != ".png") throw InputError("--out", "expected a .png file name, got '" + opt.out + "'");
  int w = 0, h = 0;
  if (std::sscanf(opt.size.c_str(), "%dx%d", &w, &h) != 2 || w < 2 || h < 2 || w > 8192 || h > 8192)
    throw InputError("--size", "expected WxH, 2 … 8192 each, got '" + opt.size + "'");
  const std::vector<double> up_v = numbers(opt.up, 3, "--up");
  const Vec3d up{up_v[0], up_v[1], up_v[2]};
  const std::filesystem::path dir = out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path();
  const std::string name = out.stem().string();
  // the files written: none may be an input
  std::vector<std::string> written;
  for (const char* ext : {".png", ".svg", ".dat", ".gp"}) written.push_back((dir / (name + ext)).string());
  for (const std::string& f : written) refuse_output_equal_to_input(f, {opt.scene}, "--out");
  const Scene scene = exact::read_scene_file(opt.scene);
  for (const std::string& f : written) refuse_output_equal_to_input(f, scene.files, "--out");

  // the camera: given, or framing the bounded objects from (1, −1.6, 0.9)
  Vec3d eye, target;
  double fov = 40;
  if (!opt.camera.empty()) {
    const std::vector<double> c = numbers(opt.camera, 7, "--camera");
    eye = {c[0], c[1], c[2]};
    target = {c[3], c[4], c[5]};
    fov = c[6];
    if (!(fov > 0 && fov < 180)) throw InputError("--camera", "the field of view must lie in (0°, 180°)");
  } else {
    Vec3d lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (const Object& o : scene.objects)
      if (const auto b = world_bounds(o); b && std::isfinite(b->lo.x + b->hi.x + b->lo.y + b->hi.y + b->lo.z + b->hi.z))
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], b->lo[k]), hi[k] = std::max(hi[k], b->hi[k]);
    if (!std::isfinite(lo.x)) lo = {-1, -1, -1}, hi = {1, 1, 1};  // nothing bounded: look at the origin
    target = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
    const Vec3d half{(hi.x - lo.x) / 2, (hi.y - lo.y) / 2, (hi.z - lo.z) / 2};
    const double radius = std::max(std::sqrt(dot(half, half)), 1e-300);
    const Vec3d from = unit(Vec3d{1, -1.6, 0.9});
    const double dist = radius / std::tan(fov / 2 * M_PI / 180) * 0.95;
    eye = {target.x + from.x * dist, target.y + from.y * dist, target.z + from.z * dist};
  }
  const Vec3d view{target.x - eye.x, target.y - eye.y, target.z - eye.z};
  if (!(dot(view, view) > 0) || !std::isfinite(dot(view, view)))
    throw InputError("--camera", "the eye and the target must be distinct (and not too far apart to subtract)");
  const Vec3d f = unit(view);
  Vec3d r = cross(f, up);
  if (!(dot(r, r) > 0)) throw InputError("--up", "parallel to the viewing direction");
  r = unit(r);
  const Vec3d u = cross(r, f);
  const double th = std::tan(fov / 2 * M_PI / 180), aspect = double(w) / double(h);
  const auto ray_at = [&](int i, int j) {
    const double x = (2 * (i + 0.5) / w - 1) * th * aspect, y = (1 - 2 * (j + 0.5) / h) * th;
    return Ray{eye, {f.x + x * r.x + y * u.x, f.y + x * r.y + y * u.y, f.z + x * r.z + y * u.z}, 0, INFINITY};
  };

  // one value per pixel: shade (rgb) or the error (bits; −1 misclassified; NaN both miss)
  std::vector<std::array<unsigned char, 3>> rgb(std::size_t(w) * std::size_t(h));
  std::vector<double> bits(std::size_t(w) * std::size_t(h), std::nan(""));
  std::atomic<int> next_row{0}, rows_done{0};
  std::atomic<long long> fell{0};
  std::mutex progress;
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, int(std::thread::hardware_concurrency()));
  const auto work = [&] {
    certified::Stats st;
    for (int j; (j = next_row.fetch_add(1)) < h;) {
      for (int i = 0; i < w; ++i) {
        const Ray ray = ray_at(i, j);
        const std::size_t k = std::size_t(j) * std::size_t(w) + std::size_t(i);
        if (opt.error_map) {
          const auto a = trace_first(scene, ray, Query{}, tier, &st);
          const auto e = trace_first(scene, ray, Query{}, Tier::exact);
          if (a.has_value() != e.has_value()) bits[k] = -1;
          else if (a) bits[k] = bits_of_error(a->hit.t, e->hit.t);
        } else {
          const auto a = trace_first(scene, ray, Query{Mode::first, out::normal}, tier, &st);
          if (!a) {
            rgb[k] = {246, 246, 250};
            continue;
          }
          const Vec3d d = unit(ray.dir);
          const Vec3d n = a->hit.normal;
          const double lit = 0.25 + 0.75 * std::min(1.0, std::abs(dot(n, d)) / std::max(1e-300, std::sqrt(dot(n, n))));
          const auto& c = palette[a->object % std::size(palette)];
          for (int q = 0; q < 3; ++q) rgb[k][std::size_t(q)] = static_cast<unsigned char>(std::lround(c[q] * lit));
        }
      }
      const int done = ++rows_done;
      if (!opt.quiet && (done % std::max(1, h / 20) == 0 || done == h)) {
        std::lock_guard<std::mutex> lock(progress);
        std::cerr << "\rrender: " << done << " of " << h << " rows" << std::flush;
      }
    }
    fell += st.fallbacks;
  };
  try {
    run_on_threads(threads, [&](int) {
      try {
        work();
      } catch (...) {
        next_row = h;  // the others stop at their next row
        throw;
      }
    });
  } catch (...) {
    if (!opt.quiet) std::cerr << "\n";
    throw;
  }
  if (!opt.quiet) std::cerr << "\n";

  fuzz::Plot p;
  p.dir = dir;
  p.name = name;
  p.width = std::clamp(w + 220, 480, 2400);
  p.height = std::clamp(h + 120, 360, 2000);
  std::ostringstream data;
  const std::string scene_name = std::filesystem::path(opt.scene).filename().string();
  const auto short_num = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", x);
    return std::string(b);
  };
  const std::string camera_text = "eye (" + short_num(eye.x) + ", " + short_num(eye.y) + ", " + short_num(eye.z) +
                                  "), target (" + short_num(target.x) + ", " + short_num(target.y) + ", " +
                                  short_num(target.z) + "), field of view " + short_num(fov) + "°";
  if (opt.error_map) {
    long long wrong = 0, judged = 0;
    double worst = 0;
    data << "# pixel column, row, bits of error of t (" << tier_name(tier)
         << " against exact; -1: misclassified; nan: both miss)\n";
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const double b = bits[std::size_t(j) * std::size_t(w) + std::size_t(i)];
        wrong += b == -1;
        judged += b >= 0;
        if (b > worst) worst = b;
        data << i << ' ' << j << ' ' << (std::isnan(b) ? "nan" : format_double(b)) << "\n";
      }
      data << "\n";
    }
    const double top = std::max(1.0, std::ceil(worst));
    const std::string dat = fuzz::gp_quote(name + ".dat");
    p.what = "the error of " + std::string(tier_name(tier)) + "'s t against exact per pixel, " + scene_name;
    p.commands = "set title " +
                 fuzz::gp_lines({std::string(tier_name(tier)) + "'s error in t against exact, per pixel — " + scene_name,
                                 std::to_string(judged) + " pixels hit by both; " + std::to_string(wrong) +
                                     " misclassified (magenta); white: both miss",
                                 "camera: " + camera_text}) +
                 "\nset xlabel 'pixel column'" +
                 "\nset ylabel 'pixel row'\n"
                 "set xrange [-0.5:" + std::to_string(w) + "-0.5]\nset yrange [" + std::to_string(h) + "-0.5:-0.5]\n"
                 "set size ratio -1\nset cbrange [0:" + format_double(top) + "]\n"
                 "set cblabel 'bits of error in t: log2(1 + ulp distance)'\n"
                 "set palette defined (0 '#c6dbef', 0.25 '#6baed6', 0.5 '#fd8d3c', 0.75 '#e31a1c', 1 '#67000d')\n"
                 "set key off\nset tics out\n"
                 "plot " + dat + " using 1:2:($3 >= 0 ? $3 : 1/0) with image, " + dat +
                 " using 1:2:(255):(0):(255):($3 < 0 ? 255 : 0) with rgbalpha";
    std::cerr << "render: " << judged << " pixels hit by both, " << wrong << " misclassified, worst " << format_double(worst)
              << " bits of error\n";
  } else {
    data << "# pixel column, row, red, green, blue\n";
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const auto& c = rgb[std::size_t(j) * std::size_t(w) + std::size_t(i)];
        data << i << ' ' << j << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << "\n";
      }
      data << "\n";
    }
    p.what = "a picture of " + scene_name + " in the " + std::string(tier_name(tier)) + " tier";
    std::string legend;
    for (std::size_t o = 0; o < scene.objects.size() && o < 8; ++o) legend += (o ? ", " : "") + scene.objects[o].id;
    p.commands = "set title " + fuzz::gp_lines({scene_name + " — the " + std::string(tier_name(tier)) + " tier, lit from the eye",
                                                "objects: " + legend + (scene.objects.size() > 8 ? ", …" : ""),
                                                "camera: " + camera_text}) +
                 "\nset xlabel 'pixel column'" +
                 "\nset ylabel 'pixel row'\n"
                 "set xrange [-0.5:" + std::to_string(w) + "-0.5]\nset yrange [" + std::to_string(h) + "-0.5:-0.5]\n"
                 "set size ratio -1\nset key off\nset tics out\n"
                 "plot " + fuzz::gp_quote(name + ".dat") + " using 1:2:3:4:5 with rgbimage";
  }
  p.data = data.str();
  const bool drawn = fuzz::draw(p);
  if (tier == Tier::certified) std::cerr << "certified: " << fell << " fallbacks to exact\n";
  if (drawn)
    std::cerr << "render: wrote " << (dir / (name + ".png")).string() << " and .svg (data and gnuplot script beside them)\n";
  else
    std::cerr << "render: no gnuplot on PATH (install gnuplot-nox): wrote " << (dir / (name + ".dat")).string() << " and "
              << (dir / (name + ".gp")).string() << "; run the script in its folder to draw them\n";
  return 0;
}

}  // namespace raycert::cli
