// How often the implicit surface's root search hit its work limit (implicit_work_limit
// interval evaluations per ray, implicit_search.h), in this process, every tier and thread
// together: `raycert trace` names the limit when it was reached. And how certified's
// narrowings went.
#pragma once

namespace raycert {

[[nodiscard]] long implicit_work_limit_hits();
void count_implicit_work_limit_hit();

// How certified narrowed its isolated roots, in this process: on double-double balls, or,
// where those stalled, in MPFI (a test keeps the first the rule).
struct ImplicitNarrowings {
  long on_balls = 0, in_mpfi = 0;
};
[[nodiscard]] ImplicitNarrowings implicit_narrowings();
void count_implicit_narrowing(bool on_balls);

}  // namespace raycert
