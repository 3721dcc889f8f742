#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/particle_file.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace demfe::dem
{
  template <int dim>
  std::vector<ParticleInput<dim>>
  read_particle_file (const std::string &file,
                      const std::string &key,
                      const unsigned int n_materials,
                      const double       temperature)
  {
    std::ifstream in (file);
    AssertThrow (in,
                 dealii::ExcMessage ("parameter '" + key + "' = '" + file +
                                     "': the file cannot be read"));
    const std::string zero_function = dim == 2 ? "0; 0" : "0; 0; 0";
    const std::string zero_moment   = dim == 2 ? "0" : "0; 0; 0";

    std::vector<ParticleInput<dim>> particles;
    std::string                     line;
    unsigned int                    line_number = 0;
    std::vector<double>             values;
    while (std::getline (in, line))
    {
      ++line_number;
      const std::string where = "parameter '" + key + "' = '" + file +
                                "', line " + std::to_string (line_number);
      for (char &c : line)
        if (c == ',' || c == ';' || c == '\t' || c == '\r')
          c = ' ';
      const std::size_t first = line.find_first_not_of (' ');
      if (first == std::string::npos || line[first] == '#')
        continue;
      // strtod: an order of magnitude faster than streams on 50,000 lines.
      values.clear ();
      const char *cursor  = line.c_str ();
      bool        numeric = true;
      for (;;)
      {
        while (*cursor == ' ')
          ++cursor;
        if (*cursor == '\0')
          break;
        char        *end   = nullptr;
        const double value = std::strtod (cursor, &end);
        if (end == cursor)
        {
          numeric = false;
          break;
        }
        values.push_back (value);
        cursor = end;
      }
      if (!numeric && particles.empty () && values.empty ())
        continue; // a header line
      AssertThrow (
        numeric && (values.size () == dim + 1 || values.size () == dim + 2),
        dealii::ExcMessage (where + ": expected " + std::to_string (dim + 1) +
                            " or " + std::to_string (dim + 2) +
                            " numbers (position, radius[, material]), got '" +
                            line + "'"));
      ParticleInput<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
      {
        AssertThrow (std::isfinite (values[d]),
                     dealii::ExcMessage (where + ": position is not finite"));
        p.position[d] = values[d];
      }
      const auto check =
        [&] (const char *what, const double value, const core::Range &range)
      {
        AssertThrow (
          range.contains (value),
          dealii::ExcMessage (
            where + ": " + what + " = " + core::format_number (value) +
            " is out of range; allowed range: " + range.to_string ()));
      };
      check ("radius", values[dim], core::Range::positive ());
      p.radius   = values[dim];
      p.material = 0;
      if (values.size () == dim + 2)
      {
        check ("material",
               values[dim + 1],
               core::Range::closed (0., n_materials - 1.));
        AssertThrow (
          values[dim + 1] == std::floor (values[dim + 1]),
          dealii::ExcMessage (where + ": material must be an integer"));
        p.material = static_cast<unsigned int> (values[dim + 1]);
      }
      p.force          = zero_function;
      p.moment         = zero_moment;
      p.motion         = PrescribedMotion::free;
      p.prescribed     = zero_function;
      p.fixed_rotation = false;
      p.temperature    = temperature;
      p.heat_source    = "0";
      particles.push_back (p);
    }
    return particles;
  }

  template std::vector<ParticleInput<2>>
  read_particle_file<2> (const std::string &,
                         const std::string &,
                         unsigned int,
                         double);
  template std::vector<ParticleInput<3>>
  read_particle_file<3> (const std::string &,
                         const std::string &,
                         unsigned int,
                         double);
} // namespace demfe::dem
