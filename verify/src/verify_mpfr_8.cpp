// The verifier in MPFR intervals, 8 cables: the passes and the point items; the
// pieces and border items are verify_mpfr_8_piece.cpp's.
#include "run.hpp"

namespace catena::verify::detail {

void run_items_mpfr_8(const Context& ctx, std::vector<ItemResult>& out) { Runner<MpfrInterval, 8>(ctx).run(out); }

}  // namespace catena::verify::detail
