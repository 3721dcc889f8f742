#ifndef demfe_source_dem_contact_model_for_h
#define demfe_source_dem_contact_model_for_h

// The contact models of one normal slot with every damping, tangential and
// rolling slot. Each normal slot is instantiated in its own
// contact_model_<slot>.cc, so that the compositions compile in parallel.

#include <demfe/dem/contact_law_registry.h>
#include <demfe/dem/contact_loop.h>
#include <demfe/dem/contact_model.h>

// The digest of what -march=native enables on the build machine
// (CMakeLists.txt), put into the preprocessed source: ccache's preprocessor
// mode hashes that, not the -D options, and must not hand objects built for
// one CPU to another.
#ifdef DEMFE_NATIVE_TARGET
#define DEMFE_STRING_OF_(x) #x
#define DEMFE_STRING_OF(x) DEMFE_STRING_OF_ (x)
namespace demfe::dem
{
  [[maybe_unused]] inline constexpr char native_target[] =
    DEMFE_STRING_OF (DEMFE_NATIVE_TARGET);
}
#endif

namespace demfe::dem
{
  template <int dim, typename Normal>
  std::unique_ptr<ContactModel<dim>>
  make_contact_model_for (const std::vector<Material> &materials,
                          const ContactLawInput       &input)
  {
    return with_damping (
      input,
      [&] (auto damping)
      {
        return with_tangential (
          input.choice.tangential,
          [&] (auto tangential)
          {
            return with_rolling (
              input.choice.rolling,
              [&] (auto rolling) -> std::unique_ptr<ContactModel<dim>>
              {
                using Law = ContactLaw<dim,
                                       Normal,
                                       decltype (damping),
                                       decltype (tangential),
                                       decltype (rolling)>;
                return std::make_unique<ContactLoop<dim, Law>> (materials,
                                                                input);
              });
          });
      });
  }
} // namespace demfe::dem

#define DEMFE_INSTANTIATE_CONTACT_MODELS(Normal)                               \
  template std::unique_ptr<ContactModel<2>>                                    \
  make_contact_model_for<2, Normal> (const std::vector<Material> &,            \
                                     const ContactLawInput &);                 \
  template std::unique_ptr<ContactModel<3>>                                    \
  make_contact_model_for<3, Normal> (const std::vector<Material> &,            \
                                     const ContactLawInput &);

#endif
