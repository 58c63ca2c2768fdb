#include "raycert/fuzz/campaign.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string_view>
#include <thread>

#include <gmpxx.h>

#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/sets/families.h"

namespace raycert::fuzz {
namespace {

constexpr long block_size = 16;
constexpr Query first_query{Mode::first, out::t | out::point | out::normal | out::uv};
constexpr Query all_query{Mode::all, out::t};

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t hash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

// exact's answers for one ray, shared by every subject
struct Reference {
  bool valid = true;
  std::optional<Hit> first;
  std::vector<Event> events;
  bool degenerate = false;
};

bool valid(const Ray& r) {
  try {
    validate(r);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

Reference reference(const Object& o, const Ray& r) {
  Reference ref;
  if (!valid(r)) {
    ref.valid = false;
    return ref;
  }
  ref.first = intersect(o, r, first_query, Tier::exact);
  ref.events = crossings(o, r, all_query, Tier::exact).events;
  ref.degenerate = ref.first && (ref.first->boundary || ref.first->tangent || ref.first->degenerate);
  for (const Event& e : ref.events) ref.degenerate = ref.degenerate || e.kind == EventKind::touch;
  return ref;
}

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

RayVerdict judge_against(const Reference& ref, const Answer& a) {
  RayVerdict v;
  if (!ref.valid) {
    v.cls = RayClass::rejected;
    return v;
  }
  if (a.threw) {
    v.cls = RayClass::error;
    return v;
  }
  const auto& h = a.first;
  const auto& e = ref.first;
  // a non-finite output is a failure unless it is exact's own (a true point beyond the
  // largest double rounds to ∞)
  if (h && (!std::isfinite(h->t) || ((h->has & out::point) && !finite(h->point)))) {
    const bool exacts_own = e && ulp_distance(h->t, e->t) == 0 &&
                            (!(h->has & out::point) || ((e->has & out::point) && h->point == e->point));
    if (!exacts_own) {
      v.cls = RayClass::nan_inf;
      return v;
    }
  }
  if ((e && e->undecided) || (h && h->undecided)) {
    v.cls = RayClass::undecided;
    return v;
  }
  if (h && e) {
    v.both_hit = true;
    v.t_ulp = ulp_distance(h->t, e->t);
    if ((h->has & out::point) && (e->has & out::point))
      for (int i = 0; i < 3; ++i) v.point_ulp = std::max(v.point_ulp, ulp_distance(h->point[i], e->point[i]));
    if ((h->has & out::point) && (e->has & out::point) && (e->has & out::normal) && finite(h->point) &&
        finite(e->point) && finite(e->normal)) {  // (exact's point is ∞ when the true one is beyond the doubles)
      mpq_class d = 0;
      for (int i = 0; i < 3; ++i) d += (mpq_class(h->point[i]) - mpq_class(e->point[i])) * mpq_class(e->normal[i]);
      v.point_distance = std::abs(d.get_d());
    }
    if ((h->has & out::normal) && (e->has & out::normal))
      v.normal_angle = std::atan2(std::sqrt(dot(cross(h->normal, e->normal), cross(h->normal, e->normal))),
                                  dot(h->normal, e->normal));
    if ((h->has & out::uv) && (e->has & out::uv)) v.uv_error = std::max(std::abs(h->u - e->u), std::abs(h->v - e->v));
  }
  if (ref.degenerate) {
    v.cls = RayClass::degenerate;
    v.degenerate_agree = h.has_value() == e.has_value();
    return v;
  }
  if (h && !e) v.cls = RayClass::false_hit;
  else if (!h && e) v.cls = RayClass::false_miss;
  else if (a.events && *a.events != ref.events.size()) v.cls = RayClass::wrong_root_count;
  else if (h && ref.events.size() > 1) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < ref.events.size(); ++k)
      if (std::abs(ref.events[k].hit.t - h->t) < std::abs(ref.events[best].hit.t - h->t)) best = k;
    if (best != 0) v.cls = RayClass::wrong_first_root;
  }
  return v;
}

Answer ask_first(const Subject& s, const Object& o, const Ray& r, certified::Stats* st) {
  Answer a;
  try {
    a.first = s.tier ? intersect(o, r, first_query, *s.tier, st) : s.call(o, r, first_query);
  } catch (...) {
    a.threw = true;
  }
  return a;
}

// Our tier's first hits of a block's valid rays, each run of rays at one object through
// intersect_batch (the answers are the one-ray queries'); a run in which a ray throws is
// asked again ray by ray, so that only that ray is marked.
template <class Refs>
void ask_first_batch(Tier tier, const sets::ObjectSet& os, const Refs& refs, std::vector<Answer>& answers,
                     certified::Stats& st) {
  std::vector<Ray> rays;
  std::vector<std::size_t> at;
  std::vector<std::optional<Hit>> hits;
  const Subject sub = tier_subject(tier);
  for (std::size_t i = 0; i < os.items.size();) {
    std::size_t j = i;
    rays.clear();
    at.clear();
    for (; j < os.items.size() && os.items[j].object == os.items[i].object; ++j)
      if (refs[j].valid) {
        rays.push_back(os.items[j].ray);
        at.push_back(j);
      }
    const Object& o = os.objects[os.items[i].object];
    hits.assign(rays.size(), std::nullopt);
    certified::Stats run;
    try {
      intersect_batch(o, rays, first_query, tier, hits, &run);
      for (std::size_t k = 0; k < at.size(); ++k) answers[at[k]].first = hits[k];
    } catch (...) {
      run = {};
      for (std::size_t k = 0; k < at.size(); ++k) answers[at[k]] = ask_first(sub, o, rays[k], &run);
    }
    st.rays += run.rays;
    st.fallbacks += run.fallbacks;
    i = j;
  }
}

void ask_events(const Subject& s, const Object& o, const Ray& r, Answer& a) {
  if (!s.tier || a.threw) return;
  try {
    a.events = crossings(o, r, all_query, *s.tier, nullptr).events.size();
  } catch (...) {
    a.threw = true;
  }
}

bool worse(const Worst& a, const Worst& b) {
  const auto ba = badness(a.verdict), bb = badness(b.verdict);
  if (ba != bb) return ba > bb;
  if (a.block != b.block) return a.block < b.block;
  return a.index < b.index;
}

// Whether keep_worst would keep a ray with this verdict (checked before copying its object).
bool admits(const std::vector<Worst>& v, const RayVerdict& verdict, std::uint64_t block, std::uint64_t index, int k) {
  if (k <= 0) return false;
  const auto b = badness(verdict);
  if (b.first == 0 && b.second == 0) return false;
  if (int(v.size()) < k) return true;
  const auto bb = badness(v.back().verdict);
  if (b != bb) return b > bb;
  return std::make_pair(block, index) < std::make_pair(v.back().block, v.back().index);
}

void keep_worst(std::vector<Worst>& v, Worst w, int k) {
  if (k <= 0) return;
  const auto b = badness(w.verdict);
  if (b.first == 0 && b.second == 0) return;
  if (int(v.size()) == k && !worse(w, v.back())) return;
  v.insert(std::upper_bound(v.begin(), v.end(), w, worse), std::move(w));
  if (int(v.size()) > k) v.pop_back();
}

}  // namespace

const char* class_name(RayClass c) {
  switch (c) {
    case RayClass::agree: return "agree";
    case RayClass::false_hit: return "false_hit";
    case RayClass::false_miss: return "false_miss";
    case RayClass::wrong_root_count: return "wrong_root_count";
    case RayClass::wrong_first_root: return "wrong_first_root";
    case RayClass::nan_inf: return "nan_inf";
    case RayClass::error: return "error";
    case RayClass::degenerate: return "degenerate";
    case RayClass::rejected: return "rejected";
    case RayClass::undecided: return "undecided";
  }
  return "?";
}

std::optional<RayClass> parse_class(const std::string& s) {
  for (int c = 0; c < class_count; ++c)
    if (s == class_name(RayClass(c))) return RayClass(c);
  return std::nullopt;
}

std::pair<int, std::uint64_t> badness(const RayVerdict& v) {
  int c = 0;
  switch (v.cls) {
    case RayClass::error: c = 9; break;
    case RayClass::nan_inf: c = 8; break;
    case RayClass::false_hit:
    case RayClass::false_miss: c = 7; break;
    case RayClass::wrong_root_count: c = 6; break;
    case RayClass::wrong_first_root: c = 5; break;
    case RayClass::degenerate: c = v.degenerate_agree ? 0 : 4; break;
    case RayClass::undecided: c = 1; break;
    case RayClass::agree:
    case RayClass::rejected: c = 0; break;
  }
  return {c, v.both_hit ? v.t_ulp : 0};
}

void parse_shard(const std::string& text, int& shard, int& shards, const std::string& field) {
  auto digits = [](std::string_view s, int& v) {
    if (s.empty() || s.size() > 9) return false;
    v = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
      v = v * 10 + (c - '0');
    }
    return true;
  };
  const std::size_t slash = text.find('/');
  int i = 0, n = 0;
  if (slash == std::string::npos || !digits(std::string_view(text).substr(0, slash), i) ||
      !digits(std::string_view(text).substr(slash + 1), n) || n < 1 || i >= n)
    throw InputError(field, "expected i/N with 0 ≤ i < N (at most 9 digits each), got '" + text + "'");
  shard = i;
  shards = n;
}

