#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <demfe/core/prm_scope.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace demfe::core
{
  PrmScope::PrmScope (dealii::ParameterHandler &prm, const std::string &name)
      : prm (prm)
      , full_path (name)
  {
    prm.enter_subsection (name);
  }

  PrmScope::PrmScope (PrmScope &parent, const std::string &name)
      : prm (parent.prm)
      , full_path (parent.full_path + "/" + name)
  {
    prm.enter_subsection (name);
  }

  PrmScope::~PrmScope ()
  {
    prm.leave_subsection ();
  }

  std::string
  PrmScope::path (const std::string &key) const
  {
    return full_path + "/" + key;
  }

  std::string
  PrmScope::get (const std::string &key) const
  {
    return prm.get (key);
  }

  bool
  PrmScope::get_bool (const std::string &key) const
  {
    return prm.get_bool (key);
  }

  long int
  PrmScope::get_integer (const std::string &key) const
  {
    return prm.get_integer (key);
  }

  double
  PrmScope::get_double (const std::string &key) const
  {
    try
    {
      return prm.get_double (key);
    }
    catch (const std::exception &)
    {
      // deal.II's "Can't convert" names neither the key nor why (a value
      // below the smallest normal double, 1e-310, say): this does.
      return parse_number (path (key), prm.get (key));
    }
  }

  double
  PrmScope::get_double (const std::string &key, const Range &range) const
  {
    const double value = get_double (key);
    check_parameter (path (key), value, range);
    return value;
  }

  template <int n>
  dealii::Tensor<1, n>
  PrmScope::get_tensor (const std::string &key) const
  {
    const std::vector<std::string> items =
      dealii::Utilities::split_string_list (prm.get (key), ',');
    AssertThrow (items.size () == n,
                 dealii::ExcMessage ("parameter '" + path (key) + "' = '" +
                                     prm.get (key) + "' must have exactly " +
                                     std::to_string (n) +
                                     " comma separated components"));
    dealii::Tensor<1, n> t;
    for (unsigned int d = 0; d < n; ++d)
    {
      t[d] =
        parse_number (path (key) + "[" + std::to_string (d) + "]", items[d]);
    }
    return t;
  }

  dealii::ParameterHandler &
  PrmScope::handler () const
  {
    return prm;
  }

  void
  read_parameter_file (dealii::ParameterHandler &prm,
                       const std::string        &filename,
                       const bool                skip_undefined)
  {
    AssertThrow (std::filesystem::is_regular_file (filename),
                 dealii::ExcMessage ("parameter file '" + filename +
                                     "' does not exist or is not a file"));
    // deal.II resolves "include other.prm" against the working directory;
    // resolve it against the including file's directory, as a user expects.
    const std::filesystem::path directory =
      std::filesystem::path (filename).parent_path ();
    std::ifstream      in (filename);
    std::ostringstream text;
    std::string        line;
    while (std::getline (in, line))
    {
      std::istringstream words (line);
      std::string        keyword, target;
      words >> keyword >> target;
      if ((keyword == "include" || keyword == "INCLUDE") && !target.empty () &&
          std::filesystem::path (target).is_relative ())
        line = "include " + (directory / target).string ();
      text << line << '\n';
    }
    std::istringstream stream (text.str ());
    prm.parse_input (stream, filename, "", skip_undefined);
  }

  template dealii::Tensor<1, 1>
  PrmScope::get_tensor<1> (const std::string &) const;
  template dealii::Tensor<1, 2>
  PrmScope::get_tensor<2> (const std::string &) const;
  template dealii::Tensor<1, 3>
  PrmScope::get_tensor<3> (const std::string &) const;
  void
  set_by_path (dealii::ParameterHandler &prm,
               const std::string        &path,
               const std::string        &value)
  {
    const std::vector<std::string> parts =
      dealii::Utilities::split_string_list (path, '/');
    for (unsigned int i = 0; i + 1 < parts.size (); ++i)
      prm.enter_subsection (parts[i]);
    prm.set (parts.back (), value);
    for (unsigned int i = 0; i + 1 < parts.size (); ++i)
      prm.leave_subsection ();
  }
} // namespace demfe::core
