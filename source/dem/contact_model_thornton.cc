// Contact models of the thornton normal slot (see contact_model_for.h).
#include "contact_model_for.h"

namespace demfe::dem
{
  DEMFE_INSTANTIATE_CONTACT_MODELS (laws::ThorntonSpring)
} // namespace demfe::dem
