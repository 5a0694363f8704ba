// The header compiles as C++ too (hosts such as Rhino plug-ins include it from C++).
#include "springgrid.h"

static_assert(SG_OK == 0 && SG_PANIC == 7, "status numbers are fixed");

int main() {
    sg_status (*generate)(const sg_surface *, const sg_generate_options *, sg_progress_fn, void *,
                          sg_grid_result **) = sg_generate;
    return generate == nullptr;
}
