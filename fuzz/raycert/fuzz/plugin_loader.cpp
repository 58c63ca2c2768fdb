#include "raycert/fuzz/plugin_loader.h"

#include <dlfcn.h>

#include <vector>

#include "raycert/core/error.h"
#include "raycert/plugin.h"
#include "raycert/scene/scene_io.h"

namespace raycert::fuzz {

class Plugin {
 public:
  explicit Plugin(const std::string& path) : path_(path) {
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) throw InputError(path, std::string("cannot load the plug-in: ") + dlerror());
    abi_ = sym<raycert_plugin_abi_fn>("raycert_plugin_abi");
    name_ = sym<raycert_plugin_name_fn>("raycert_plugin_name");
    supports_ = sym<raycert_plugin_supports_fn>("raycert_plugin_supports");
    intersect_ = sym<raycert_plugin_intersect_fn>("raycert_plugin_intersect");
    if (abi_() != RAYCERT_PLUGIN_ABI)
      throw InputError(path, "the plug-in speaks ABI " + std::to_string(abi_()) + ", raycert " +
                                 std::to_string(RAYCERT_PLUGIN_ABI));
  }
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;
  ~Plugin() {
    if (handle_) dlclose(handle_);
  }
  [[nodiscard]] std::string name() const { return name_() ? name_() : "plugin"; }

  // The object in the ABI's terms; the buffers live in `keep`.
  struct Shape {
    raycert_shape s{};
    std::vector<double> params;
    std::string json, type;
  };
  static void describe(const Object& o, Shape& out) {
    out.params.clear();
    int type = 0;
    std::visit(
        [&](const auto& sh) {
          using T = ShapeTraits<std::decay_t<decltype(sh)>>;
          type = T::plugin_type;
          T::plugin_params(sh, out.params);
        },
        o.shape);
    out.json = object_json(o);
    out.type = shape_type_name(o.shape);
    out.s.type = type;
    out.s.type_name = out.type.c_str();
    out.s.params = out.params.data();
    out.s.n_params = out.params.size();
    out.s.transform = o.transform ? o.transform->m.data() : nullptr;
    out.s.json = out.json.c_str();
  }

  [[nodiscard]] bool supports(const Object& o) const {
    if (o.is_csg()) return false;  // the plug-in ABI describes primitives only
    Shape sh;
    describe(o, sh);
    return supports_(&sh.s) == 1;
  }

  [[nodiscard]] std::optional<Hit> intersect(const Object& o, const Ray& r) const {
    Shape sh;
    describe(o, sh);
    raycert_ray ray{{r.origin.x, r.origin.y, r.origin.z}, {r.dir.x, r.dir.y, r.dir.z}, r.tmin, r.tmax};
    raycert_hit h{};
    const int rc = intersect_(&sh.s, &ray, &h);
    if (rc < 0) throw std::runtime_error(path_ + ": the plug-in reported an error");
    if (rc == 0) return std::nullopt;
    Hit out;
    out.t = h.t;
    out.has = out::t | (h.has & (out::point | out::normal | out::uv));
    out.point = {h.point[0], h.point[1], h.point[2]};
    out.normal = {h.normal[0], h.normal[1], h.normal[2]};
    out.u = h.u;
    out.v = h.v;
    return out;
  }

 private:
  template <class F>
  F sym(const char* name) {
    void* p = dlsym(handle_, name);
    if (!p) throw InputError(path_, std::string("the plug-in does not export ") + name);
    return reinterpret_cast<F>(p);
  }
  std::string path_;
  void* handle_ = nullptr;
  raycert_plugin_abi_fn abi_ = nullptr;
  raycert_plugin_name_fn name_ = nullptr;
  raycert_plugin_supports_fn supports_ = nullptr;
  raycert_plugin_intersect_fn intersect_ = nullptr;
};

Subject load_plugin(const std::string& path) {
  auto p = std::make_shared<Plugin>(path);
  Subject s;
  s.name = p->name();
  s.call = [p](const Object& o, const Ray& r, Query) { return p->intersect(o, r); };
  s.supports = [p](const Object& o) { return p->supports(o); };
  return s;
}

}  // namespace raycert::fuzz
