// How often the implicit surface's root search hit its work limit (implicit_work_limit
// interval evaluations per ray, implicit_search.h), in this process, every tier and thread
// together: `raycert trace` names the limit when it was reached.
#pragma once

namespace raycert {

[[nodiscard]] long implicit_work_limit_hits();
void count_implicit_work_limit_hit();

}  // namespace raycert
