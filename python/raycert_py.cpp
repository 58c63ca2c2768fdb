// The raycert Python module (docs/python.md): NumPy arrays in and out.
//   scene = raycert.load_scene(path, precision="float64")      JSON scene or OBJ mesh
//   raycert.trace(scene, origins, dirs, tmin=0, tmax=inf, tier="certified", mode="first",
//                 outputs="t", threads=0) -> dict of arrays
//   raycert.validate(scene, origins, dirs, hit, t, tmin=0, tmax=inf, object=None, prim=None,
//                    point=None, normal=None, uv=None, precision="float64", against="seen",
//                    tol_ulp=4, tol_angle=None, tol_uv=None, normal_sign="oriented",
//                    threads=0) -> dict of arrays and "summary"
// Inputs: C-contiguous float64 or float32 arrays are read in place (no copy); any other
// array is converted once. Rays with NaN, ∞ or a zero direction raise ValueError naming
// the row; no row is dropped. The GIL is released while rays are traced.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "raycert/core/error.h"
#include "raycert/core/parallel.h"
#include "raycert/exact/scene.h"
#include "raycert/exact/trace.h"
#include "raycert/validate/validate.h"

namespace py = pybind11;
using namespace raycert;

namespace {

struct PyScene {
  std::string path;
  Precision precision = Precision::float64;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const Scene> rounded;  // the scene as a float32 tracer saw it, loaded on demand
};

std::shared_ptr<const Scene> read_any(const std::string& path, Precision p) {
  return std::make_shared<const Scene>(exact::read_scene_file(path, p));
}

PyScene load_scene(const std::string& path, const std::string& precision) {
  PyScene s;
  s.path = path;
  s.precision = validation::parse_precision(precision);
  s.scene = read_any(path, s.precision);
  return s;
}

// A read-only view of an (n, k) or (n,) array of float64 or float32, without a copy when it
// is C-contiguous in one of those; otherwise a converted float64 copy it owns.
class Column {
 public:
  Column(const py::handle& h, py::ssize_t cols, const char* name) : name_(name), cols_(cols) {
    py::array a = py::array::ensure(h);
    if (!a) throw py::type_error(std::string(name) + ": expected an array");
    const bool c_contig = (a.flags() & py::array::c_style) != 0;
    if (c_contig && a.dtype().is(py::dtype::of<double>())) {
      arr_ = a;
      f64_ = static_cast<const double*>(a.data());
    } else if (c_contig && a.dtype().is(py::dtype::of<float>())) {
      arr_ = a;
      f32_ = static_cast<const float*>(a.data());
    } else {
      arr_ = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
      if (!arr_) throw py::type_error(std::string(name) + ": expected numbers");
      f64_ = static_cast<const double*>(arr_.data());
    }
    if (cols == 1 ? !(arr_.ndim() == 1 || (arr_.ndim() == 2 && arr_.shape(1) == 1))
                  : !(arr_.ndim() == 2 && arr_.shape(1) == cols))
      throw py::value_error(std::string(name) + ": expected shape (n" + (cols == 1 ? "" : ", " + std::to_string(cols)) + ")");
    rows_ = arr_.shape(0);
  }
  [[nodiscard]] py::ssize_t rows() const { return rows_; }
  [[nodiscard]] double at(py::ssize_t i, py::ssize_t k = 0) const {
    const py::ssize_t j = i * cols_ + k;
    return f64_ ? f64_[j] : double(f32_[j]);
  }
  [[nodiscard]] bool copied_or_f64() const { return f64_ != nullptr; }
  [[nodiscard]] const void* data() const { return arr_.data(); }
  [[nodiscard]] const char* name() const { return name_; }

