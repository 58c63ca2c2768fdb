#include "raycert/fuzz/report.h"

#include "raycert/scene/json_lines_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <cstdio>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "raycert/core/error.h"
#include "raycert/exact/scene.h"
#include "raycert/scene/scene_io.h"

#ifndef RAYCERT_COMPILER
#define RAYCERT_COMPILER "unknown"
#endif
#ifndef RAYCERT_FLAGS
#define RAYCERT_FLAGS ""
#endif
#ifndef RAYCERT_VERSION
#define RAYCERT_VERSION "0"
#endif

namespace raycert::fuzz {
namespace {

using nlohmann::json;

template <class H>
json histogram_json(const H& h) {
  json bins = json::array();
  for (int b = 0; b < H::bins; ++b)
    if (h.count[std::size_t(b)]) bins.push_back({b, h.count[std::size_t(b)]});
  return {{"n", h.n}, {"max", h.max}, {"p50", h.percentile(0.5)}, {"p99", h.percentile(0.99)},
          {"p99.9", h.percentile(0.999)}, {"bins", bins}};
}

[[noreturn]] void bad(const std::string& file, const std::string& field, const std::string& msg) {
  throw InputError(file + ": " + field, msg);
}

// Every number read is range-checked: a count is a JSON integer ≥ 0 (not -1, not 2.5, not
// a string), so that nothing wraps to 2^64 − 3.
const json& member(const json& j, const std::string& key, const std::string& file, const std::string& field) {
  if (!j.is_object()) bad(file, field, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) bad(file, field + (field.empty() ? "" : ".") + key, "missing");
  return *it;
}
std::uint64_t count_of(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_number_unsigned()) bad(file, field, "expected a whole number ≥ 0, got " + j.dump());
  return j.get<std::uint64_t>();
}
double seconds_of(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_number() || !(j.get<double>() >= 0)) bad(file, field, "expected a number ≥ 0, got " + j.dump());
  return j.get<double>();
}
std::string text_of(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_string()) bad(file, field, "expected a string, got " + j.dump());
  return j.get<std::string>();
}

template <class H>
H histogram_from(const json& j, const std::string& file, const std::string& field) {
  H h;
  if (!j.is_object() || !j.contains("bins") || !j.contains("n") || !j.contains("max")) bad(file, field, "expected a histogram");
  const json& bins = j.at("bins");
  if (!bins.is_array()) bad(file, field + ".bins", "expected [bin, count] pairs");
  std::uint64_t sum = 0;
  for (const auto& b : bins) {
    if (!b.is_array() || b.size() != 2) bad(file, field + ".bins", "expected [bin, count] pairs");
    const std::uint64_t bin = count_of(b[0], file, field + ".bins");
    if (bin >= std::uint64_t(H::bins)) bad(file, field + ".bins", "bin " + std::to_string(bin) + " out of range");
    const std::uint64_t c = count_of(b[1], file, field + ".bins");
    if (c > ~std::uint64_t(0) - sum) bad(file, field + ".bins", "counts overflow");
    h.count[std::size_t(bin)] = c;
    sum += c;
  }
  h.n = count_of(j.at("n"), file, field + ".n");
  if (h.n != sum) bad(file, field + ".n", std::to_string(h.n) + " is not the sum of the bins' counts (" + std::to_string(sum) + ")");
  if constexpr (std::is_same_v<decltype(h.max), double>) h.max = seconds_of(j.at("max"), file, field + ".max");
  else h.max = count_of(j.at("max"), file, field + ".max");
  return h;
}

std::string key_of(const RunStats& r) { return r.family + "\x1f" + r.subject + "\x1f" + r.generator; }

double read_hex(const json& j, const std::string& file, const std::string& field) {
  if (j.is_number()) return j.get<double>();
  if (!j.is_string()) bad(file, field, "expected a number (a hexfloat string)");
  const std::string s = j.get<std::string>();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') bad(file, field, "not a number '" + s + "'");
  return v;
}

}  // namespace

BuildInfo build_info() { return {RAYCERT_VERSION, build_commit(), RAYCERT_COMPILER, RAYCERT_FLAGS}; }

