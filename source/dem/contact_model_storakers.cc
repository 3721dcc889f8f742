// Contact models of the storakers normal slot (see contact_model_for.h).
#include "contact_model_for.h"

namespace demfe::dem
{
  DEMFE_INSTANTIATE_CONTACT_MODELS (laws::StorakersSpring)
} // namespace demfe::dem
