// The pieces and border items of the verifier in MPFR intervals, 8 cables (as
// verify_interval_8_piece.cpp).
#include "run_border.hxx"
#include "run_piece.hxx"

namespace catena::verify::detail {

template ItemResult Runner<MpfrInterval, 8>::piece(std::size_t, std::size_t);
template ItemResult Runner<MpfrInterval, 8>::border_item(std::size_t) const;

}  // namespace catena::verify::detail
