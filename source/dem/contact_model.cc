#include <demfe/dem/contact_law_registry.h>
#include <demfe/dem/contact_model.h>

namespace demfe::dem
{
  // Defined in contact_model_for.h, instantiated in contact_model_<slot>.cc.
  template <int dim, typename Normal>
  std::unique_ptr<ContactModel<dim>>
  make_contact_model_for (const std::vector<Material> &materials,
                          const ContactLawInput       &input);

  template <int dim>
  std::unique_ptr<ContactModel<dim>>
  make_contact_model (const std::vector<Material> &materials,
                      const ContactLawInput       &input)
  {
    return with_normal (
      input.choice.normal,
      [&] (auto normal) {
        return make_contact_model_for<dim, decltype (normal)> (materials,
                                                               input);
      });
  }

  template std::unique_ptr<ContactModel<2>>
  make_contact_model<2> (const std::vector<Material> &,
                         const ContactLawInput &);
  template std::unique_ptr<ContactModel<3>>
  make_contact_model<3> (const std::vector<Material> &,
                         const ContactLawInput &);
} // namespace demfe::dem
