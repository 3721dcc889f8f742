#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/particle_file.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

namespace demfe::dem
{
  namespace
  {
    /// The columns a particle file may hold, in the order of the full
    /// positional form: position, radius, velocity, angular velocity (about
    /// z in 2D), material.
    template <int dim>
    std::vector<std::string>
    column_names ()
    {
      if constexpr (dim == 2)
        return {"x", "y", "r", "vx", "vy", "wz", "material"};
      else
        return {
          "x", "y", "z", "r", "vx", "vy", "vz", "wx", "wy", "wz", "material"};
    }

    std::string
    joined (const std::vector<std::string> &names)
    {
      std::string out;
      for (const std::string &n : names)
        out += (out.empty () ? "" : ", ") + n;
      return out;
    }
  } // namespace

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
    const std::string zero_function      = dim == 2 ? "0; 0" : "0; 0; 0";
    const std::string zero_moment        = dim == 2 ? "0" : "0; 0; 0";
    const std::vector<std::string> names = column_names<dim> ();
    // Field indices of the named columns: radius, velocity, angular
    // velocity and material follow the position.
    const unsigned int radius = dim, velocity = dim + 1, angular = 2 * dim + 1,
                       material = names.size () - 1;

    // Room for one particle per line, counted first: grown by doubling,
    // the list of a 200,000-particle bed took a third more than it needs.
    // A stream that cannot seek back (a pipe) is read once, unreserved.
    std::vector<ParticleInput<dim>> particles;
    if (const std::streampos start = in.tellg (); start != std::streampos (-1))
    {
      particles.reserve (std::count (std::istreambuf_iterator<char> (in),
                                     std::istreambuf_iterator<char> (),
                                     '\n') +
                         1);
      in.clear ();
      in.seekg (start);
    }
    std::string         line, text;
    unsigned int        line_number = 0;
    std::vector<double> values;
    // The field of each column, from a header line; empty: positional.
    std::vector<unsigned int> header;
    std::vector<unsigned int> positional;
    std::vector<double>       field (names.size ());
    while (std::getline (in, line))
    {
      ++line_number;
      // Spreadsheets may save UTF-8 with a byte order mark before the header.
      if (line_number == 1 && line.rfind ("\xEF\xBB\xBF", 0) == 0)
        line.erase (0, 3);
      const std::string where = "parameter '" + key + "' = '" + file +
                                "', line " + std::to_string (line_number);
      // Separators become blanks in a copy; messages quote the line.
      text = line;
      for (char &c : text)
        if (c == ',' || c == ';' || c == '\t' || c == '\r')
          c = ' ';
      const std::size_t first = text.find_first_not_of (' ');
      if (first == std::string::npos || text[first] == '#')
        continue;
      {
        // Commas and semicolons end fields: two with nothing between, or
        // one at either end of the line, leave a field empty, which the
        // blanks above would hide (the next values would shift columns).
        bool         open   = false;
        bool         empty  = false;
        unsigned int column = 1;
        for (const char c : line)
          if (c == ',' || c == ';')
          {
            empty = empty || !open;
            if (empty)
              break;
            open = false;
            ++column;
          }
          else if (c != ' ' && c != '\t' && c != '\r')
            open = true;
        empty = empty || (column > 1 && !open);
        AssertThrow (!empty,
                     dealii::ExcMessage (where + ": field " +
                                         std::to_string (column) +
                                         " is empty ('" + line +
                                         "'); allowed: a value in every "
                                         "field"));
      }
      // strtod: an order of magnitude faster than streams on 50,000 lines.
      values.clear ();
      const char *cursor  = text.c_str ();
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
      if (!numeric && particles.empty () && values.empty () && header.empty ())
      {
        // A header names the columns, in any order and any subset that
        // holds the position and the radius.
        std::istringstream tokens (text);
        std::string        name;
        while (tokens >> name)
        {
          for (char &c : name)
            c = std::tolower (static_cast<unsigned char> (c));
          if (name == "radius")
            name = "r";
          const auto column = std::find (names.begin (), names.end (), name);
          AssertThrow (
            column != names.end (),
            dealii::ExcMessage (
              where + ": unknown column '" + name +
              "' in the header; allowed columns: " + joined (names)));
          const unsigned int f = column - names.begin ();
          AssertThrow (std::find (header.begin (), header.end (), f) ==
                         header.end (),
                       dealii::ExcMessage (where + ": column '" + name +
                                           "' appears twice in the header"));
          header.push_back (f);
        }
        for (unsigned int f = 0; f <= radius; ++f)
          AssertThrow (
            std::find (header.begin (), header.end (), f) != header.end (),
            dealii::ExcMessage (
              where + ": the header lacks the column '" + names[f] +
              "' (required: " +
              joined ({names.begin (), names.begin () + radius + 1}) + ")"));
        continue;
      }
      const std::vector<unsigned int> *fields = &header;
      if (header.empty ())
      {
        // Without a header the count of numbers tells the form: position
        // and radius, then optionally velocity and angular velocity, then
        // optionally the material.
        const std::size_t n          = values.size ();
        const bool        short_form = n == radius + 1 || n == radius + 2;
        const bool        full_form  = n == material || n == material + 1;
        AssertThrow (
          numeric && (short_form || full_form),
          dealii::ExcMessage (
            where + ": expected " + std::to_string (radius + 1) + " or " +
            std::to_string (radius + 2) + " numbers (" +
            joined ({names.begin (), names.begin () + radius + 1}) +
            "[, material]) or " + std::to_string (material) + " or " +
            std::to_string (material + 1) + " (" +
            joined ({names.begin (), names.end () - 1}) +
            "[, material]), or a header line naming the columns; got '" + line +
            "'"));
        positional.clear ();
        const unsigned int n_kinematic = short_form ? radius + 1 : material;
        for (unsigned int f = 0; f < n_kinematic; ++f)
          positional.push_back (f);
        if (n > n_kinematic)
          positional.push_back (material);
        fields = &positional;
      }
      else
        AssertThrow (numeric && values.size () == header.size (),
                     dealii::ExcMessage (
                       where + ": expected " + std::to_string (header.size ()) +
                       " numbers, one per column of the header, got '" + line +
                       "'"));

      std::fill (field.begin (), field.end (), 0.);
      for (unsigned int c = 0; c < fields->size (); ++c)
        field[(*fields)[c]] = values[c];
      const auto finite =
        [&] (const unsigned int begin, const unsigned int end, const char *what)
      {
        for (unsigned int f = begin; f < end; ++f)
          AssertThrow (
            std::isfinite (field[f]),
            dealii::ExcMessage (where + ": " + what + " is not finite"));
      };
      finite (0, dim, "position");
      finite (velocity, angular, "velocity");
      finite (angular, material, "angular velocity");
      const auto check =
        [&] (const char *what, const double value, const core::Range &range)
      {
        AssertThrow (
          range.contains (value),
          dealii::ExcMessage (
            where + ": " + what + " = " + core::format_number (value) +
            " is out of range; allowed range: " + range.to_string ()));
      };
      check ("radius", field[radius], core::Range::positive ());
      check ("material",
             field[material],
             core::Range::closed (0., n_materials - 1.));
      AssertThrow (
        field[material] == std::floor (field[material]),
        dealii::ExcMessage (where + ": material must be an integer"));

      ParticleInput<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
      {
        p.position[d] = field[d];
        p.velocity[d] = field[velocity + d];
      }
      for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
        p.angular_velocity[d] = field[angular + d];
      p.radius         = field[radius];
      p.material       = static_cast<unsigned int> (field[material]);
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

  template <int dim>
  void
  write_particle_file (const std::string                         &file,
                       const Particles<dim>                      &p,
                       const std::vector<dealii::Tensor<1, dim>> &velocity,
                       const std::vector<AngularVector<dim>> &angular_velocity)
  {
    AssertThrow (velocity.size () == p.size () &&
                   angular_velocity.size () == p.size (),
                 dealii::ExcMessage ("write_particle_file: one velocity and "
                                     "one angular velocity per particle"));
    const std::string temporary = file + ".tmp";
    {
      std::ofstream out (temporary);
      AssertThrow (
        out,
        dealii::ExcMessage ("cannot open '" + temporary + "' for writing"));
      out << joined (column_names<dim> ()) << '\n';
      // 17 significant digits: every double survives the round trip.
      char       number[32];
      const auto put = [&] (const double value, const char separator)
      {
        std::snprintf (number, sizeof (number), "%.17g", value);
        out << number << separator;
      };
      for (std::uint64_t global_id = 0; global_id < p.next_id; ++global_id)
      {
        const std::optional<unsigned int> index = p.index_of (global_id);
        if (!index)
          continue; // removed
        const unsigned int i = *index;
        for (unsigned int d = 0; d < dim; ++d)
          put (p.position[i][d], ',');
        put (p.radius[i], ',');
        for (unsigned int d = 0; d < dim; ++d)
          put (velocity[i][d], ',');
        for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
          put (angular_velocity[i][d], ',');
        out << p.material[i] << '\n';
      }
      AssertThrow (out,
                   dealii::ExcMessage ("cannot write '" + temporary + "'"));
    }
    AssertThrow (std::rename (temporary.c_str (), file.c_str ()) == 0,
                 dealii::ExcMessage ("cannot rename '" + temporary + "' to '" +
                                     file + "'"));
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
  template void
  write_particle_file<2> (const std::string &,
                          const Particles<2> &,
                          const std::vector<dealii::Tensor<1, 2>> &,
                          const std::vector<AngularVector<2>> &);
  template void
  write_particle_file<3> (const std::string &,
                          const Particles<3> &,
                          const std::vector<dealii::Tensor<1, 3>> &,
                          const std::vector<AngularVector<3>> &);
} // namespace demfe::dem