void write_results_json(const Results& r, std::ostream& out) {
  const BuildInfo b = build_info();
  json j;
  j["raycert_fuzz"] = 1;
  j["version"] = r.version.empty() ? b.version : r.version;
  j["commit"] = b.commit;
  j["compiler"] = b.compiler;
  j["flags"] = b.flags;
  j["seed"] = r.options.seed;
  j["rays_per_generator"] = r.options.rays;
  j["shard"] = std::to_string(r.options.shard) + "/" + std::to_string(r.options.shards);
  json counts;
  std::array<std::uint64_t, class_count> total{};
  for (const RunStats& s : r.runs)
    for (int c = 0; c < class_count; ++c) total[std::size_t(c)] += s.classes[std::size_t(c)];
  for (int c = 0; c < class_count; ++c) counts[class_name(RayClass(c))] = total[std::size_t(c)];
  j["counts"] = counts;
  json runs = json::array();
  for (const RunStats& s : r.runs) {
    json cl;
    for (int c = 0; c < class_count; ++c) cl[class_name(RayClass(c))] = s.classes[std::size_t(c)];
    runs.push_back({{"family", s.family},
                    {"subject", s.subject},
                    {"generator", s.generator},
                    {"rays", s.rays},
                    {"classes", cl},
                    {"degenerate_agree", s.degenerate_agree},
                    {"fallbacks", s.fallbacks},
                    {"seconds", s.seconds},
                    {"t_ulp", histogram_json(s.t_ulp)},
                    {"point_ulp", histogram_json(s.point_ulp)},
                    {"point_distance", histogram_json(s.point_distance)},
                    {"normal_angle", histogram_json(s.normal_angle)},
                    {"uv_error", histogram_json(s.uv_error)}});
  }
  j["runs"] = runs;
  out << j.dump(1) << "\n";
}

