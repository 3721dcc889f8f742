#ifndef demfe_coupling_application_h
#define demfe_coupling_application_h

#include <string>
#include <vector>

namespace demfe::coupling
{
  /// `demfe-coupled file.prm` runs the coupled problem;
  /// `demfe-coupled --print-parameters` prints the coupling keys.
  void
  run_application (const std::vector<std::string> &arguments);
} // namespace demfe::coupling

#endif
