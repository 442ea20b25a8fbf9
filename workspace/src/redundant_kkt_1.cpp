// The stationary pieces with 1 cable at T, for 8 cables (redundant_kkt_pieces.hpp).
#include "redundant_kkt_pieces.hxx"

namespace catena::workspace::detail::pieces {

CATENA_PIECES_K(, 8, 1)

}  // namespace catena::workspace::detail::pieces