Results read_results_json(std::istream& in, const std::string& file) {
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    bad(file, "(file)", std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("raycert_fuzz")) bad(file, "raycert_fuzz", "missing: not a raycert fuzz results file?");
  if (j.at("raycert_fuzz") != 1) bad(file, "raycert_fuzz", "unsupported version");
  Results r;
  r.source = file;
  try {
    r.version = text_of(member(j, "version", file, ""), file, "version");
    r.options.seed = count_of(member(j, "seed", file, ""), file, "seed");
    const std::uint64_t rays = count_of(member(j, "rays_per_generator", file, ""), file, "rays_per_generator");
    if (rays == 0 || rays > std::uint64_t(std::numeric_limits<long>::max()))
      bad(file, "rays_per_generator", "out of range: " + std::to_string(rays));
    r.options.rays = long(rays);
    parse_shard(text_of(member(j, "shard", file, ""), file, "shard"), r.options.shard, r.options.shards, file + ": shard");
    const json& runs = member(j, "runs", file, "");
    if (!runs.is_array()) bad(file, "runs", "expected an array");
    std::array<std::uint64_t, class_count> total{};
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const json& x = runs[i];
      const std::string f = "runs[" + std::to_string(i) + "]";
      RunStats s;
      s.family = text_of(member(x, "family", file, f), file, f + ".family");
      s.subject = text_of(member(x, "subject", file, f), file, f + ".subject");
      s.generator = text_of(member(x, "generator", file, f), file, f + ".generator");
      s.rays = count_of(member(x, "rays", file, f), file, f + ".rays");
      const json& classes = member(x, "classes", file, f);
      std::uint64_t sum = 0;
      for (int c = 0; c < class_count; ++c) {
        const std::string name = class_name(RayClass(c));
        // (results written before the class `undecided` existed have none)
        if (RayClass(c) == RayClass::undecided && classes.is_object() && !classes.contains(name)) continue;
        s.classes[std::size_t(c)] = count_of(member(classes, name, file, f + ".classes"), file, f + ".classes." + name);
        sum += s.classes[std::size_t(c)];
        total[std::size_t(c)] += s.classes[std::size_t(c)];
      }
      if (sum != s.rays) bad(file, f + ".classes", "they add up to " + std::to_string(sum) + ", not to rays = " + std::to_string(s.rays));
      s.degenerate_agree = count_of(member(x, "degenerate_agree", file, f), file, f + ".degenerate_agree");
      if (s.degenerate_agree > s.classes[std::size_t(RayClass::degenerate)])
        bad(file, f + ".degenerate_agree", "more than the degenerate rays");
      s.fallbacks = count_of(member(x, "fallbacks", file, f), file, f + ".fallbacks");
      s.seconds = seconds_of(member(x, "seconds", file, f), file, f + ".seconds");
      s.t_ulp = histogram_from<UlpHistogram>(member(x, "t_ulp", file, f), file, f + ".t_ulp");
      s.point_ulp = histogram_from<UlpHistogram>(member(x, "point_ulp", file, f), file, f + ".point_ulp");
      s.point_distance = histogram_from<LogHistogram>(member(x, "point_distance", file, f), file, f + ".point_distance");
      s.normal_angle = histogram_from<LogHistogram>(member(x, "normal_angle", file, f), file, f + ".normal_angle");
      s.uv_error = histogram_from<LogHistogram>(member(x, "uv_error", file, f), file, f + ".uv_error");
      for (const auto* h : {&s.t_ulp.n, &s.point_ulp.n, &s.point_distance.n, &s.normal_angle.n, &s.uv_error.n})
        if (*h > s.rays) bad(file, f, "a histogram holds more rays than the run");
      r.runs.push_back(s);
    }
    // the totals must be the runs' sums
    const json& counts = member(j, "counts", file, "");
    for (int c = 0; c < class_count; ++c) {
      const std::string name = class_name(RayClass(c));
      if (RayClass(c) == RayClass::undecided && counts.is_object() && !counts.contains(name) && total[std::size_t(c)] == 0)
        continue;
      if (count_of(member(counts, name, file, "counts"), file, "counts." + name) != total[std::size_t(c)])
        bad(file, "counts." + name, "is not the sum of the runs' " + name);
    }
  } catch (const json::exception& e) {
    bad(file, "(field)", std::string("malformed: ") + e.what());
  }
  return r;
}

Results merge(const std::vector<Results>& parts) {
  if (parts.empty()) throw InputError("merge", "no results to merge");
  auto name = [&](std::size_t p) { return parts[p].source.empty() ? "part " + std::to_string(p + 1) : parts[p].source; };
  const Results& first = parts.front();
  auto keys = [](const Results& r) {
    std::vector<std::string> k;
    for (const RunStats& s : r.runs) k.push_back(key_of(s));
    std::sort(k.begin(), k.end());
    return k;
  };
  const std::vector<std::string> first_keys = keys(first);
  // the parts must be the shards 0 … N−1 of one campaign, each once
  std::vector<std::size_t> holder(std::size_t(first.options.shards), parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Results& r = parts[p];
    const std::string against = " differs from " + name(0) + "'s";
    if (r.version != first.version) throw InputError(name(p) + ": version", "'" + r.version + "'" + against);
    if (r.options.seed != first.options.seed) throw InputError(name(p) + ": seed", std::to_string(r.options.seed) + against);
    if (r.options.rays != first.options.rays)
      throw InputError(name(p) + ": rays_per_generator", std::to_string(r.options.rays) + against);
    if (r.options.shards != first.options.shards)
      throw InputError(name(p) + ": shard", "a share of " + std::to_string(r.options.shards) + " shards, but " + name(0) +
                                                " is one of " + std::to_string(first.options.shards));
    if (keys(r) != first_keys)
      throw InputError(name(p) + ": runs", "its families, generators or subjects differ from " + name(0) + "'s");
    std::size_t& h = holder[std::size_t(r.options.shard)];
    if (h != parts.size())
      throw InputError(name(p) + ": shard", "shard " + std::to_string(r.options.shard) + "/" +
                                                std::to_string(r.options.shards) + " is also " + name(h));
    h = p;
  }
  for (std::size_t i = 0; i < holder.size(); ++i)
    if (holder[i] == parts.size())
      throw InputError("merge", "shard " + std::to_string(i) + "/" + std::to_string(first.options.shards) +
                                    " is missing: give all " + std::to_string(first.options.shards) + " shards");
  Results out;
  out.options = first.options;
  out.options.shard = 0;
  out.options.shards = 1;
  out.version = first.version;
  std::map<std::string, std::size_t> index;
  for (const Results& r : parts)
    for (const RunStats& s : r.runs) {
      const auto [it, fresh] = index.emplace(key_of(s), out.runs.size());
      if (fresh) out.runs.push_back(s);
      else out.runs[it->second].merge(s);
    }
  return out;
}

