// The widths of robust's root enclosures on the implicit families' fuzz sets: per family and
// generator, the decided first hits and the largest enclosure width 2·t_err (absolute and
// relative to |t|), the undecided ones and their largest region. Not a timing: a table.
//   build/release/bench/implicit_enclosures [rays per generator, default 1000]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "raycert/scene/trace.h"
#include "raycert/sets/families.h"
#include "raycert/sets/implicit_sets.h"

using namespace raycert;

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 1000;
  std::printf("| family | generator | rays | decided | max width | max width / |t| | undecided | max undecided width |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& fam : sets::families()) {
    bool imp = false;
    for (auto k : sets::all_implicit_kinds) imp = imp || fam.name == sets::implicit_kind_name(k);
    if (!imp) continue;
    for (const auto& g : fam.generators) {
      double max_dec = 0, max_dec_rel = 0, max_und = 0;
      long dec = 0, und = 0, rays = 0;
      for (long b = 0; b < n / 16; ++b) {
        const auto set = g.make(1000 + b, 16);
        for (const auto& it : set.items) {
          try {
            validate(it.ray);
          } catch (const InputError&) {
            continue;  // raw-bits: not a valid ray
          }
          ++rays;
          const auto h = floating::intersect(set.objects[it.object], it.ray, Query{}, Tier::robust);
          if (!h) continue;
          if (h->undecided) {
            ++und;
            max_und = std::max(max_und, 2 * h->t_err);
          } else {
            ++dec;
            max_dec = std::max(max_dec, 2 * h->t_err);
            max_dec_rel = std::max(max_dec_rel, 2 * h->t_err / std::fabs(h->t));
          }
        }
      }
      std::printf("| %s | %s | %ld | %ld | %.3g | %.3g | %ld | %.3g |\n", fam.name.c_str(), g.name.c_str(), rays, dec,
                  max_dec, max_dec_rel, und, max_und);
    }
  }
}
