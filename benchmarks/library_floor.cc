// The memory floor of the packing benchmark (doc/benchmarks.md, "What
// limits it"): a program that links Debian's libdeal.ii, as demfe-dem does,
// and reads one parameter with deal.II's ParameterHandler, as every demfe
// input is read. Its peak resident memory is what loading the library costs
// before any particle exists.

#include <deal.II/base/parameter_handler.h>

#include <iostream>

int
main ()
{
  dealii::ParameterHandler prm;
  prm.declare_entry ("Time step", "1e-5", dealii::Patterns::Double (0.));
  prm.parse_input_from_string ("set Time step = 2e-5");
  std::cout << "Time step = " << prm.get_double ("Time step") << '\n';
  return 0;
}