void write_summary(const Results& r, std::ostream& out) {
  char line[512];
  out << "# raycert fuzz — seed " << r.options.seed << ", " << r.options.rays << " rays per family and generator";
  if (r.options.shards > 1) out << ", shard " << r.options.shard << "/" << r.options.shards;
  out << "\n\nEach ray is judged against `exact`. `degenerate`: exactly on an edge, vertex or tangent, or lying in the "
         "surface (in brackets: how many of them the subject classified as exact did). `undecided`: exact's answer, or the "
         "subject's, is an unresolved root of an implicit surface (counted apart, never as agreement). ulp: distance of `t` from "
         "exact's correctly rounded `t` where both hit.\n\n";
  out << "| family | generator | subject | rays | agree | false hit | false miss | wrong roots | wrong first | nan/inf | "
         "error | degenerate | undecided | rejected | p50 ulp | p99 ulp | p99.9 ulp | max ulp | max bits | max point ulp | max point distance | "
         "max normal angle | fallbacks | ns/ray |\n";
  out << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const RunStats& s : r.runs) {
    auto c = [&](RayClass k) { return (unsigned long long)s.classes[std::size_t(k)]; };
    const double judged = double(s.judged());
    std::snprintf(line, sizeof line,
                  "| %s | %s | %s | %llu | %llu | %llu | %llu | %llu | %llu | %llu | %llu | %llu (%llu) | %llu | %llu | %llu | "
                  "%llu | %llu | %llu | %.1f | %llu | %.2g | %.2g | %s | %.0f |\n",
                  s.family.c_str(), s.generator.c_str(), s.subject.c_str(), (unsigned long long)s.rays, c(RayClass::agree),
                  c(RayClass::false_hit), c(RayClass::false_miss), c(RayClass::wrong_root_count),
                  c(RayClass::wrong_first_root), c(RayClass::nan_inf), c(RayClass::error), c(RayClass::degenerate),
                  (unsigned long long)s.degenerate_agree, c(RayClass::undecided), c(RayClass::rejected),
                  (unsigned long long)s.t_ulp.percentile(0.5), (unsigned long long)s.t_ulp.percentile(0.99),
                  (unsigned long long)s.t_ulp.percentile(0.999), (unsigned long long)s.t_ulp.max,
                  std::log2(1.0 + double(s.t_ulp.max)), (unsigned long long)s.point_ulp.max, s.point_distance.max,
                  s.normal_angle.max,
                  s.subject == "certified" ? std::to_string(s.fallbacks).c_str() : "",
                  judged > 0 ? 1e9 * s.seconds / judged : 0.0);
    out << line;
  }
}