Subject tier_subject(Tier t) { return Subject{tier_name(t), t, {}, {}}; }

Answer ask(const Subject& s, const Object& o, const Ray& r, certified::Stats* st) {
  // no tier or plug-in ever sees an invalid ray (judge calls it `rejected`)
  if (!valid(r)) return {};
  Answer a = ask_first(s, o, r, st);
  ask_events(s, o, r, a);
  return a;
}

RayVerdict judge(const Object& o, const Ray& r, const Answer& a) { return judge_against(reference(o, r), a); }

std::uint64_t RunStats::disagreements() const {
  std::uint64_t n = classes[std::size_t(RayClass::degenerate)] - degenerate_agree;
  for (RayClass c : {RayClass::false_hit, RayClass::false_miss, RayClass::wrong_root_count, RayClass::wrong_first_root,
                     RayClass::nan_inf, RayClass::error})
    n += classes[std::size_t(c)];
  return n;
}

void RunStats::merge(const RunStats& o) {
  rays += o.rays;
  degenerate_agree += o.degenerate_agree;
  fallbacks += o.fallbacks;
  for (int c = 0; c < class_count; ++c) classes[std::size_t(c)] += o.classes[std::size_t(c)];
  t_ulp.merge(o.t_ulp);
  point_ulp.merge(o.point_ulp);
  point_distance.merge(o.point_distance);
  normal_angle.merge(o.normal_angle);
  uv_error.merge(o.uv_error);
  seconds += o.seconds;
}

