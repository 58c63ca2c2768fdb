// raycert costs (docs/pictures.md): per family of the fuzzer's catalogue (each primitive,
// and its transformed, far and scaled variants),
//   time     ns per ray of each tier's first hit asking for t only, on the family's
//            uniform rays (and on the subset exact hits: "hits only"), one thread, the
//            median of several repeats, and the ratio to fast from the same run;
//   accuracy a campaign over every generator of the family, judged against exact: p99 and
//            max ulp of t, the share of rays misclassified, certified's fallback rate;
// then the targets of "what accuracy costs" (robust ≤ 2× fast on uniform rays and ≤ 3× on
// hits, certified ≤ 1.5× robust and ≤ 3× on hits, fallbacks below 1 in 10^3 on uniform,
// far-origin and log-scale rays), each met or missed with its ratio. Writes the Markdown
// table (--out, docs/ACCURACY.md by default) and a Pareto plot per family (time against
// error) to --pictures. --quick runs short versions.
#include "costs_cmd.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "raycert/core/error.h"
#include "raycert/exact/peers.h"
#include "raycert/exact/trace.h"
#include "raycert/fuzz/campaign.h"
#include "raycert/fuzz/plot.h"
#include "raycert/fuzz/report.h"
#include "raycert/scene/output_file.h"
#include "raycert/sets/families.h"
#ifdef RAYCERT_WITH_EMBREE
#include "embree_peer.h"
#endif

namespace raycert::cli {
namespace {

constexpr Tier timed_tiers[] = {Tier::fast, Tier::robust, Tier::certified, Tier::exact};

struct Timing {
  double ns_uniform = NAN, ns_hits = NAN;
};

struct Row {
  std::string family;
  std::map<Tier, Timing> time;
  std::map<std::string, Timing> peer_time;  // by peer name, where the peer supports the family
  std::map<std::string, fuzz::RunStats> acc;   // by subject, every generator merged
  std::map<std::string, fuzz::RunStats> gens;  // certified by generator (fallback targets)
  long uniform_rays = 0, hit_rays = 0;
};

// CGAL's own intersections, judged and timed beside our tiers (raycert/exact/peers.h)
constexpr peers::Cgal cgal_peers[] = {peers::Cgal::epick, peers::Cgal::epeck};

fuzz::Subject peer_subject(peers::Cgal k) {
  fuzz::Subject s;
  s.name = peers::peer_name(k);
  s.call = [k](const Object& o, const Ray& r, Query) { return peers::first_hit(k, o, r); };
  s.supports = [](const Object& o) { return peers::supports(o); };
  return s;
}

// Every peer subject of the campaign: CGAL's kernels and, when built with it, Embree's two
// scene modes (cli/embree_peer.h); their colours in the Pareto plot follow this order.
std::vector<fuzz::Subject> peer_subjects() {
  std::vector<fuzz::Subject> v;
  for (peers::Cgal k : cgal_peers) v.push_back(peer_subject(k));
#ifdef RAYCERT_WITH_EMBREE
  for (bool robust : {false, true}) {
    fuzz::Subject s;
    s.name = embree_peer::name(robust);
    s.call = [robust](const Object& o, const Ray& r, Query) { return embree_peer::first_hit(o, r, robust); };
    s.supports = [](const Object& o) { return embree_peer::supports(o); };
    v.push_back(s);
  }
#endif
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// ns per call of hit(i) over the items, the median of `repeats` passes (NaN for none).
template <class Call>
double median_ns(const std::vector<std::size_t>& items, int repeats, Call&& hit) {
  if (items.empty()) return NAN;
  std::vector<double> runs;
  long sink = 0;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i : items) sink += hit(i);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    runs.push_back(1e9 * sec / double(items.size()));
  }
  if (sink < 0) std::cerr << "";  // keep the calls
  return median(runs);
}

// ns per ray of tier t over the items (t only, first hit), each run of items at one object
// through intersect_batch, as trace, validate and the fuzzer call it; the median of
// `repeats` passes.
double time_tier(const sets::ObjectSet& s, const std::vector<std::size_t>& items, Tier t, int repeats) {
  if (items.empty()) return NAN;
  struct Run {
    const Object* object;
    std::vector<Ray> rays;
  };
  std::vector<Run> runs;
  for (std::size_t i : items) {
    const Object* o = &s.objects[s.items[i].object];
    if (runs.empty() || runs.back().object != o) runs.push_back({o, {}});
    runs.back().rays.push_back(s.items[i].ray);
  }
  std::vector<std::optional<Hit>> hits;
  std::vector<double> passes;
  long sink = 0;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const Run& r : runs) {
      hits.resize(r.rays.size());
      certified::Stats st;
      intersect_batch(*r.object, r.rays, Query{}, t, hits, &st);
      sink += hits.front().has_value();
    }
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    passes.push_back(1e9 * sec / double(items.size()));
  }
  if (sink < 0) std::cerr << "";  // keep the calls
  return median(passes);
}