void write_compact_summary(const Results& r, std::ostream& out) {
  // every generator of a family together, in the campaign's order
  std::vector<RunStats> rows;
  for (const RunStats& s : r.runs) {
    auto it = std::find_if(rows.begin(), rows.end(),
                           [&](const RunStats& x) { return x.family == s.family && x.subject == s.subject; });
    if (it == rows.end()) {
      rows.push_back(s);
      rows.back().generator = "all";
    } else {
      it->merge(s);
    }
  }
  out << "raycert fuzz — seed " << r.options.seed << ", " << r.options.rays
      << " rays per family and generator, each judged against exact (every generator of a family in one row; "
         "summary.md has each generator and every column)\n\n";
  out << "| family | tier | rays | wrong | degenerate (as exact) | p99 ulp | max ulp | ns/ray | fallbacks |\n";
  out << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  char line[512];
  for (const RunStats& s : rows) {
    const auto deg = (unsigned long long)s.classes[std::size_t(RayClass::degenerate)];
    const double judged = double(s.judged());
    std::string fb;
    if (s.subject == "certified") {
      char b[32];
      std::snprintf(b, sizeof b, "%.2g%%", judged > 0 ? 100.0 * double(s.fallbacks) / judged : 0.0);
      fb = b;
    }
    std::snprintf(line, sizeof line, "| %s | %s | %llu | %llu | %llu (%llu) | %llu | %llu | %.0f | %s |\n", s.family.c_str(),
                  s.subject.c_str(), (unsigned long long)s.rays, (unsigned long long)s.disagreements(), deg,
                  (unsigned long long)s.degenerate_agree, (unsigned long long)s.t_ulp.percentile(0.99),
                  (unsigned long long)s.t_ulp.max, judged > 0 ? 1e9 * s.seconds / judged : 0.0, fb.c_str());
    out << line;
  }
}

void write_reproducers(const Results& r, std::ostream& out) {
  for (const Worst& w : r.worst) {
    json j;
    j["family"] = w.family;
    j["generator"] = w.generator;
    j["subject"] = w.subject;
    j["class"] = class_name(w.verdict.cls);
    j["t_ulp"] = w.verdict.t_ulp;
    j["point_ulp"] = w.verdict.point_ulp;
    std::string ray = "{\"origin\": [" + hexfloat(w.ray.origin.x) + ", " + hexfloat(w.ray.origin.y) + ", " +
                      hexfloat(w.ray.origin.z) + "], \"dir\": [" + hexfloat(w.ray.dir.x) + ", " + hexfloat(w.ray.dir.y) +
                      ", " + hexfloat(w.ray.dir.z) + "], \"tmin\": " + hexfloat(w.ray.tmin) +
                      ", \"tmax\": " + hexfloat(w.ray.tmax) + "}";
    std::string s = j.dump();
    s.pop_back();  // the closing brace: the object and the ray follow, as written by scene_io
    out << s << ", \"object\": " << object_json(w.object) << ", \"ray\": " << ray << "}\n";
  }
}

std::vector<Reproducer> read_reproducers(std::istream& in, const std::string& file) {
  std::vector<Reproducer> out;
  detail::for_each_json_line(in, file, [&](const json& j, const std::string& where, long line_no) {
    Reproducer r;
    r.line = line_no;
    try {
      r.family = j.value("family", "");
      r.generator = j.value("generator", "");
      r.subject = j.at("subject").get<std::string>();
      const auto cls = parse_class(j.at("class").get<std::string>());
      if (!cls) throw InputError(where + ": class", "unknown class '" + j.at("class").get<std::string>() + "'");
      r.cls = *cls;
      r.t_ulp = j.value("t_ulp", std::uint64_t(0));
      r.point_ulp = j.value("point_ulp", std::uint64_t(0));
      const json& ray = j.at("ray");
      for (int i = 0; i < 3; ++i) {
        r.ray.origin[i] = read_hex(ray.at("origin").at(std::size_t(i)), where, "ray.origin[" + std::to_string(i) + "]");
        r.ray.dir[i] = read_hex(ray.at("dir").at(std::size_t(i)), where, "ray.dir[" + std::to_string(i) + "]");
      }
      r.ray.tmin = read_hex(ray.at("tmin"), where, "ray.tmin");
      r.ray.tmax = read_hex(ray.at("tmax"), where, "ray.tmax");
      // the object through the scene reader: every check a scene file gets
      std::istringstream scene("{\"raycert_scene\": 1, \"objects\": [" + j.at("object").dump() + "]}");
      r.object = exact::read_scene(scene, where + " object").objects.at(0);
    } catch (const json::exception& e) {
      throw InputError(where, std::string("malformed reproducer: ") + e.what());
    }
    out.push_back(std::move(r));
  });
  return out;
}

}  // namespace raycert::fuzz
