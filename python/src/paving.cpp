// catena.pave: the certified paving of a slice, when this build has the paving library.
#include "common.hpp"

namespace catena::python {

void bind_paving(nb::module_& m) { m.attr("has_paving") = false; }

}  // namespace catena::python
