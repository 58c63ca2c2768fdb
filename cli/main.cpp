// The raycert command (docs/formats.md).
//   raycert trace --scene S --rays R --tier fast|robust|certified|exact
//                 [--mode first|any|all] [--outputs t,point,normal,uv] [--out FILE]
//                 [--normals inverse-transpose|surface-vectors] [--threads N]
//   raycert demo [--seed N] [--rays N]
//   raycert fuzz [--seed N] [--rays N] [--threads N] [--shard i/N] [--family F]… [--generator G]…
//                [--tiers fast,robust,certified] [--plugin lib.so] [--out-dir DIR] [--worst K]
//   raycert validate --scene S --rays R --hits H [--hits-format csv|embree]
//                    [--precision float32|float64] [--against seen|given] [--tol-ulp N]
//                    [--tol-angle DEG] [--tol-uv X] [--normal-sign oriented|any] [--threads N]
//                    [--worst K] [--repro FILE] --out verdicts.csv
//   raycert render --scene S --out img.png [--tier T] [--error-map] [--camera ex,ey,ez,tx,ty,tz,fov]
//                  [--up x,y,z] [--size WxH] [--threads N] [--quiet]
//   raycert costs [--quick] [--out docs/ACCURACY.md] [--pictures docs/pictures] [--family F]…
//   raycert replay FILE… [--plugin lib.so] [--regress]
//   raycert merge FILE… [--out merged.json]
// Exit codes: 0 success; 1 the run worked and found disagreements (validate: a verdict
// that is not an agreement, or hits rows of no ray; fuzz: certified or the
// plug-in against exact; replay: different metrics, or a failed regression); 2 bad usage
// or bad input, with the message on stderr.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "demo.h"
#include "fuzz_cmd.h"
#include "costs_cmd.h"
#include "render_cmd.h"
#include "validate_cmd.h"
#include "raycert/core/error.h"
#include "raycert/exact/scene.h"
#include "raycert/exact/trace.h"
#include "raycert/intersect/implicit_stats.h"
#include "raycert/scene/output_file.h"
#include "raycert/scene/scene_io.h"

