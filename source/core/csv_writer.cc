#include <deal.II/base/exceptions.h>

#include <demfe/core/csv_writer.h>

namespace demfe::core
{
  CsvWriter::CsvWriter (const std::string              &filename,
                        const std::vector<std::string> &column_names)
      : out (filename)
      , columns (column_names.size ())
  {
    AssertThrow (
      out, dealii::ExcMessage ("cannot open '" + filename + "' for writing"));
    out.precision (12);
    for (std::size_t c = 0; c < column_names.size (); ++c)
      out << (c == 0 ? "" : ",") << column_names[c];
    out << '\n';
  }

  void
  CsvWriter::write_row (const std::vector<double> &values)
  {
    Assert (values.size () == columns,
            dealii::ExcDimensionMismatch (values.size (), columns));
    for (std::size_t c = 0; c < values.size (); ++c)
      out << (c == 0 ? "" : ",") << values[c];
    end_row ();
  }

  void
  CsvWriter::write_row_with_gaps (
    const std::vector<std::optional<double>> &values)
  {
    Assert (values.size () == columns,
            dealii::ExcDimensionMismatch (values.size (), columns));
    for (std::size_t c = 0; c < values.size (); ++c)
    {
      if (c > 0)
        out << ',';
      if (values[c])
        out << *values[c];
    }
    end_row ();
  }

  void
  CsvWriter::end_row ()
  {
    out << '\n';
    if (++rows_since_flush == 1000)
    {
      out.flush ();
      rows_since_flush = 0;
    }
  }

  std::size_t
  CsvWriter::n_columns () const
  {
    return columns;
  }
} // namespace demfe::core
