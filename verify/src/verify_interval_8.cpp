// The verifier in outward-rounded double intervals, 8 cables (three leading cables per arc): the
// passes and the point items; the pieces and border items are verify_interval_8_piece.cpp's.
#include "run.hpp"

namespace catena::verify::detail {

void run_items_8(const Context& ctx, std::vector<ItemResult>& out) { Runner<Interval, 8>(ctx).run(out); }

}  // namespace catena::verify::detail