 private:
  const char* name_;
  py::ssize_t cols_, rows_ = 0;
  py::array arr_;
  const double* f64_ = nullptr;
  const float* f32_ = nullptr;
};

// tmin / tmax: a number for every ray, or one per ray.
struct Bound {
  std::optional<Column> col;
  double value = 0;
  Bound(const py::object& o, double dflt, const char* name, py::ssize_t n) : value(dflt) {
    if (o.is_none()) return;
    if (py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o)) {
      value = o.cast<double>();
      return;
    }
    col.emplace(o, 1, name);
    if (col->rows() != n) throw py::value_error(std::string(name) + ": " + std::to_string(col->rows()) + " values for " + std::to_string(n) + " rays");
  }
  [[nodiscard]] double at(py::ssize_t i) const { return col ? col->at(i) : value; }
};

std::vector<Ray> read_rays(const Column& o, const Column& d, const Bound& tmin, const Bound& tmax) {
  if (o.rows() != d.rows()) throw py::value_error("origins and dirs: " + std::to_string(o.rows()) + " and " + std::to_string(d.rows()) + " rows");
  std::vector<Ray> rays(std::size_t(o.rows()));
  for (py::ssize_t i = 0; i < o.rows(); ++i) {
    Ray& r = rays[std::size_t(i)];
    r.origin = {o.at(i, 0), o.at(i, 1), o.at(i, 2)};
    r.dir = {d.at(i, 0), d.at(i, 1), d.at(i, 2)};
    r.tmin = tmin.at(i);
    r.tmax = tmax.at(i);
    try {
      validate(r, "ray " + std::to_string(i));
    } catch (const InputError& e) {
      throw py::value_error(e.what());
    }
  }
  return rays;
}

template <class F>
void parallel(std::size_t n, int threads, F&& f) {
  const int t = threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
  if (t == 1 || n < 2) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  // an exception in a worker is rethrown here (never std::terminate, which would take the
  // interpreter with it)
  run_on_threads(t, [&](int k) {
    for (std::size_t i = std::size_t(k); i < n; i += std::size_t(t)) f(i);
  });
}

// The verdicts' names, indexed by their codes (validate's `verdict` array).
py::list verdict_names() {
  py::list names;
  for (int v = 0; v < validation::verdict_count; ++v) names.append(validation::verdict_name(validation::Verdict(v)));
  return names;
}

py::array_t<double> nan_array(py::ssize_t n, py::ssize_t cols = 1) {
  py::array_t<double> a = cols == 1 ? py::array_t<double>(n) : py::array_t<double>({n, cols});
  double* p = a.mutable_data();
  for (py::ssize_t i = 0; i < n * cols; ++i) p[i] = std::numeric_limits<double>::quiet_NaN();
  return a;
}

py::dict trace(const PyScene& s, const py::handle& origins, const py::handle& dirs, const py::object& tmin,
               const py::object& tmax, const std::string& tier_name, const std::string& mode_name,
               const std::string& outputs, int threads) {
  const Tier tier = parse_tier(tier_name);
  const Query q{parse_mode(mode_name), parse_outputs(outputs)};
  if (q.mode == Mode::all) throw py::value_error("mode: 'first' or 'any' (events are not arrays)");
  const Column o(origins, 3, "origins"), d(dirs, 3, "dirs");
  const std::vector<Ray> rays = read_rays(o, d, Bound(tmin, 0, "tmin", o.rows()), Bound(tmax, INFINITY, "tmax", o.rows()));
  const auto n = py::ssize_t(rays.size());
  std::vector<std::optional<SceneHit>> hits(rays.size());
  std::vector<std::uint8_t> fell(rays.size(), 0);
  {
    py::gil_scoped_release nogil;
    trace_first_batch(*s.scene, rays, q, tier, hits, threads, nullptr, fell);
  }
  py::array_t<bool> hit(n);
  py::array_t<double> t = nan_array(n);
  py::array_t<std::int64_t> object(n), prim(n);
  py::dict out;
  std::optional<py::array_t<double>> point, normal, uv;
  if (q.wants(out::point)) point = nan_array(n, 3);
  if (q.wants(out::normal)) normal = nan_array(n, 3);
  if (q.wants(out::uv)) uv = nan_array(n, 2);
  long long fallbacks = 0;
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& h = hits[std::size_t(i)];
    fallbacks += fell[std::size_t(i)];
    hit.mutable_at(i) = h.has_value();
    object.mutable_at(i) = h ? std::int64_t(h->object) : -1;
    prim.mutable_at(i) = h ? h->prim : -1;
    if (!h) continue;
    t.mutable_at(i) = h->hit.t;
    for (int k = 0; k < 3; ++k) {
      if (point && (h->hit.has & out::point)) point->mutable_at(i, k) = h->hit.point[k];
      if (normal && (h->hit.has & out::normal)) normal->mutable_at(i, k) = h->hit.normal[k];
    }
    if (uv && (h->hit.has & out::uv)) {
      uv->mutable_at(i, 0) = h->hit.u;
      uv->mutable_at(i, 1) = h->hit.v;
    }
  }
  out["hit"] = hit;
  out["t"] = t;
  out["object"] = object;
  out["prim"] = prim;
  if (point) out["point"] = *point;
  if (normal) out["normal"] = *normal;
  if (uv) out["uv"] = *uv;
  out["fallbacks"] = fallbacks;
  return out;
}

