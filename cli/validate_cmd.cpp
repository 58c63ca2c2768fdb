// raycert validate (docs/validate.md): the rays file is streamed in batches; each ray is
// matched to its hits row by id (rows in the rays' order cost no memory; rows out of order
// wait in a table until their ray comes) or, for binary records, by position; the batch is
// judged on every thread and written in input order, one verdict row per ray.
#include "validate_cmd.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <vector>

#include "raycert/core/error.h"
#include "raycert/core/parallel.h"
#include "raycert/exact/scene.h"
#include "raycert/scene/output_file.h"
#include "raycert/scene/scene_io.h"
#include "raycert/validate/hits_input.h"
#include "raycert/validate/repro.h"
#include "raycert/validate/validate.h"

namespace raycert::cli {
namespace {

using validation::ClaimRow;
using validation::Judgement;
using validation::Verdict;

constexpr std::size_t batch_size = 4096;


// Hits rows by ray id: the next row in the file when it is this ray's (the usual case),
// else rows read ahead wait in `pending` until their ray comes.
class CsvClaims {
 public:
  explicit CsvClaims(validation::HitsCsvReader& r) : reader_(r) {}
  std::optional<ClaimRow> take(const std::string& id) {
    if (auto it = pending_.find(id); it != pending_.end()) {
      ClaimRow row = std::move(it->second.front());
      it->second.pop_front();
      if (it->second.empty()) pending_.erase(it);
      --pending_count_;
      return row;
    }
    ClaimRow row;
    while (!done_ && reader_.next(row)) {
      if (row.ray.empty()) {  // no id to match it by: reported now, its ray will have no row
        std::cerr << "raycert: " << row.error << " (the row has no ray id)\n";
        ++unattributed_;
        continue;
      }
      if (row.ray == id) return row;
      pending_[row.ray].push_back(std::move(row));
      ++pending_count_;
    }
    done_ = true;
    return std::nullopt;
  }
  // The rows no ray took, reported one by one; returns how many.
  long long report_extra(const std::string& file) {
    long long n = unattributed_;
    ClaimRow row;
    while (!done_ && reader_.next(row)) {
      if (row.ray.empty()) {
        std::cerr << "raycert: " << row.error << " (the row has no ray id)\n";
      } else {
        pending_[row.ray].push_back(std::move(row));
        continue;
      }
      ++n;
    }
    std::vector<const ClaimRow*> left;
    for (const auto& [id, rows] : pending_)
      for (const ClaimRow& r : rows) left.push_back(&r);
    std::sort(left.begin(), left.end(), [](const ClaimRow* a, const ClaimRow* b) { return a->line < b->line; });
    for (const ClaimRow* r : left)
      std::cerr << "raycert: " << file << ":" << r->line << ": ray '" << shown_text(r->ray)
                << "': no ray of the rays file is left for this row (not in the rays file, or a second row for it)\n";
    return n + static_cast<long long>(left.size());
  }

