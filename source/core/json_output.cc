#include <deal.II/base/exceptions.h>

#include <demfe/core/json_output.h>

#include <cstdio>
#include <fstream>

namespace demfe::core
{
  void
  write_json (const std::string &filename, const nlohmann::json &data)
  {
    const std::string temporary = filename + ".tmp";
    {
      std::ofstream out (temporary);
      AssertThrow (
        out,
        dealii::ExcMessage ("cannot open '" + temporary + "' for writing"));
      out << data.dump (2) << '\n';
      AssertThrow (out,
                   dealii::ExcMessage ("cannot write '" + temporary + "'"));
    }
    AssertThrow (std::rename (temporary.c_str (), filename.c_str ()) == 0,
                 dealii::ExcMessage ("cannot rename '" + temporary + "' to '" +
                                     filename + "'"));
  }

  nlohmann::json
  read_json (const std::string &filename)
  {
    std::ifstream in (filename);
    AssertThrow (in, dealii::ExcMessage ("cannot open '" + filename + "'"));
    return nlohmann::json::parse (in);
  }
} // namespace demfe::core