py::dict validate_arrays(PyScene& s, const py::handle& origins, const py::handle& dirs, const py::handle& hit_in,
                         const py::handle& t_in, const py::object& tmin, const py::object& tmax, const py::object& object_in,
                         const py::object& prim_in, const py::object& point_in, const py::object& normal_in,
                         const py::object& uv_in, const std::string& precision, const std::string& against,
                         double tol_ulp, const py::object& tol_angle, const py::object& tol_uv,
                         const std::string& normal_sign, int threads) {
  validation::Options vo;
  vo.precision = validation::parse_precision(precision);
  vo.against = validation::parse_against(against);
  if (!(tol_ulp >= 0) || !std::isfinite(tol_ulp)) throw py::value_error("tol_ulp: must be a finite number ≥ 0");
  vo.tol_ulp = tol_ulp;
  if (!tol_angle.is_none()) vo.tol_angle_deg = tol_angle.cast<double>();
  if (!tol_uv.is_none()) vo.tol_uv = tol_uv.cast<double>();
  if (!tol_angle.is_none() && !(vo.tol_angle_deg >= 0 && std::isfinite(vo.tol_angle_deg)))
    throw py::value_error("tol_angle: must be a finite number ≥ 0 (degrees)");
  if (!tol_uv.is_none() && !(vo.tol_uv >= 0 && std::isfinite(vo.tol_uv)))
    throw py::value_error("tol_uv: must be a finite number ≥ 0");
  if (normal_sign != "oriented" && normal_sign != "any") throw py::value_error("normal_sign: 'oriented' or 'any'");
  vo.normal_as_line = normal_sign == "any";
  // the scene as the tracer saw it
  const Precision want = vo.against == validation::Against::seen ? vo.precision : Precision::float64;
  std::shared_ptr<const Scene> scene = s.scene;
  if (want != s.precision) {
    if (want == Precision::float64)
      throw py::value_error("the scene was loaded in float32: judging a float64 tracer, or against='given', needs it "
                            "loaded in float64");
    if (!s.rounded) s.rounded = read_any(s.path, Precision::float32);
    scene = s.rounded;
  }
  const Column o(origins, 3, "origins"), d(dirs, 3, "dirs");
  const py::ssize_t n = o.rows();
  const std::vector<Ray> rays = read_rays(o, d, Bound(tmin, 0, "tmin", n), Bound(tmax, INFINITY, "tmax", n));
  const auto h = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(hit_in);
  if (!h || h.ndim() != 1 || h.shape(0) != n) throw py::value_error("hit: expected " + std::to_string(n) + " booleans");
  const Column t(t_in, 1, "t");
  if (t.rows() != n) throw py::value_error("t: expected " + std::to_string(n) + " values");
  const auto ints = [&](const py::object& x, const char* name) -> std::optional<py::array_t<std::int64_t>> {
    if (x.is_none()) return std::nullopt;
    auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(x);
    if (!a || a.ndim() != 1 || a.shape(0) != n) throw py::value_error(std::string(name) + ": expected " + std::to_string(n) + " integers");
    return a;
  };
  const auto object = ints(object_in, "object"), prim = ints(prim_in, "prim");
  std::optional<Column> point, normal, uv;
  if (!point_in.is_none()) point.emplace(point_in, 3, "point");
  if (!normal_in.is_none()) normal.emplace(normal_in, 3, "normal");
  if (!uv_in.is_none()) uv.emplace(uv_in, 2, "uv");
  for (const auto* c : {&point, &normal, &uv})
    if (*c && (*c)->rows() != n) throw py::value_error(std::string((*c)->name()) + ": expected " + std::to_string(n) + " rows");
  // the claims; a value that is NaN (or negative, for object and prim) is "not given"
  std::vector<validation::Claim> claims(static_cast<std::size_t>(n));
  std::vector<std::string> notes(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    validation::Claim& c = claims[std::size_t(i)];
    c.hit = h.at(i);
    if (!c.hit) continue;
    c.t = t.at(i);
    if (object && object->at(i) >= 0) {
      if (std::size_t(object->at(i)) >= scene->objects.size())
        notes[std::size_t(i)] = "object " + std::to_string(object->at(i)) + " is not an object index";
      c.object = std::size_t(object->at(i));
    }
    if (prim && prim->at(i) >= 0) c.prim = long(prim->at(i));
    const auto vec = [&](const std::optional<Column>& col) -> std::optional<Vec3d> {
      if (!col || std::isnan(col->at(i, 0))) return std::nullopt;
      return Vec3d{col->at(i, 0), col->at(i, 1), col->at(i, 2)};
    };
    c.point = vec(point);
    c.normal = vec(normal);
    if (uv && !std::isnan(uv->at(i, 0))) c.uv = std::array<double, 2>{uv->at(i, 0), uv->at(i, 1)};
    if (!std::isfinite(c.t)) notes[std::size_t(i)] = "t of a hit is not finite";
  }
  const validation::Judge judge(*scene, vo);
  std::vector<validation::Judgement> js(static_cast<std::size_t>(n));
  {
    py::gil_scoped_release nogil;
    std::vector<const validation::Claim*> cp(js.size());
    for (std::size_t i = 0; i < js.size(); ++i) cp[i] = notes[i].empty() ? &claims[i] : nullptr;
    // chunks of rays through Judge::judge_batch, on every thread
    constexpr std::size_t chunk = 512;
    parallel((js.size() + chunk - 1) / chunk, threads, [&](std::size_t c) {
      const std::size_t lo = c * chunk, m = std::min(chunk, js.size() - lo);
      judge.judge_batch(std::span<const Ray>(rays).subspan(lo, m), std::span<const validation::Claim* const>(cp).subspan(lo, m),
                        std::span<validation::Judgement>(js).subspan(lo, m));
    });
    for (std::size_t i = 0; i < js.size(); ++i)
      if (!notes[i].empty()) js[i].note = notes[i];
  }
  py::array_t<std::int8_t> verdict(n);
  py::array_t<double> t_ulp = nan_array(n), exact_t = nan_array(n), angle = nan_array(n), uv_err = nan_array(n),
                      point_ulp = nan_array(n);
  py::array_t<bool> exact_hit(n);
  py::array_t<std::int64_t> exact_object(n), exact_prim(n);
  validation::Summary sum;
  py::list notes_out;
  for (py::ssize_t i = 0; i < n; ++i) {
    const validation::Judgement& j = js[std::size_t(i)];
    sum.add(j);
    verdict.mutable_at(i) = std::int8_t(j.verdict);
    t_ulp.mutable_at(i) = j.t_ulp;
    point_ulp.mutable_at(i) = j.point_ulp;
    angle.mutable_at(i) = j.angle_deg;
    uv_err.mutable_at(i) = j.uv_err;
    exact_hit.mutable_at(i) = j.exact.has_value();
    exact_t.mutable_at(i) = j.exact ? j.exact->hit.t : std::numeric_limits<double>::quiet_NaN();
    exact_object.mutable_at(i) = j.exact ? std::int64_t(j.exact->object) : -1;
    exact_prim.mutable_at(i) = j.exact ? j.exact->prim : -1;
    notes_out.append(j.note);
  }
  py::dict summary;
  for (int v = 0; v < validation::verdict_count; ++v)
    summary[validation::verdict_name(validation::Verdict(v))] = sum.counts[std::size_t(v)];
  summary["rays"] = sum.rays;
  summary["disagreements"] = sum.disagreements();
  summary["fallbacks"] = sum.fell_back;
  py::dict out;
  out["verdict"] = verdict;
  out["verdict_names"] = verdict_names();
  out["t_ulp"] = t_ulp;
  out["point_ulp"] = point_ulp;
  out["normal_deg"] = angle;
  out["uv_err"] = uv_err;
  out["exact_hit"] = exact_hit;
  out["exact_t"] = exact_t;
  out["exact_object"] = exact_object;
  out["exact_prim"] = exact_prim;
  out["note"] = notes_out;
  out["summary"] = summary;
  return out;
}

}  // namespace

