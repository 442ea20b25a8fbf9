// The verifier in MPFR intervals at the chosen precision (each OpenMP worker sets its own).
#include "run.hpp"
#include "run_piece.hxx"

namespace catena::verify::detail {

void run_items_mpfr(const Context& ctx, std::vector<ItemResult>& out) { Runner<MpfrInterval, 6>(ctx).run(out); }

}  // namespace catena::verify::detail