double time_peer(const sets::ObjectSet& s, const std::vector<std::size_t>& items, peers::Cgal k, int repeats) {
  std::vector<std::size_t> ok;
  for (std::size_t i : items)
    if (peers::supports(s.objects[s.items[i].object])) ok.push_back(i);
  if (ok.empty() || ok.size() < items.size()) return NAN;  // the family is not (all) the peer's
  return median_ns(ok, repeats,
                   [&](std::size_t i) { return peers::first_hit(k, s.objects[s.items[i].object], s.items[i].ray).has_value(); });
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string fmt(double x, const char* f = "%.0f") {
  if (std::isnan(x)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

std::string ratio(double a, double b) { return std::isnan(a) || std::isnan(b) || b <= 0 ? "–" : fmt(a / b, "%.1f×"); }

std::string share(std::uint64_t n, std::uint64_t of) {
  if (of == 0) return "–";
  if (n == 0) return "0";
  char b[64];
  std::snprintf(b, sizeof b, "%.2g%%", 100.0 * double(n) / double(of));
  return b;
}

}  // namespace

int run_costs(const CostsOptions& opt, const std::string& command_line) {
  const long acc_rays = opt.quick ? 200 : 2000, time_rays = opt.quick ? 1000 : 4000, exact_rays = opt.quick ? 100 : 400;
  const int repeats = opt.quick ? 3 : 5;
  const auto& fams = sets::families();
  std::vector<const sets::Family*> chosen;
  for (const sets::Family& f : fams)
    if (opt.families.empty() || std::find(opt.families.begin(), opt.families.end(), f.name) != opt.families.end())
      chosen.push_back(&f);
  for (const std::string& want : opt.families)
    if (std::none_of(fams.begin(), fams.end(), [&](const sets::Family& f) { return f.name == want; }))
      throw InputError("--family", "unknown family '" + want + "'");
  if (chosen.empty()) throw InputError("--family", "no family to measure");
  // the outputs are refused before the work when they cannot be written
  std::filesystem::create_directories(opt.pictures);
  OutputFile md_file(opt.out, {}, "--out");

  std::vector<Row> rows;
  for (const sets::Family* f : chosen) {
    Row row;
    row.family = f->name;
    const sets::Generator* uni = &f->generators.front();
    for (const sets::Generator& g : f->generators)
      if (g.name == "uniform") uni = &g;
    const sets::ObjectSet s = uni->make(0x5eed, time_rays);
    // every valid ray; those exact hits (certified's classification is exact's); exact's
    // share: the first exact_rays of each
    std::vector<std::size_t> all, hits, few, few_hits;
    for (std::size_t i = 0; i < s.items.size(); ++i) {
      try {
        validate(s.items[i].ray);
      } catch (const InputError&) {
        continue;
      }
      all.push_back(i);
      const bool hit = intersect(s.objects[s.items[i].object], s.items[i].ray, Query{}, Tier::certified).has_value();
      if (hit) hits.push_back(i);
      if (long(few.size()) < exact_rays) {
        few.push_back(i);
        if (hit) few_hits.push_back(i);
      }
    }
    row.uniform_rays = long(all.size());
    row.hit_rays = long(hits.size());
    for (Tier t : timed_tiers) {
      const bool ex = t == Tier::exact;
      row.time[t] = {time_tier(s, ex ? few : all, t, ex ? 1 : repeats), time_tier(s, ex ? few_hits : hits, t, ex ? 1 : repeats)};
    }
    for (peers::Cgal k : cgal_peers) {
      const Timing tm{time_peer(s, all, k, repeats), time_peer(s, hits, k, repeats)};
      if (!std::isnan(tm.ns_uniform)) row.peer_time[peers::peer_name(k)] = tm;
    }
#ifdef RAYCERT_WITH_EMBREE
    for (bool robust : {false, true}) {
      const Timing tm{embree_peer::time_ns(s, all, robust, repeats), embree_peer::time_ns(s, hits, robust, repeats)};
      if (!std::isnan(tm.ns_uniform)) row.peer_time[embree_peer::name(robust)] = tm;
    }
#endif
    if (!opt.quiet) std::cerr << "\rcosts: timed " << f->name << "                " << std::flush;
    rows.push_back(std::move(row));
  }
  if (!opt.quiet) std::cerr << "\n";

  // the accuracy campaign, every generator of each family
  fuzz::Options fo;
  fo.rays = acc_rays;
  fo.threads = opt.threads;
  fo.progress = !opt.quiet;
  fo.worst = 0;
  for (const sets::Family* f : chosen) fo.families.push_back(f->name);
  std::vector<fuzz::Subject> subjects{fuzz::tier_subject(Tier::fast), fuzz::tier_subject(Tier::robust),
                                      fuzz::tier_subject(Tier::certified)};
  const std::vector<fuzz::Subject> peer_list = peer_subjects();
  subjects.insert(subjects.end(), peer_list.begin(), peer_list.end());
  const fuzz::Results res = fuzz::run_campaign(fo, subjects);
  for (const fuzz::RunStats& s : res.runs) {
    Row* row = nullptr;
    for (Row& r : rows)
      if (r.family == s.family) row = &r;
    if (!row || s.rays == 0) continue;  // a peer on a family it does not support
    auto [it, fresh] = row->acc.try_emplace(s.subject, s);
    if (!fresh) it->second.merge(s);
    if (s.subject == "certified") row->gens[s.generator] = s;
  }

  // the table
  const fuzz::BuildInfo b = fuzz::build_info();
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const std::filesystem::path out_dir = std::filesystem::path(opt.out).parent_path();
  const std::string pareto_link =
      std::filesystem::path(std::filesystem::proximate(std::filesystem::path(opt.pictures) / "costs-pareto.png",
                                                       out_dir.empty() ? std::filesystem::path(".") : out_dir))
          .generic_string();
  std::ostringstream md;
  md << "# What accuracy costs\n\n"
     << "Written by `" << command_line << "` on " << date << ": raycert " << b.version << " (" << b.commit << "), "
     << b.compiler << ", on " << cpu_model() << " (" << std::thread::hardware_concurrency() << " threads). Every number "
     << "below is one this run printed.\n\n"
     << "- **ns/ray**: first hit, `t` only, one thread, the median of " << repeats << " passes over the family's uniform "
     << "rays (" << time_rays << " drawn; exact on the first " << exact_rays << ", one pass); **hits**: the same on the rays "
     << "exact hits. Each run of rays at one object (16 in a row) goes through the batch entry point `intersect_batch`. "
     << "**×**: the ratio to fast in this run.\n"
     << "- **p99 / max ulp**: of `t` against exact's correctly rounded `t`, over every generator of the family ("
     << acc_rays << " rays each: uniform, grazing, tangent, far-origin, through edges and vertices, … as the family has "
     << "them), where both hit. **wrong**: rays classified otherwise than exact (false hits and misses, wrong root "
     << "counts, exactly degenerate rays whose hit or miss differs). **fallbacks**: certified's rays sent to exact.\n"
     << "- **cgal_epick, cgal_epeck**: CGAL's `intersection` of a `Ray_3` with a `Triangle_3`, `Plane_3` or "
     << "`Iso_cuboid_3` in its Epick and Epeck kernels, `t` from the returned point as a CGAL user computes it "
     << "(raycert/exact/peers.h), on the untransformed triangles, planes and boxes; judged by the same campaign.\n"
#ifdef RAYCERT_WITH_EMBREE
     << "- **embree_default, embree_robust**: Embree " << embree_peer::version() << "'s `rtcIntersect1` in its default and "
     << "robust scene modes (Debian's libembree-dev) on the untransformed triangles and meshes, each object's scene "
     << "built before the clock starts; Embree holds float vertices and traces float rays, so the inputs are rounded "
     << "to float as a renderer's are, and its `t` is judged against exact on the doubles like every other row "
     << "(`raycert validate --precision float32` judges it against its own float inputs instead); a ray Embree refuses "
     << "(a component beyond 1.844·10^18 in float, or a negative tnear: its own preconditions) counts as wrong.\n"
#endif
     << "- The Pareto plot per family: [" << pareto_link << "](" << pareto_link << ").\n\n";
  md << "| family | tier | ns/ray | × fast | ns/ray hits | × fast | p99 ulp | max ulp | wrong | fallbacks |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    for (Tier t : timed_tiers) {
      const Timing& tm = r.time.at(t);
      md << "| " << r.family << " | " << tier_name(t) << " | " << fmt(tm.ns_uniform) << " | "
         << ratio(tm.ns_uniform, r.time.at(Tier::fast).ns_uniform) << " | " << fmt(tm.ns_hits) << " | "
         << ratio(tm.ns_hits, r.time.at(Tier::fast).ns_hits) << " | ";
      if (const auto it = r.acc.find(tier_name(t)); it != r.acc.end()) {
        const fuzz::RunStats& s = it->second;
        const std::uint64_t judged = s.judged();
        md << s.t_ulp.percentile(0.99) << " | " << s.t_ulp.max << " | " << share(s.disagreements(), judged) << " | "
           << (t == Tier::certified ? share(s.fallbacks, judged) : "") << " |\n";
      } else {
        md << "0 | 0 | 0 |  |\n";  // exact is the reference
      }
    }
    for (const auto& [name, tm] : r.peer_time) {
      md << "| " << r.family << " | " << name << " | " << fmt(tm.ns_uniform) << " | "
         << ratio(tm.ns_uniform, r.time.at(Tier::fast).ns_uniform) << " | " << fmt(tm.ns_hits) << " | "
         << ratio(tm.ns_hits, r.time.at(Tier::fast).ns_hits) << " | ";
      if (const auto it = r.acc.find(name); it != r.acc.end()) {
        const fuzz::RunStats& st = it->second;
        const std::uint64_t judged = st.judged();
        md << st.t_ulp.percentile(0.99) << " | " << st.t_ulp.max << " | " << share(st.disagreements(), judged) << " |  |\n";
      } else {
        md << "– | – | – |  |\n";
      }
    }
  }
  // the targets
  md << "\n## Targets\n\n"
     << "| family | robust ÷ fast, uniform (≤ 2) | hits (≤ 3) | certified ÷ robust, uniform (≤ 1.5) | hits (≤ 3) | "
        "certified fallbacks on uniform, far-origin, log-scales (< 0.1%) | exact rays/s (planar ≥ 10^5, quadrics ≥ 10^4) |\n"
        "|---|---|---|---|---|---|---|\n";
  int met = 0, missed = 0;
  const auto judge = [&](double a, double b, double limit) {
    if (std::isnan(a) || std::isnan(b) || b <= 0) return std::string("–");
    const bool ok = a / b <= limit;
    (ok ? met : missed) += 1;
    return fmt(a / b, "%.1f×") + (ok ? " met" : " **missed**");
  };
  for (const Row& r : rows) {
    const auto& fa = r.time.at(Tier::fast);
    const auto& ro = r.time.at(Tier::robust);
    const auto& ce = r.time.at(Tier::certified);
    std::string fb;
    for (const char* g : {"uniform", "far-origin", "log-scales"}) {
      const auto it = r.gens.find(g);
      if (it == r.gens.end()) continue;
      const std::uint64_t judged = it->second.judged();
      const bool ok = judged == 0 || double(it->second.fallbacks) < 1e-3 * double(judged);
      (ok ? met : missed) += 1;
      fb += std::string(fb.empty() ? "" : ", ") + g + " " + share(it->second.fallbacks, judged) + (ok ? "" : " **missed**");
    }
    // exact's speed target by kind of family: planar shapes and quadrics
    static const std::vector<std::string> planar = {"plane", "parallelogram", "triangle", "parallel_planes",
                                                    "convex_polyhedron", "box", "polygon"};
    static const std::vector<std::string> quadric = {"sphere", "ellipsoid", "hyperboloid", "cylinder", "cone"};
    std::string ex;
    const double ex_rate = 1e9 / r.time.at(Tier::exact).ns_uniform;
    const double want = std::find(planar.begin(), planar.end(), r.family) != planar.end()     ? 1e5
                        : std::find(quadric.begin(), quadric.end(), r.family) != quadric.end() ? 1e4
                                                                                               : 0;
    if (want > 0 && std::isfinite(ex_rate)) {
      const bool ok = ex_rate >= want;
      (ok ? met : missed) += 1;
      ex = fmt(ex_rate, "%.3g") + (ok ? " met" : " **missed**");
    } else if (std::isfinite(ex_rate)) {
      ex = fmt(ex_rate, "%.3g");
    }
    md << "| " << r.family << " | " << judge(ro.ns_uniform, fa.ns_uniform, 2) << " | " << judge(ro.ns_hits, fa.ns_hits, 3)
       << " | " << judge(ce.ns_uniform, ro.ns_uniform, 1.5) << " | " << judge(ce.ns_hits, ro.ns_hits, 3) << " | " << fb
       << " | " << ex << " |\n";
  }
  // the certified triangle's correctly rounded hit against CGAL's, on hits
  for (const Row& r : rows) {
    if (r.family != "triangle") continue;
    const auto ep = r.peer_time.find("cgal_epeck"), ei = r.peer_time.find("cgal_epick");
    if (ep == r.peer_time.end() || ei == r.peer_time.end()) continue;
    const double ce = r.time.at(Tier::certified).ns_hits;
    const bool faster = ce < ep->second.ns_hits, within = ce <= 4 * ei->second.ns_hits;
    (faster ? met : missed) += 1;
    (within ? met : missed) += 1;
    md << "\nThe certified triangle's hit with a correctly rounded `t`, on hits: " << fmt(ce) << " ns against CGAL Epeck's "
       << "`intersection` " << fmt(ep->second.ns_hits) << " ns (faster: " << (faster ? "met" : "**missed**") << ", "
       << ratio(ce, ep->second.ns_hits) << ") and Epick's " << fmt(ei->second.ns_hits) << " ns (within 4×: "
       << (within ? "met" : "**missed**") << ", " << ratio(ce, ei->second.ns_hits) << ").\n";
  }
  md << "\n" << met << " targets met, " << missed << " missed.\n";

  // the Pareto plot: one panel per family, ns/ray (log) against max bits of error
  std::ostringstream data;
  data << "# per family (one block each): tier index (0 fast, 1 robust, 2 certified, 3 exact), ns per ray on uniform "
          "rays, max bits of error of t (log2(1 + max ulp)), misclassified share (%)\n";
  for (const Row& r : rows) {
    data << "# " << r.family << "\n";
    int k = 0;
    for (Tier t : timed_tiers) {
      double bits = 0, wrong = 0;
      if (const auto it = r.acc.find(tier_name(t)); it != r.acc.end()) {
        bits = std::log2(1.0 + double(it->second.t_ulp.max));
        const std::uint64_t judged = it->second.judged();
        wrong = judged ? 100.0 * double(it->second.disagreements()) / double(judged) : 0;
      }
      data << k++ << ' ' << fmt(r.time.at(t).ns_uniform, "%.6g") << ' ' << bits << ' ' << wrong << "\n";
    }
    for (std::size_t pk = 0; pk < peer_list.size(); ++pk) {
      const auto pt = r.peer_time.find(peer_list[pk].name);
      const auto pa = r.acc.find(peer_list[pk].name);
      if (pt == r.peer_time.end() || pa == r.acc.end()) continue;
      const std::uint64_t judged = pa->second.judged();
      data << 4 + pk << ' ' << fmt(pt->second.ns_uniform, "%.6g") << ' ' << std::log2(1.0 + double(pa->second.t_ulp.max))
           << ' ' << (judged ? 100.0 * double(pa->second.disagreements()) / double(judged) : 0) << "\n";
    }
    data << "\n\n";
  }
  const int n = int(rows.size()), cols = std::min(n, 4), prow = (n + cols - 1) / cols;
  fuzz::Plot p;
  p.dir = opt.pictures;
  p.name = "costs-pareto";
  p.what = "what accuracy costs: ns per ray against the largest error in t, per family and tier";
  p.data = data.str();
  p.width = std::max(760, 300 * cols + 40);
  p.height = 250 * prow + 130;
  std::ostringstream c;
  c << "set multiplot layout " << prow << "," << cols << " title " +
           fuzz::gp_lines({"What accuracy costs: ns per ray on uniform rays (log scale) against the largest error in t",
                           "circles: red fast, orange robust, green certified, blue exact; a black ring: some rays misclassified",
                           "squares: CGAL Epick (purple), Epeck (brown), Embree default (pink), Embree robust (grey)"}) +
           "\n"
    << "set logscale x\nset xrange [*:*]\nset yrange [-4:68]\nset ytics 0,16,64\nset grid lc rgb '#e5e5e5'\n"
    << "set xlabel 'ns per ray' offset 0,0.5\nset ylabel 'max bits of error' offset 1,0\nset key off\n"
    << "set palette defined (0 '#d62728', 1 '#ff7f0e', 2 '#2ca02c', 3 '#1f77b4', 4 '#9467bd', 5 '#8c564b', "
       "6 '#e377c2', 7 '#7f7f7f')\n"
    << "set cbrange [0:7]\nunset colorbox\n";
  for (int i = 0; i < n; ++i)
    c << "set title " << fuzz::gp_quote(rows[std::size_t(i)].family) << "\n"
      << "plot " << fuzz::gp_quote("costs-pareto.dat") << " index " << i
      << " using 2:($1 < 4 ? $3 : 1/0):1 with linespoints pt 7 ps 1.3 lc palette lw 1, '' index " << i
      << " using 2:($1 >= 4 ? $3 : 1/0):1 with points pt 5 ps 1.3 lc palette, '' index " << i
      << " using 2:($4 > 0 ? $3 : 1/0) with points pt 6 ps 2.4 lc rgb 'black'\n";
  c << "unset multiplot";
  p.commands = c.str();
  // the table first: a failing gnuplot must not lose the run
  md_file.stream() << md.str();
  md_file.commit();
  bool drawn = false;
  try {
    drawn = fuzz::draw(p);
  } catch (const InputError& e) {
    std::cerr << "raycert: the Pareto plot was not drawn: " << e.what() << "\n";
  }
  std::cout << md.str();
  std::cout << "\nwrote " << opt.out << (drawn ? " and " + (std::filesystem::path(opt.pictures) / "costs-pareto.png").string() + " (.svg)"
                                              : " (no gnuplot on PATH: the plot's data and script are in " + opt.pictures + ")")
            << "\n";
  return 0;
}

}  // namespace raycert::cli
