// libFuzzer target scene: the scene reader (JSON, raycert::read_scene) and the rays reader
// (CSV, raycert::RayReader) on arbitrary bytes.
// Input: split at the first NUL byte, the scene before it and the rays after it; without
// a NUL, the whole input goes to both readers. The scene is read as `raycert trace` reads
// it (convex polyhedra checked by exact::check_nonempty), under the name "fuzz.json", so
// a mesh's relative "obj" path is looked up in the working directory (run the target
// where no large or endless file, e.g. a FIFO, can be reached by a short relative path).
// Oracle:
//   - either reader may only throw raycert::InputError; any other exception escapes and
//     is a finding, as is a crash or undefined behaviour;
//   - every row RayReader returns passes raycert::validate (its documented promise);
//   - when both parse, each of the first max_scene_rays rays is traced through the scene:
//     trace_first in certified equals exact (same object, prim, and bit for bit t, point
//     and degenerate flag, outputs t|point), and trace_first, trace_all run in every tier
//     without crashing.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "oracle.h"
#include "raycert/exact/scene.h"
#include "raycert/scene/scene_io.h"

namespace {

constexpr std::size_t max_scene_rays = 4;

std::optional<raycert::Scene> read_scene_or_nothing(std::string_view text) {
  std::istringstream in{std::string(text)};
  try {
    return raycert::exact::read_scene(in, "fuzz.json");
  } catch (const raycert::InputError&) {
    return std::nullopt;
  }
}

std::vector<raycert::Ray> read_rays(std::string_view text) {
  std::vector<raycert::Ray> rays;
  std::istringstream in{std::string(text)};
  try {
    raycert::RayReader reader(in, "fuzz.csv");
    raycert::RayRow row;
    while (reader.next(row)) {
      try {
        raycert::validate(row.ray);
      } catch (const raycert::InputError& e) {
        std::fprintf(stderr, "RayReader returned an invalid ray at line %ld: %s\n", row.line, e.what());
        __builtin_trap();
      }
      rays.push_back(row.ray);
    }
  } catch (const raycert::InputError&) {
    // a bad row ends the file; the rows before it stay
  }
  return rays;
}

void trace(const raycert::Scene& scene, const raycert::Ray& r) {
  using namespace raycert;
  const Query first{Mode::first, out::t | out::point};
  for (const Tier tier : {Tier::fast, Tier::robust}) {
    (void)trace_first(scene, r, first, tier);
    (void)trace_all(scene, r, Query{Mode::all, out::t}, tier);
  }
  (void)trace_all(scene, r, Query{Mode::all, out::t}, Tier::certified);
  (void)trace_all(scene, r, Query{Mode::all, out::t}, Tier::exact);
  const std::optional<SceneHit> c = trace_first(scene, r, first, Tier::certified);
  const std::optional<SceneHit> e = trace_first(scene, r, first, Tier::exact);
  const std::optional<Hit> ch = c ? std::optional<Hit>(c->hit) : std::nullopt;
  const std::optional<Hit> eh = e ? std::optional<Hit>(e->hit) : std::nullopt;
  const char* what = fuzz::detail::difference(ch, eh, first);
  if (!what && c && (c->object != e->object || c->prim != e->prim)) what = "object or prim";
  if (!what) return;
  if (c) std::fprintf(stderr, "certified: object %zu prim %ld\n", c->object, c->prim);
  if (e) std::fprintf(stderr, "exact: object %zu prim %ld\n", e->object, e->prim);
  const std::size_t shown = c ? c->object : e->object;
  fuzz::detail::report(scene.objects[shown], r, first, ch, eh, what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string_view scene_text = all.substr(0, nul);
  const std::string_view rays_text = nul == std::string_view::npos ? all : all.substr(nul + 1);

  const std::optional<raycert::Scene> scene = read_scene_or_nothing(scene_text);
  const std::vector<raycert::Ray> rays = read_rays(rays_text);
  if (!scene) return 0;
  for (std::size_t i = 0; i < rays.size() && i < max_scene_rays; ++i) trace(*scene, rays[i]);
  return 0;
}
