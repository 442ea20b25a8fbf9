// The model's instantiation catalogue (model.txx): compiled here once.
#include "catena/robots/model.txx"

namespace catena {

CATENA_MODEL_CATALOGUE()

}  // namespace catena
