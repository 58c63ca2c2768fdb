// raycert fuzz: a campaign over every family and generator (fuzz/raycert/fuzz/campaign.h),
// results.json, reproducers and the Markdown summary; replay and merge.
#include "fuzz_cmd.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gmpxx.h>

#include "raycert/core/error.h"
#include "raycert/sets/families.h"
#include "raycert/fuzz/plot.h"
#include "raycert/fuzz/plugin_loader.h"
#include "raycert/fuzz/report.h"
#include "raycert/scene/output_file.h"
#include "raycert/validate/repro.h"
#include "validate_cmd.h"

namespace raycert::cli {
namespace {

using fuzz::RayClass;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string w;
  while (std::getline(ss, w, ','))
    if (!w.empty()) out.push_back(w);
  return out;
}

// A subject that promises exact classification: certified, or a user's plug-in (whose
// disagreements are what the user came for).
bool judged_strictly(const std::string& subject) { return subject != "fast" && subject != "robust"; }


}  // namespace

int run_fuzz(const FuzzOptions& opt) {
  fuzz::Options o;
  o.seed = opt.seed;
  o.rays = opt.rays;
  o.threads = opt.threads;
  o.worst = opt.worst;
  o.progress = !opt.quiet;
  fuzz::parse_shard(opt.shard, o.shard, o.shards, "--shard");
  // families and generators by name, checked against the catalogue
  for (const std::string& f : opt.families) {
    bool known = false;
    for (const auto& fam : sets::families()) known = known || fam.name == f;
    if (!known) {
      std::string names;
      for (const auto& fam : sets::families()) names += (names.empty() ? "" : ", ") + fam.name;
      throw InputError("--family", "unknown family '" + f + "' (" + names + ")");
    }
  }
  for (const std::string& g : opt.generators) {
    bool known = false;
    for (const auto& fam : sets::families())
      for (const auto& gen : fam.generators) known = known || gen.name == g;
    if (!known) throw InputError("--generator", "unknown generator '" + g + "'");
  }
  o.families = opt.families;
  o.generators = opt.generators;
  std::vector<fuzz::Subject> subjects;
  for (const std::string& t : split(opt.tiers)) {
    const Tier tier = parse_tier(t);
    if (tier == Tier::exact) throw InputError("--tiers", "exact is the reference, not a subject");
    subjects.push_back(fuzz::tier_subject(tier));
  }
  if (!opt.plugin.empty()) subjects.push_back(fuzz::load_plugin(opt.plugin));
  if (subjects.empty()) throw InputError("--tiers", "nothing to judge");

  // the output folder is made and checked before the campaign, not after it has run
  const std::filesystem::path dir(opt.out_dir);
  prepare_output_dir(dir, "--out-dir");
  if (!opt.plugin.empty())
    for (const char* name : {"results.json", "repro.jsonl", "summary.md"})
      refuse_output_equal_to_input((dir / name).string(), {opt.plugin}, "--out-dir");

  const fuzz::Results r = fuzz::run_campaign(o, subjects);
  std::uint64_t traced = 0;
  for (const auto& s : r.runs) traced += s.rays;
  if (traced == 0)
    throw InputError(r.runs.empty() ? "--family/--generator" : "--shard",
                     r.runs.empty() ? "no generator of the families chosen is among the generators chosen: no ray was traced"
                                    : "this shard holds no ray of the campaign (more shards than blocks of 16 rays?)");

  auto write = [&](const char* name, auto&& body) {
    OutputFile f((dir / name).string(), {}, "--out-dir");
    body(f.stream());
    f.commit();
  };
  write("results.json", [&](std::ostream& f) { fuzz::write_results_json(r, f); });
  write("repro.jsonl", [&](std::ostream& f) { fuzz::write_reproducers(r, f); });
  std::ostringstream md;
  fuzz::write_summary(r, md);
  write("summary.md", [&](std::ostream& f) { f << md.str(); });
  const auto pngs = fuzz::write_histogram_plots(r, dir);
  fuzz::write_compact_summary(r, std::cout);
  std::uint64_t bad = 0;
  for (const auto& s : r.runs)
    if (judged_strictly(s.subject)) bad += s.strict_disagreements();
  std::cout << "\nwrote " << (dir / "results.json").string() << ", " << (dir / "repro.jsonl").string() << " ("
            << r.worst.size() << " worst rays), " << (dir / "summary.md").string()
            << " (every family × generator × subject, all columns) and ";
  if (fuzz::gnuplot_available())
    std::cout << pngs.size() << " plots of t's error per family and generator (PNG and SVG, with their .dat and .gp)\n";
  else
    std::cout << "the data and gnuplot scripts of the plots of t's error (no gnuplot on PATH: install gnuplot-nox, "
                 "then run each .gp in its folder)\n";
  std::cout << "disagreements of certified" << (opt.plugin.empty() ? "" : " and the plug-in") << " with exact: " << bad
            << "\n";
  return bad == 0 ? 0 : 1;
}

