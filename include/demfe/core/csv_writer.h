#ifndef demfe_core_csv_writer_h
#define demfe_core_csv_writer_h

#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace demfe::core
{
  /**
   * @brief A time-series table written row by row (history.csv). Numbers are
   * written with 12 significant digits; the file is flushed regularly so that
   * an interrupted run keeps what it had computed.
   */
  class CsvWriter
  {
  public:
    CsvWriter (const std::string              &filename,
               const std::vector<std::string> &columns);

    void
    write_row (const std::vector<double> &values);

    /// The same with missing values (a probed particle that was removed),
    /// written as empty cells.
    void
    write_row_with_gaps (const std::vector<std::optional<double>> &values);

    std::size_t
    n_columns () const;

  private:
    void
    end_row ();

    std::ofstream out;
    std::size_t   columns;
    std::size_t   rows_since_flush = 0;
  };
} // namespace demfe::core

#endif
