// The verifier in outward-rounded double intervals (precision 53).
#include "run.hpp"
#include "run_piece.hxx"

namespace catena::verify::detail {

void run_items(const Context& ctx, std::vector<ItemResult>& out) { Runner<Interval, 6>(ctx).run(out); }

}  // namespace catena::verify::detail
