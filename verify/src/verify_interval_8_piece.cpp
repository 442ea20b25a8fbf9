// The pieces and border items of the verifier in outward-rounded double intervals, 8 cables: in
// a file of their own, so that neither file needs 2 GB of compiler memory.
#include "run_border.hxx"
#include "run_piece.hxx"

namespace catena::verify::detail {

template ItemResult Runner<Interval, 8>::piece(std::size_t, std::size_t);
template ItemResult Runner<Interval, 8>::border_item(std::size_t) const;

}  // namespace catena::verify::detail
