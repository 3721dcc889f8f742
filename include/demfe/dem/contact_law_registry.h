#ifndef demfe_dem_contact_law_registry_h
#define demfe_dem_contact_law_registry_h

#include <deal.II/base/exceptions.h>

#include <demfe/dem/contact_law.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/laws/hertz.h>
#include <demfe/dem/laws/hunt_crossley.h>
#include <demfe/dem/laws/linear_dashpot.h>
#include <demfe/dem/laws/linear_spring.h>
#include <demfe/dem/laws/mindlin.h>
#include <demfe/dem/laws/regularized_coulomb.h>
#include <demfe/dem/laws/storakers.h>
#include <demfe/dem/laws/thornton.h>
#include <demfe/dem/laws/walton_braun.h>

#include <string>
#include <utility>
#include <vector>

namespace demfe::dem
{
  /**
   * The registry of contact-law choices: the one place that maps prm strings
   * to enums and enums to slot types. Adding a law means adding its enum value
   * (contact_law_input.h), its string here and its case in the matching
   * with_*() below; every combination is then instantiated without further
   * edits. A new normal slot also gets its one-line instantiation file
   * source/dem/contact_model_<slot>.cc, so the compositions compile in
   * parallel.
   */
  template <typename Enum>
  const std::vector<std::pair<std::string, Enum>> &
  choices ();

  template <>
  inline const std::vector<std::pair<std::string, NormalForceModel>> &
  choices<NormalForceModel> ()
  {
    static const std::vector<std::pair<std::string, NormalForceModel>> c = {
      {"linear", NormalForceModel::linear},
      {"hertz", NormalForceModel::hertz},
      {"walton_braun", NormalForceModel::walton_braun},
      {"thornton", NormalForceModel::thornton},
      {"storakers", NormalForceModel::storakers}};
    return c;
  }

  template <>
  inline const std::vector<std::pair<std::string, NormalDampingModel>> &
  choices<NormalDampingModel> ()
  {
    static const std::vector<std::pair<std::string, NormalDampingModel>> c = {
      {"none", NormalDampingModel::none},
      {"linear", NormalDampingModel::linear},
      {"hunt_crossley", NormalDampingModel::hunt_crossley}};
    return c;
  }

  template <>
  inline const std::vector<std::pair<std::string, TangentialForceModel>> &
  choices<TangentialForceModel> ()
  {
    static const std::vector<std::pair<std::string, TangentialForceModel>> c = {
      {"none", TangentialForceModel::none},
      {"coulomb", TangentialForceModel::coulomb},
      {"mindlin", TangentialForceModel::mindlin}};
    return c;
  }

  template <>
  inline const std::vector<std::pair<std::string, RollingResistanceModel>> &
  choices<RollingResistanceModel> ()
  {
    static const std::vector<std::pair<std::string, RollingResistanceModel>> c =
      {{"none", RollingResistanceModel::none},
       {"elastic_plastic", RollingResistanceModel::elastic_plastic}};
    return c;
  }

  template <>
  inline const std::vector<std::pair<std::string, DampingInput>> &
  choices<DampingInput> ()
  {
    static const std::vector<std::pair<std::string, DampingInput>> c = {
      {"restitution", DampingInput::restitution},
      {"ratio", DampingInput::ratio}};
    return c;
  }

  template <>
  inline const std::vector<std::pair<std::string, WaltonBraunUnloading>> &
  choices<WaltonBraunUnloading> ()
  {
    static const std::vector<std::pair<std::string, WaltonBraunUnloading>> c = {
      {"constant", WaltonBraunUnloading::constant},
      {"force", WaltonBraunUnloading::force},
      {"overlap", WaltonBraunUnloading::overlap}};
    return c;
  }

  /// "a|b|c", for dealii::Patterns::Selection.
  template <typename Enum>
  std::string
  selection_pattern ()
  {
    std::string s;
    for (const auto &[name, value] : choices<Enum> ())
      s += (s.empty () ? "" : "|") + name;
    return s;
  }

  template <typename Enum>
  Enum
  parse_choice (const std::string &key, const std::string &text)
  {
    for (const auto &[name, value] : choices<Enum> ())
      if (name == text)
        return value;
    AssertThrow (false,
                 dealii::ExcMessage ("parameter '" + key + "' = '" + text +
                                     "' is not one of " +
                                     selection_pattern<Enum> ()));
    return choices<Enum> ().front ().second;
  }

  template <typename Enum>
  std::string
  name_of (const Enum value)
  {
    for (const auto &[name, v] : choices<Enum> ())
      if (v == value)
        return name;
    return "unknown";
  }

  template <typename F>
  decltype (auto)
  with_normal (const NormalForceModel m, F &&f)
  {
    switch (m)
    {
    case NormalForceModel::hertz:
      return f (laws::HertzSpring{});
    case NormalForceModel::walton_braun:
      return f (laws::WaltonBraunSpring{});
    case NormalForceModel::thornton:
      return f (laws::ThorntonSpring{});
    case NormalForceModel::storakers:
      return f (laws::StorakersSpring{});
    case NormalForceModel::linear:
      break;
    }
    return f (laws::LinearSpring{});
  }

  template <typename F>
  decltype (auto)
  with_damping (const ContactLawInput &input, F &&f)
  {
    switch (input.choice.damping)
    {
    case NormalDampingModel::none:
      return f (laws::NoDamping{});
    case NormalDampingModel::hunt_crossley:
      if (input.hunt_crossley_p == 0.25 && input.hunt_crossley_q == 1.)
        return f (laws::TsujiDashpot{});
      return f (laws::HuntCrossleyDashpot{});
    case NormalDampingModel::linear:
      break;
    }
    return f (laws::LinearDashpot{});
  }

  template <typename F>
  decltype (auto)
  with_tangential (const TangentialForceModel m, F &&f)
  {
    switch (m)
    {
    case TangentialForceModel::none:
      return f (laws::Frictionless{});
    case TangentialForceModel::mindlin:
      return f (laws::MindlinTangential{});
    case TangentialForceModel::coulomb:
      break;
    }
    return f (laws::RegularizedCoulomb{});
  }

  template <typename F>
  decltype (auto)
  with_rolling (const RollingResistanceModel m, F &&f)
  {
    switch (m)
    {
    case RollingResistanceModel::elastic_plastic:
      return f (laws::RollingResistance{});
    case RollingResistanceModel::none:
      break;
    }
    return f (laws::NoRollingResistance{});
  }
} // namespace demfe::dem

#endif
