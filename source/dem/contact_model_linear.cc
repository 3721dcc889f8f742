// Contact models of the linear normal slot (see contact_model_for.h).
#include "contact_model_for.h"

namespace demfe::dem
{
  DEMFE_INSTANTIATE_CONTACT_MODELS (laws::LinearSpring)
} // namespace demfe::dem