Results run_campaign(const Options& opt, const std::vector<Subject>& subjects) {
  const auto& fams = sets::families();
  struct Job {
    std::size_t f, g;
    std::uint64_t block;
    long n;
  };
  std::vector<Job> jobs;
  std::vector<std::pair<std::size_t, std::size_t>> runs_fg;  // (family, generator) per run group
  auto wanted = [](const std::vector<std::string>& list, const std::string& name) {
    return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
  };
  for (std::size_t f = 0; f < fams.size(); ++f) {
    if (!wanted(opt.families, fams[f].name)) continue;
    for (std::size_t g = 0; g < fams[f].generators.size(); ++g) {
      if (!wanted(opt.generators, fams[f].generators[g].name)) continue;
      runs_fg.emplace_back(f, g);
      const std::uint64_t blocks = std::uint64_t((opt.rays + block_size - 1) / block_size);
      for (std::uint64_t b = 0; b < blocks; ++b)
        if (b % std::uint64_t(opt.shards) == std::uint64_t(opt.shard))
          jobs.push_back({f, g, b, std::min<long>(block_size, opt.rays - long(b) * block_size)});
    }
  }
  const std::size_t ns = subjects.size();
  auto run_index = [&](std::size_t f, std::size_t g, std::size_t s) {
    const auto it = std::find(runs_fg.begin(), runs_fg.end(), std::make_pair(f, g));
    return std::size_t(it - runs_fg.begin()) * ns + s;
  };
  Results res;
  res.options = opt;
  for (const auto& [f, g] : runs_fg)
    for (const Subject& s : subjects) {
      RunStats r;
      r.family = fams[f].name;
      r.generator = fams[f].generators[g].name;
      r.subject = s.name;
      res.runs.push_back(r);
    }
  std::vector<std::vector<Worst>> worst(res.runs.size());
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  std::atomic<long> done{0};
  long total = 0;
  for (const Job& j : jobs) total += j.n;

  auto worker = [&] {
    std::vector<RunStats> local(res.runs.size());
    std::vector<std::vector<Worst>> local_worst(res.runs.size());
    for (;;) {
      const std::size_t ji = next.fetch_add(1);
      if (ji >= jobs.size()) break;
      const Job& j = jobs[ji];
      const std::uint64_t seed_b = splitmix(opt.seed ^ splitmix(hash(fams[j.f].name) ^ splitmix(hash(fams[j.f].generators[j.g].name) ^ splitmix(j.block))));
      const sets::ObjectSet os = fams[j.f].generators[j.g].make(seed_b, j.n);
      std::vector<Reference> refs;
      refs.reserve(os.items.size());
      for (const auto& item : os.items) refs.push_back(reference(os.objects[item.object], item.ray));
      for (std::size_t s = 0; s < ns; ++s) {
        const Subject& sub = subjects[s];
        RunStats& rs = local[run_index(j.f, j.g, s)];
        std::vector<Answer> answers(os.items.size());
        certified::Stats st;
        const auto t0 = std::chrono::steady_clock::now();
        if (sub.tier) {
          ask_first_batch(*sub.tier, os, refs, answers, st);
        } else {
          for (std::size_t i = 0; i < os.items.size(); ++i) {
            const auto& item = os.items[i];
            if (!refs[i].valid) continue;
            if (sub.supports && !sub.supports(os.objects[item.object])) continue;
            answers[i] = ask_first(sub, os.objects[item.object], item.ray, &st);
          }
        }
        rs.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rs.fallbacks += std::uint64_t(st.fallbacks);
        for (std::size_t i = 0; i < os.items.size(); ++i) {
          const auto& item = os.items[i];
          const Object& obj = os.objects[item.object];
          if (!sub.tier && sub.supports && !sub.supports(obj)) continue;
          if (refs[i].valid) ask_events(sub, obj, item.ray, answers[i]);
          const RayVerdict v = judge_against(refs[i], answers[i]);
          ++rs.rays;
          ++rs.classes[std::size_t(v.cls)];
          rs.degenerate_agree += v.degenerate_agree;
          if (v.both_hit) {
            rs.t_ulp.add(v.t_ulp);
            rs.point_ulp.add(v.point_ulp);
            if (v.point_distance) rs.point_distance.add(*v.point_distance);
            if (v.normal_angle) rs.normal_angle.add(*v.normal_angle);
            if (v.uv_error) rs.uv_error.add(*v.uv_error);
          }
          auto& lw = local_worst[run_index(j.f, j.g, s)];
          if (admits(lw, v, j.block, i, opt.worst))
            keep_worst(lw, Worst{fams[j.f].name, fams[j.f].generators[j.g].name, sub.name, obj, item.ray, v, j.block, i},
                       opt.worst);
        }
      }
      done += j.n;
    }
    std::lock_guard<std::mutex> lock(mu);
    for (std::size_t k = 0; k < local.size(); ++k) {
      res.runs[k].merge(local[k]);
      for (auto& w : local_worst[k]) keep_worst(worst[k], std::move(w), opt.worst);
    }
  };
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, int(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  if (opt.progress) {
    const auto start = std::chrono::steady_clock::now();
    while (done.load() < total) {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const long d = done.load();
      const double rate = el > 0 ? double(d) / el : 0;
      std::fprintf(stderr, "\rfuzz: %ld/%ld rays, %.0f rays/s, %.0f s left   ", d, total, rate,
                   rate > 0 ? double(total - d) / rate : 0.0);
    }
    std::fprintf(stderr, "\n");
  }
  for (auto& t : pool) t.join();
  for (auto& w : worst)
    for (auto& x : w) res.worst.push_back(std::move(x));
  return res;
}

}  // namespace raycert::fuzz
