// Contact models of the hertz normal slot (see contact_model_for.h).
#include "contact_model_for.h"

namespace demfe::dem
{
  DEMFE_INSTANTIATE_CONTACT_MODELS (laws::HertzSpring)
} // namespace demfe::dem