 private:
  validation::HitsCsvReader& reader_;
  std::unordered_map<std::string, std::deque<ClaimRow>> pending_;
  long long pending_count_ = 0, unattributed_ = 0;
  bool done_ = false;
};

struct Item {
  RayRow row;
  std::optional<ClaimRow> claim;  // none: the hits file has no row for this ray
  Judgement j;
};

int severity(Verdict v) {
  switch (v) {
    case Verdict::false_hit:
    case Verdict::false_miss:
    case Verdict::degenerate_differs:
    case Verdict::wrong_object:
    case Verdict::wrong_prim: return 3;
    case Verdict::t_off:
    case Verdict::point_off:
    case Verdict::normal_off:
    case Verdict::uv_off: return 2;
    case Verdict::malformed: return 1;
    default: return 0;
  }
}

struct Worst {
  Item item;
  bool operator<(const Worst& o) const {  // worse first
    const int a = severity(item.j.verdict), b = severity(o.item.j.verdict);
    if (a != b) return a > b;
    const double ua = std::isnan(item.j.t_ulp) ? -1 : item.j.t_ulp, ub = std::isnan(o.item.j.t_ulp) ? -1 : o.item.j.t_ulp;
    if (ua != ub) return ua > ub;
    return item.row.line < o.item.row.line;
  }
};

std::string fmt_num(double x) { return std::isnan(x) ? "" : format_double(x); }

std::string ulp_bin_label(int k) {
  if (k == 0) return "0";
  if (k == 1) return "1";
  if (k == validation::Summary::bins - 1) return "≥ 2^" + std::to_string(k - 1);
  return std::to_string(1LL << (k - 1)) + "–" + std::to_string((1LL << k) - 1);
}

void print_summary(std::ostream& o, const validation::Summary& s, const validation::Options& vo, const std::string& scene,
                   const std::vector<Worst>& worst, const std::string& repro_path, const Scene& sc) {
  const char* prec = validation::precision_name(vo.precision);
  o << "raycert validate: " << s.rays << " rays against " << scene << "; the other tracer judged in " << prec << ", ";
  if (vo.precision == Precision::float64)
    o << "exact answers for the inputs as written\n";
  else if (vo.against == validation::Against::given)
    o << "exact answers for the inputs as written (--against given)\n";
  else
    o << "exact answers for the inputs rounded to " << prec << ", as the tracer saw them (--against seen)\n";
  o << "tolerances: t and point " << format_double(vo.tol_ulp) << " ulp (" << prec << "), normal "
    << format_double(vo.angle_tolerance_deg()) << "°" << (vo.normal_as_line ? " up to sign" : "") << ", [u,v] " << format_double(vo.uv_tolerance()) << "\n\n";
  o << "| verdict | rays | share |\n|---|---:|---:|\n";
  for (int v = 0; v < validation::verdict_count; ++v) {
    const long long n = s.counts[std::size_t(v)];
    if (n == 0 && Verdict(v) != Verdict::agree) continue;
    char share[32];
    std::snprintf(share, sizeof share, "%.3g%%", s.rays ? 100.0 * double(n) / double(s.rays) : 0.0);
    o << "| " << validation::verdict_name(Verdict(v)) << " | " << n << " | " << share << " |\n";
  }
  long long judged = 0;
  for (long long n : s.t_ulp_hist) judged += n;
  o << "\nt: ulp distance (" << prec << ") from exact's, on the " << judged << " hits judged for t\n\n";
  o << "| ulp | rays |\n|---|---:|\n";
  for (int k = 0; k < validation::Summary::bins; ++k)
    if (s.t_ulp_hist[std::size_t(k)] > 0) o << "| " << ulp_bin_label(k) << " | " << s.t_ulp_hist[std::size_t(k)] << " |\n";
  if (!worst.empty()) {
    o << "\nworst rays" << (repro_path.empty() ? "" : " (reproducers in " + repro_path + ": raycert replay FILE)") << "\n\n";
    o << "| ray | line | verdict | claim | exact | t ulp |\n|---|---:|---|---|---|---:|\n";
    for (const Worst& w : worst) {
      const Item& it = w.item;
      std::string claim = "?", exact = "miss";
      if (it.claim && it.claim->claim) {
        const validation::Claim& c = *it.claim->claim;
        claim = c.hit ? "t " + format_double(c.t) + (c.object ? " " + sc.objects[*c.object].id : "") +
                            (c.prim ? " prim " + std::to_string(*c.prim) : "")
                      : "miss";
      }
      if (it.j.exact)
        exact = "t " + format_double(it.j.exact->hit.t) + " " + sc.objects[it.j.exact->object].id +
                (it.j.exact->prim >= 0 ? " prim " + std::to_string(it.j.exact->prim) : "");
      o << "| " << shown_text(it.row.id) << " | " << it.row.line << " | " << validation::verdict_name(it.j.verdict) << " | "
        << claim << " | " << (it.j.verdict == Verdict::malformed && !it.j.exact ? "" : exact) << " | "
        << fmt_num(it.j.t_ulp) << " |\n";
    }
  }
  if (s.extra > 0) o << "\n" << s.extra << " hits rows or records belong to no ray (listed on stderr)\n";
  o << "\ncertified fell back to exact on " << s.fell_back << " of " << s.rays << " rays\n";
}

}  // namespace

int run_validate(const ValidateOptions& opt) {
  validation::Options vo;
  vo.precision = validation::parse_precision(opt.precision);
  vo.against = validation::parse_against(opt.against);
  if (!(opt.tol_ulp >= 0) || !std::isfinite(opt.tol_ulp)) throw InputError("--tol-ulp", "must be a finite number ≥ 0");
  vo.tol_ulp = opt.tol_ulp;
  if (opt.tol_angle >= 0) vo.tol_angle_deg = opt.tol_angle;
  if (opt.tol_uv >= 0) vo.tol_uv = opt.tol_uv;
  if (opt.normal_sign != "oriented" && opt.normal_sign != "any")
    throw InputError("--normal-sign", "unknown '" + opt.normal_sign + "' (oriented, any)");
  vo.normal_as_line = opt.normal_sign == "any";
  if (opt.hits_format != "csv" && opt.hits_format != "embree")
    throw InputError("--hits-format", "unknown '" + opt.hits_format + "' (csv, embree)");
  const bool embree = opt.hits_format == "embree";

  const std::vector<std::string> inputs{opt.scene, opt.rays, opt.hits};
  OutputFile out_file(opt.out, inputs, "--out");
  std::string repro_path = opt.repro;
  if (repro_path.empty() && opt.out != "-") {
    std::filesystem::path p(opt.out);
    repro_path = (p.parent_path() / p.stem()).string() + ".repro.jsonl";
  }
  std::optional<OutputFile> repro_file;
  if (!repro_path.empty() && repro_path != "-") {
    // two new files are no inputs of each other: compare the paths themselves
    std::error_code e1, e2;
    if (opt.out != "-" && std::filesystem::weakly_canonical(repro_path, e1) == std::filesystem::weakly_canonical(opt.out, e2))
      throw InputError("--repro", "'" + repro_path + "' is also the verdicts file (--out)");
    std::vector<std::string> all = inputs;
    all.push_back(opt.out);
    repro_file.emplace(repro_path, all, "--repro");
  }

  const Precision scene_precision = vo.against == validation::Against::seen ? vo.precision : Precision::float64;
  const Scene scene = exact::read_scene_file(opt.scene, scene_precision);
  refuse_output_equal_to_input(opt.out, scene.files, "--out");
  if (repro_file) refuse_output_equal_to_input(repro_path, scene.files, "--repro");
  const validation::Judge judge(scene, vo);

  std::ifstream rays_file = open_input(opt.rays);
  RayReader rays(rays_file, opt.rays);
  std::ifstream hits_file = open_input(opt.hits);
  std::optional<validation::HitsCsvReader> csv;
  std::optional<validation::EmbreeHitsReader> bin;
  if (embree) bin.emplace(hits_file, opt.hits, vo.precision, judge);
  else csv.emplace(hits_file, opt.hits, judge);
  std::optional<CsvClaims> by_id;
  if (csv) by_id.emplace(*csv);

  std::ostream& out = out_file.stream();
  out << "ray,verdict,hit,t,exact_hit,exact_t,exact_object,exact_prim,t_ulp,point_ulp,normal_deg,uv_err\n";
  validation::Summary summary;
  std::vector<Worst> worst;
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, int(std::thread::hardware_concurrency()));
  std::vector<Item> batch;
  std::string line;
  bool more = true;
  while (more) {
    batch.clear();
    while (batch.size() < batch_size) {
      Item it;
      if (!rays.next(it.row)) {
        more = false;
        break;
      }
      if (by_id) {
        it.claim = by_id->take(it.row.id);
      } else {
        ClaimRow r;
        if (bin->next(r)) {
          it.claim = std::move(r);
          // the record's ray must be this ray as the tracer saw it (a misaligned buffer is not judged)
          const Ray seen = validation::rounded(it.row.ray, vo.precision);
          const Ray& rr = *it.claim->record_ray;
          if (it.claim->claim && (rr.origin != seen.origin || rr.dir != seen.dir || rr.tmin != seen.tmin)) {
            it.claim->claim.reset();
            it.claim->error = opt.hits + ": record " + std::to_string(it.claim->line) + " (byte offset " +
                              std::to_string(std::size_t(it.claim->line) * bin->record_size()) + "): its ray differs from " +
                              opt.rays + ":" + std::to_string(it.row.line) + " rounded to " +
                              validation::precision_name(vo.precision) + " (org, dir or tnear)";
          }
        }
      }
      batch.push_back(std::move(it));
    }
    // judged through Judge::judge_batch in chunks of rays, on every thread
    std::vector<Ray> rays(batch.size());
    std::vector<const validation::Claim*> claims(batch.size());
    std::vector<Judgement> judged(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      rays[i] = batch[i].row.ray;
      claims[i] = batch[i].claim && batch[i].claim->claim ? &*batch[i].claim->claim : nullptr;
    }
    constexpr std::size_t chunk = 512;
    const std::size_t chunks = (batch.size() + chunk - 1) / chunk;
    std::atomic<std::size_t> next{0};
    run_on_threads(int(std::min<std::size_t>(std::size_t(threads), std::max<std::size_t>(chunks, 1))), [&](int) {
      for (std::size_t c; (c = next.fetch_add(1)) < chunks;) {
        const std::size_t lo = c * chunk, n = std::min(chunk, batch.size() - lo);
        judge.judge_batch(std::span<const Ray>(rays).subspan(lo, n), std::span<const validation::Claim* const>(claims).subspan(lo, n),
                          std::span<Judgement>(judged).subspan(lo, n));
      }
    });
    for (std::size_t i = 0; i < batch.size(); ++i) {
      Item& it = batch[i];
      it.j = judged[i];
      if (!claims[i]) it.j.note = it.claim ? it.claim->error : "no hits row for ray '" + shown_text(it.row.id) + "'";
    }
    for (Item& it : batch) {
      const Judgement& j = it.j;
      if (j.verdict == Verdict::malformed) {
        // a hits row's own error names its file and line; the rest are about the ray
        const bool row_error = it.claim && !it.claim->claim;
        std::cerr << "raycert: " << (row_error ? "" : opt.rays + ":" + std::to_string(it.row.line) + ": ") << j.note << "\n";
      }
      line.clear();
      append_csv_field(line, it.row.id);
      line += ',';
      line += validation::verdict_name(j.verdict);
      line += ',';
      if (it.claim && it.claim->claim) {
        const validation::Claim& c = *it.claim->claim;
        line += c.hit ? "1," : "0,";
        if (c.hit) append_double(line, c.t);
      } else {
        line += ',';
      }
      line += ',';
      if (j.verdict != Verdict::malformed || j.exact) {
        if (j.exact) {
          line += "1,";
          append_double(line, j.exact->hit.t);
          line += ',';
          append_csv_field(line, scene.objects[j.exact->object].id);
          line += ',';
          if (j.exact->prim >= 0 && std::holds_alternative<Mesh>(scene.objects[j.exact->object].shape))
            line += std::to_string(j.exact->prim);
        } else {
          line += "0,,,";
        }
      } else {
        line += ",,,";
      }
      for (double x : {j.t_ulp, j.point_ulp, j.angle_deg, j.uv_err}) {
        line += ',';
        if (!std::isnan(x)) append_double(line, x);
      }
      line += '\n';
      out << line;
      summary.add(j);
      if (!validation::is_agreement(j.verdict) && opt.worst > 0) {
        worst.push_back(Worst{std::move(it)});
        if (worst.size() > std::size_t(4 * opt.worst)) {
          std::nth_element(worst.begin(), worst.begin() + opt.worst, worst.end());
          worst.resize(std::size_t(opt.worst));
        }
      }
    }
  }
  // every row must belong to a ray: the rest are reported one by one
  if (by_id) {
    summary.extra = by_id->report_extra(opt.hits);
  } else {
    ClaimRow r;
    while (bin->next(r)) {
      std::cerr << "raycert: " << opt.hits << ": record " << r.line << ": more records than rays in " << opt.rays << "\n";
      ++summary.extra;
    }
  }
  // a check that ran on nothing is an error, not a pass
  if (summary.rays == 0) throw InputError(opt.rays, "no rays: a validation that judged nothing is an error");
  out_file.commit();
  std::sort(worst.begin(), worst.end());
  if (worst.size() > std::size_t(opt.worst)) worst.resize(std::size_t(opt.worst));
  if (repro_file) {
    const std::string abs_scene = std::filesystem::absolute(opt.scene).lexically_normal().string();
    for (const Worst& w : worst) {
      if (!w.item.claim || !w.item.claim->claim) continue;  // nothing to re-judge
      validation::Reproducer rp;
      rp.scene = abs_scene;
      rp.options = vo;
      rp.ray_id = w.item.row.id;
      rp.ray = w.item.row.ray;
      rp.claim = *w.item.claim->claim;
      if (rp.claim.object) rp.object_id = scene.objects[*rp.claim.object].id;
      rp.verdict = w.item.j.verdict;
      rp.t_ulp = w.item.j.t_ulp;
      repro_file->stream() << validation::reproducer_json(rp) << "\n";
    }
    repro_file->commit();
  }
  // the verdicts on standard output keep it to themselves: the summary goes to stderr then
  print_summary(opt.out == "-" ? std::cerr : std::cout, summary, vo, opt.scene, worst, repro_file ? repro_path : "", scene);
  return summary.disagreements() == 0 && summary.extra == 0 ? 0 : 1;
}