int run_replay(const ReplayOptions& opt) {
  std::optional<fuzz::Subject> plugin;
  if (!opt.plugin.empty()) plugin = fuzz::load_plugin(opt.plugin);
  long differ = 0, failed = 0, n = 0, validate_files = 0;
  bool validate_differ = false;
  for (const std::string& file : opt.files) {
    {  // a validation reproducer file (raycert validate's) is re-judged on its own
      auto peek = open_input(file);
      std::string first;
      while (std::getline(peek, first) && first.find_first_not_of(" \t\r") == std::string::npos) {
      }
      if (validation::is_validate_reproducer(first)) {
        ++validate_files;
        validate_differ |= replay_validate(file) != 0;
        continue;
      }
    }
    auto in = open_input(file);
    for (const fuzz::Reproducer& rep : fuzz::read_reproducers(in, file)) {
      ++n;
      const std::string where = file + ":" + std::to_string(rep.line);
      if (opt.regress) {
        // the regression contract, recomputed against exact: certified agrees exactly,
        // robust's t lies within its bound
        const fuzz::Answer c = fuzz::ask(fuzz::tier_subject(Tier::certified), rep.object, rep.ray, nullptr);
        const fuzz::RayVerdict v = fuzz::judge(rep.object, rep.ray, c);
        const bool ok_c = (v.cls == RayClass::agree && (!v.both_hit || v.t_ulp == 0)) ||
                          (v.cls == RayClass::degenerate && v.degenerate_agree && (!v.both_hit || v.t_ulp == 0)) ||
                          v.cls == RayClass::rejected;
        // robust promises a bound on t where it found the same root (not the classification,
        // and not on transformed objects: docs/guarantees.md)
        bool ok_r = true;
        if (v.cls == RayClass::agree && !rep.object.transform) {
          const fuzz::RayVerdict vr =
              fuzz::judge(rep.object, rep.ray, fuzz::ask(fuzz::tier_subject(Tier::robust), rep.object, rep.ray, nullptr));
          const auto rb = intersect(rep.object, rep.ray, Query{}, Tier::robust);
          const auto ex = intersect(rep.object, rep.ray, Query{}, Tier::exact);
          if (vr.cls == RayClass::agree && rb && ex) {
            // |t − t*| ≤ t_err, with exact's rounded t within one ulp of t*
            const double ulp = std::nextafter(std::abs(ex->t), INFINITY) - std::abs(ex->t);
            ok_r = abs(mpq_class(rb->t) - mpq_class(ex->t)) <= mpq_class(rb->t_err) + mpq_class(ulp);
          }
        }
        std::cout << where << ": " << rep.family << " " << rep.generator << ": certified " << fuzz::class_name(v.cls)
                  << " (t " << v.t_ulp << " ulp)" << (ok_r ? "" : ", robust outside its bound")
                  << (ok_c && ok_r ? "" : "  FAILED") << "\n";
        failed += !(ok_c && ok_r);
        continue;
      }
      fuzz::Subject s;
      if (plugin && rep.subject == plugin->name) s = *plugin;
      else if (rep.subject == "fast" || rep.subject == "robust" || rep.subject == "certified")
        s = fuzz::tier_subject(parse_tier(rep.subject));
      else
        throw InputError(where + ": subject", "'" + rep.subject + "' is not a tier; give its --plugin");
      if (!s.tier && s.supports && !s.supports(rep.object)) throw InputError(where, "the plug-in does not support this shape");
      const fuzz::RayVerdict v = fuzz::judge(rep.object, rep.ray, fuzz::ask(s, rep.object, rep.ray, nullptr));
      const bool same = v.cls == rep.cls && v.t_ulp == rep.t_ulp && v.point_ulp == rep.point_ulp;
      differ += !same;
      std::cout << where << ": " << rep.family << " " << rep.generator << " " << rep.subject << ": "
                << fuzz::class_name(v.cls) << ", t " << v.t_ulp << " ulp, point " << v.point_ulp << " ulp"
                << (same ? "" : std::string("  DIFFERS from the recorded ") + fuzz::class_name(rep.cls) + ", t " +
                                    std::to_string(rep.t_ulp) + " ulp, point " + std::to_string(rep.point_ulp) + " ulp")
                << "\n";
    }
  }
  if (validate_files > 0 && n == 0) return validate_differ ? 1 : 0;
  // a check that ran on nothing is an error, not a pass
  if (n == 0) throw InputError(opt.files.size() == 1 ? opt.files[0] : "replay", "no reproducer to replay (empty file?)");
  if (opt.regress) {
    std::cout << n << " reproducers, " << failed << " failed\n";
    return failed == 0 && !validate_differ ? 0 : 1;
  }
  std::cout << n << " reproducers, " << differ << " with different metrics\n";
  return differ == 0 && !validate_differ ? 0 : 1;
}

int run_merge(const MergeOptions& opt) {
  // refused if it is an input, before any input is read
  OutputFile out(opt.out, opt.files, "--out");
  std::vector<fuzz::Results> parts;
  for (const std::string& f : opt.files) {
    auto in = open_input(f);
    parts.push_back(fuzz::read_results_json(in, f));
  }
  const fuzz::Results m = fuzz::merge(parts);
  fuzz::write_results_json(m, out.stream());
  out.commit();
  fuzz::write_summary(m, std::cout);
  return 0;
}

}  // namespace raycert::cli
