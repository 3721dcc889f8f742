// Contact models of the walton_braun normal slot (see contact_model_for.h).
#include "contact_model_for.h"

namespace demfe::dem
{
  DEMFE_INSTANTIATE_CONTACT_MODELS (laws::WaltonBraunSpring)
} // namespace demfe::dem
