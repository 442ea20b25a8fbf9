// The stationary pieces with 2 cables at T, for 8 cables (redundant_kkt_pieces.hpp).
#include "redundant_kkt_pieces.hxx"

namespace catena::workspace::detail::pieces {

CATENA_PIECES_K(, 8, 2)

}  // namespace catena::workspace::detail::pieces