int replay_validate(const std::string& file) {
  std::ifstream in = open_input(file);
  long n = 0, differ = 0;
  for (const validation::Reproducer& r : validation::read_reproducers(in, file)) {
    ++n;
    const std::string where = file + ":" + std::to_string(r.line);
    const Precision sp = r.options.against == validation::Against::seen ? r.options.precision : Precision::float64;
    const Scene scene = exact::read_scene_file(r.scene, sp);
    const validation::Judge judge(scene, r.options);
    validation::Claim c = r.claim;
    if (!r.object_id.empty()) {
      c.object = judge.object_index(r.object_id);
      if (!c.object) throw InputError(where + ": claim.object", "'" + r.object_id + "' is not in " + r.scene);
    }
    const Judgement j = judge.judge(r.ray, c);
    const bool same = j.verdict == r.verdict &&
                      (std::isnan(j.t_ulp) ? std::isnan(r.t_ulp) : j.t_ulp == r.t_ulp);
    differ += !same;
    std::cout << where << ": ray " << r.ray_id << ": " << validation::verdict_name(j.verdict) << ", t " << fmt_num(j.t_ulp)
              << " ulp" << (same ? "" : std::string("  DIFFERS from the recorded ") + validation::verdict_name(r.verdict)) << "\n";
  }
  if (n == 0) throw InputError(file, "no reproducer to replay (empty file?)");
  std::cout << n << " reproducers, " << differ << " with a different verdict\n";
  return differ == 0 ? 0 : 1;
}

}  // namespace raycert::cli