PYBIND11_MODULE(raycert, m) {
  m.doc() = "Ray–primitive intersection with certified answers, and judging another tracer's hits (docs/python.md)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::class_<PyScene>(m, "Scene")
      .def_property_readonly("ids", [](const PyScene& s) {
        std::vector<std::string> ids;
        for (const Object& o : s.scene->objects) ids.push_back(o.id);
        return ids;
      })
      .def_property_readonly("path", [](const PyScene& s) { return s.path; })
      .def_property_readonly("precision", [](const PyScene& s) { return std::string(validation::precision_name(s.precision)); })
      .def("__len__", [](const PyScene& s) { return s.scene->objects.size(); })
      .def("__repr__", [](const PyScene& s) {
        return "<raycert.Scene '" + s.path + "', " + std::to_string(s.scene->objects.size()) + " objects>";
      });
  m.def("load_scene", &load_scene, py::arg("path"), py::arg("precision") = "float64",
        "Read a scene (JSON) or a Wavefront OBJ mesh; precision 'float32' rounds every number to float.");
  m.def("trace", &trace, py::arg("scene"), py::arg("origins"), py::arg("dirs"), py::arg("tmin") = py::none(),
        py::arg("tmax") = py::none(), py::arg("tier") = "certified", py::arg("mode") = "first", py::arg("outputs") = "t",
        py::arg("threads") = 0,
        "First (or any) hit of every ray: a dict of arrays hit, t, object, prim (and point, normal, uv as asked).");
  m.def("validate", &validate_arrays, py::arg("scene"), py::arg("origins"), py::arg("dirs"), py::arg("hit"), py::arg("t"),
        py::arg("tmin") = py::none(), py::arg("tmax") = py::none(), py::arg("object") = py::none(),
        py::arg("prim") = py::none(), py::arg("point") = py::none(), py::arg("normal") = py::none(),
        py::arg("uv") = py::none(), py::arg("precision") = "float64", py::arg("against") = "seen",
        py::arg("tol_ulp") = 4.0, py::arg("tol_angle") = py::none(), py::arg("tol_uv") = py::none(),
        py::arg("normal_sign") = "oriented", py::arg("threads") = 0,
        "Judge another tracer's first hits against the exact answer: a dict of arrays (verdict codes index "
        "verdict_names) and a summary.");
  m.attr("verdict_names") = verdict_names();
}