namespace {

constexpr int exit_ok = 0;
constexpr int exit_bad_input = 2;

struct TraceOptions {
  std::string scene, rays, tier, mode = "first", outputs = "t", out, normals = "inverse-transpose";
  int threads = 0;
};


int run_trace(const TraceOptions& opt) {
  // Usage first, so that a typo fails before any file is read.
  const raycert::Tier tier = raycert::parse_tier(opt.tier);
  raycert::Query q{raycert::parse_mode(opt.mode), raycert::parse_outputs(opt.outputs)};
  if (opt.normals == "surface-vectors") q.normal_map = raycert::NormalMap::surface_vectors;
  else if (opt.normals != "inverse-transpose")
    throw raycert::InputError("--normals", "unknown '" + opt.normals + "' (inverse-transpose, surface-vectors)");
  if (q.mode == raycert::Mode::all && (q.outputs & ~raycert::out::t) != 0)
    throw raycert::InputError("--outputs", "mode all writes events (ray,k,t,object,prim,kind): only 't' applies");

  // The output is refused if it is an input, and written through a temporary file.
  raycert::OutputFile out_file(opt.out.empty() ? "-" : opt.out, {opt.scene, opt.rays}, "--out");
  std::ostream* out = &out_file.stream();

  const raycert::Scene scene = raycert::exact::read_scene_file(opt.scene);  // JSON, or a mesh file (OBJ, OFF, PLY, STL)

  // DESIGN.md: a torus with minor > major is allowed but flagged as self-intersecting
  for (const raycert::Object& o : scene.objects)
    if (const auto* t = std::get_if<raycert::Torus>(&o.shape); t && t->self_intersecting())
      std::cerr << "raycert: note: object '" << o.id
                << "' is a spindle torus (minor > major): it passes through itself, and its solid is the set "
                   "where the quartic is ≤ 0 (the lens where the tube overlaps itself is outside)\n";

  // nor may it be a file the scene reads (a mesh file)
  raycert::refuse_output_equal_to_input(opt.out, scene.files, "--out");
  std::ifstream rays_file = raycert::open_input(opt.rays);

  raycert::RayReader reader(rays_file, opt.rays);
  raycert::RayRow row;
  raycert::certified::Stats stats;
  long long rays = 0, fell_back = 0;
  auto count_fallback = [&](long long before) {
    ++rays;
    if (stats.fallbacks > before) ++fell_back;
  };

  if (q.mode == raycert::Mode::all) {
    raycert::EventsWriter w(*out);
    while (reader.next(row)) {
      const long long before = stats.fallbacks;
      const auto ev = raycert::trace_all(scene, row.ray, q, tier, &stats);
      for (const auto& [object, inside] : ev.inside_at_tmin) w.write_inside(row.id, scene.objects[object].id, inside);
      long k = 0;
      for (const auto& e : ev.events) w.write(row.id, k++, e.hit.t, scene.objects[e.object].id, e.kind, e.prim);
      count_fallback(before);
    }
  } else {
    // chunks of rays through the batch entry point, on --threads threads; written in order
    raycert::HitsWriter w(*out, q.outputs);
    constexpr std::size_t chunk = 1 << 16;
    std::vector<std::string> ids;
    std::vector<raycert::Ray> batch;
    std::vector<std::optional<raycert::SceneHit>> hits;
    std::vector<std::uint8_t> fell;
    for (bool more = true; more;) {
      ids.clear();
      batch.clear();
      while (batch.size() < chunk && (more = reader.next(row))) {
        ids.push_back(row.id);
        batch.push_back(row.ray);
      }
      hits.resize(batch.size());
      fell.resize(batch.size());
      raycert::trace_first_batch(scene, batch, q, tier, hits, opt.threads, &stats, fell);
      for (std::size_t i = 0; i < batch.size(); ++i) {
        if (const auto& h = hits[i]) w.write_hit(ids[i], h->hit, scene.objects[h->object].id, h->prim);
        else w.write_miss(ids[i]);
        ++rays;
        fell_back += fell[i];
      }
    }
  }
  out_file.commit();
  if (tier == raycert::Tier::certified)
    std::cerr << "certified: " << fell_back << " of " << rays << " rays fell back to exact\n";
  if (const long n = raycert::implicit_work_limit_hits(); n > 0)
    std::cerr << "raycert: note: the implicit surfaces' root search reached its work limit (" << raycert::implicit_work_limit
              << " interval evaluations per ray) " << n
              << " times; those answers are undecided (hit 'u', event kind 'undecided')\n";
  return exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  // an interrupted run leaves no partial output behind
  raycert::remove_temporaries_on_signals();
  CLI::App app{"raycert: ray-primitive intersection with certified answers", "raycert"};
  app.require_subcommand(1);
  // usage errors start with "raycert:" like every other error
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("raycert: ") + e.what() + "\nRun with --help for more information.\n";
  });
  // a seed is digits only, below 2^64: no sign, no exponent, no wrap-around
  const CLI::Validator seed_check(
      [](std::string& s) -> std::string {
        if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
          return "expected a whole number 0 … 18446744073709551615, got '" + s + "'";
        if (s.size() == 20 && s > "18446744073709551615") return "above 2^64 − 1: '" + s + "'";
        return {};
      },
      "SEED");

  TraceOptions trace;
  CLI::App* trace_cmd = app.add_subcommand("trace", "Intersect every ray of a rays CSV with a scene");
  trace_cmd->add_option("--scene", trace.scene, "Scene file (JSON), or a mesh file (.obj, .off, .ply, .stl)")->required();
  trace_cmd->add_option("--rays", trace.rays, "Rays file (CSV: ray,ox,oy,oz,dx,dy,dz,tmin,tmax)")->required();
  trace_cmd->add_option("--tier", trace.tier, "fast, robust, certified or exact")->required();
  trace_cmd->add_option("--mode", trace.mode, "first (nearest hit), any (occlusion) or all (events)")
      ->capture_default_str();
  trace_cmd->add_option("--outputs", trace.outputs, "Comma-separated: t, point, normal, uv")->capture_default_str();
  trace_cmd->add_option("--out", trace.out, "Output file (default: standard output)");
  trace_cmd->add_option("--threads", trace.threads, "Worker threads for modes first and any (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));
  trace_cmd->add_option("--normals", trace.normals,
                        "A transformed object's normal to world space: inverse-transpose ((M^-1)^T n) or "
                        "surface-vectors (M nu x M nv)")
      ->capture_default_str();

  raycert::cli::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand("demo", "Trace a built-in scene with hard rays in every tier");
  demo_cmd->add_option("--seed", demo.seed, "Random seed (a whole number, 0 … 2^64 − 1)")
      ->capture_default_str()
      ->check(seed_check);
  demo_cmd->add_option("--rays", demo.rays_per_set, "Rays per set")
      ->capture_default_str()
      ->check(CLI::Range(1L, std::numeric_limits<long>::max()));

  raycert::cli::FuzzOptions fz;
  CLI::App* fuzz_cmd = app.add_subcommand("fuzz", "A precision-fuzzing campaign: every family and generator, each tier against exact");
  fuzz_cmd->add_option("--seed", fz.seed, "Campaign seed (a whole number, 0 … 2^64 − 1)")
      ->capture_default_str()
      ->check(seed_check);
  fuzz_cmd->add_option("--rays", fz.rays, "Rays per family and generator")
      ->capture_default_str()
      ->check(CLI::Range(1L, std::numeric_limits<long>::max()));
  fuzz_cmd->add_option("--threads", fz.threads, "Worker threads (0: all cores)")->capture_default_str()->check(CLI::Range(0, 4096));
  fuzz_cmd->add_option("--shard", fz.shard, "This machine's share i/N of the campaign")->capture_default_str();
  fuzz_cmd->add_option("--family", fz.families, "Only these families (repeatable; default: all)");
  fuzz_cmd->add_option("--generator", fz.generators, "Only these generators (repeatable; default: all)");
  fuzz_cmd->add_option("--tiers", fz.tiers, "Our tiers to judge (comma-separated)")->capture_default_str();
  fuzz_cmd->add_option("--plugin", fz.plugin, "A shared library implementing src/raycert/plugin.h, judged too");
  fuzz_cmd->add_option("--out-dir", fz.out_dir, "Where results.json, repro.jsonl and summary.md go")->capture_default_str();
  fuzz_cmd->add_option("--worst", fz.worst, "Reproducers kept per family, generator and subject")->capture_default_str()->check(CLI::Range(0, 1000000));
  fuzz_cmd->add_flag("--quiet", fz.quiet, "No progress line on stderr");

  raycert::cli::ValidateOptions va;
  CLI::App* validate_cmd =
      app.add_subcommand("validate", "Judge another tracer's first hits ray by ray against the exact answer");
  validate_cmd->add_option("--scene", va.scene, "Scene file (JSON), or a mesh file (.obj, .off, .ply, .stl)")->required();
  validate_cmd->add_option("--rays", va.rays, "Rays file (CSV: ray,ox,oy,oz,dx,dy,dz,tmin,tmax)")->required();
  validate_cmd->add_option("--hits", va.hits, "The other tracer's hits: a hits CSV, or binary records (--hits-format embree)")
      ->required();
  validate_cmd->add_option("--hits-format", va.hits_format,
                           "csv, or embree: RTCRayHit records (float32) or their float64 twin, in the rays' order")
      ->capture_default_str();
  validate_cmd->add_option("--precision", va.precision, "The tracer's precision: float32 or float64")->capture_default_str();
  validate_cmd->add_option("--against", va.against,
                           "seen: exact answers for the inputs rounded to --precision; given: for the inputs as written")
      ->capture_default_str();
  validate_cmd->add_option("--tol-ulp", va.tol_ulp, "Tolerance on t and the point, in ulps of --precision")
      ->capture_default_str();
  validate_cmd->add_option("--tol-angle", va.tol_angle, "Tolerance on the normal, in degrees (default: 1024 ε radians)");
  validate_cmd->add_option("--tol-uv", va.tol_uv, "Tolerance on u and v (default: 1024 ε)");
  validate_cmd->add_option("--normal-sign", va.normal_sign,
                           "oriented: the normal must point as the shape's (outward, by winding); any: up to sign")
      ->capture_default_str();
  validate_cmd->add_option("--threads", va.threads, "Worker threads (0: all cores)")->capture_default_str()->check(CLI::Range(0, 4096));
  validate_cmd->add_option("--worst", va.worst, "Worst rays shown and kept as reproducers")->capture_default_str()->check(CLI::Range(0, 1000000));
  validate_cmd->add_option("--repro", va.repro, "The reproducers file (default: beside --out, NAME.repro.jsonl)");
  validate_cmd->add_option("--out", va.out, "The verdicts CSV (one row per ray; - for standard output)")->required();

  raycert::cli::RenderOptions rn;
  CLI::App* render_cmd = app.add_subcommand("render", "A picture of a scene, or the heat map of a tier's error in t against exact");
  render_cmd->add_option("--scene", rn.scene, "Scene file (JSON), or a mesh file (.obj, .off, .ply, .stl)")->required();
  render_cmd->add_option("--out", rn.out, "The picture, NAME.png (NAME.svg, NAME.dat and NAME.gp are written beside it)")
      ->required();
  render_cmd->add_option("--tier", rn.tier, "fast, robust, certified or exact")->capture_default_str();
  render_cmd->add_flag("--error-map", rn.error_map, "Bits of error of the tier's t against exact per pixel; misclassified pixels marked");
  render_cmd->add_option("--camera", rn.camera, "Eye, target and vertical field of view: ex,ey,ez,tx,ty,tz,fov (default: framing the scene)");
  render_cmd->add_option("--up", rn.up, "The camera's up direction")->capture_default_str();
  render_cmd->add_option("--size", rn.size, "Width x height in pixels")->capture_default_str();
  render_cmd->add_option("--threads", rn.threads, "Worker threads (0: all cores)")->capture_default_str()->check(CLI::Range(0, 4096));
  render_cmd->add_flag("--quiet", rn.quiet, "No progress line on stderr");

  raycert::cli::CostsOptions co;
  CLI::App* costs_cmd = app.add_subcommand("costs", "What accuracy costs: ns per ray and error per primitive and tier, the table and its plot");
  costs_cmd->add_flag("--quick", co.quick, "Short versions of the timings and the accuracy campaign");
  costs_cmd->add_option("--out", co.out, "The Markdown table")->capture_default_str();
  costs_cmd->add_option("--pictures", co.pictures, "Where the Pareto plot goes")->capture_default_str();
  costs_cmd->add_option("--family", co.families, "Only these families (repeatable; default: all)");
  costs_cmd->add_option("--threads", co.threads, "Threads of the accuracy campaign (timing is on one)")->capture_default_str()->check(CLI::Range(0, 4096));
  costs_cmd->add_flag("--quiet", co.quiet, "No progress on stderr");

  raycert::cli::ReplayOptions rp;
  CLI::App* replay_cmd = app.add_subcommand("replay", "Re-run reproducer files (JSON lines) against exact");
  replay_cmd->add_option("files", rp.files, "Reproducer files")->required();
  replay_cmd->add_option("--plugin", rp.plugin, "The plug-in the reproducers name");
  replay_cmd->add_flag("--regress", rp.regress, "Check the regression contract: certified equals exact, robust within its bound");

  raycert::cli::MergeOptions mg;
  CLI::App* merge_cmd = app.add_subcommand("merge", "Combine the results.json of shards into one");
  merge_cmd->add_option("files", mg.files, "results.json files")->required();
  merge_cmd->add_option("--out", mg.out, "The merged results.json")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "ParseError" with exit code 0; everything else is bad usage.
    return app.exit(e) == 0 ? exit_ok : exit_bad_input;
  }

  try {
    if (*trace_cmd) return run_trace(trace);
    if (*demo_cmd) return raycert::cli::run_demo(demo);
    if (*fuzz_cmd) return raycert::cli::run_fuzz(fz);
    if (*validate_cmd) return raycert::cli::run_validate(va);
    if (*render_cmd) return raycert::cli::run_render(rn);
    if (*costs_cmd) {
      std::string cmd = "raycert";
      for (int i = 1; i < argc; ++i) cmd += std::string(" ") + argv[i];
      return raycert::cli::run_costs(co, cmd);
    }
    if (*replay_cmd) return raycert::cli::run_replay(rp);
    if (*merge_cmd) return raycert::cli::run_merge(mg);
  } catch (const raycert::InputError& e) {
    std::cerr << "raycert: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "raycert: out of memory\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "raycert: error: " << e.what() << '\n';
    return exit_bad_input;
  }
  return exit_bad_input;
}
