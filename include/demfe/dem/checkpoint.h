#ifndef demfe_dem_checkpoint_h
#define demfe_dem_checkpoint_h

#include <deal.II/base/exceptions.h>

#include <demfe/dem/particles.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace demfe::dem
{
  class CheckpointWriter;

  /// Whether a record lists its members for checkpoints, as
  /// `template <typename Archive, typename Record> static void
  /// checkpoint_fields (Archive &a, Record &r) { a.fields (r.x, ...); }`.
  /// A record with padding bytes must: they are undefined, and written as
  /// bytes they would make two runs' checkpoints differ.
  template <typename T, typename = void>
  struct lists_checkpoint_fields : std::false_type
  {
  };

  template <typename T>
  struct lists_checkpoint_fields<
    T,
    std::void_t<decltype (T::checkpoint_fields (
      std::declval<CheckpointWriter &> (), std::declval<const T &> ()))>>
      : std::true_type
  {
  };

  /**
   * @brief The payload of a checkpoint: values appended as their bytes, so
   * that a restart reads back bit-identical doubles. Only trivially
   * copyable types (the laws' History structs are small PODs); a record
   * with padding is written member by member (lists_checkpoint_fields).
   */
  class CheckpointWriter
  {
  public:
    template <typename T>
    void
    put (const T &value)
    {
      static_assert (std::is_trivially_copyable_v<T>,
                     "checkpoints store trivially copyable values only");
      if constexpr (lists_checkpoint_fields<T>::value)
        T::checkpoint_fields (*this, value);
      else
        data.append (reinterpret_cast<const char *> (&value), sizeof (T));
    }

    template <typename T>
    void
    put (const std::vector<T> &values)
    {
      static_assert (std::is_trivially_copyable_v<T>,
                     "checkpoints store trivially copyable values only");
      put<std::uint64_t> (values.size ());
      if constexpr (lists_checkpoint_fields<T>::value)
        for (const T &value : values)
          T::checkpoint_fields (*this, value);
      else
        data.append (reinterpret_cast<const char *> (values.data ()),
                     values.size () * sizeof (T));
    }

    /// The members of a record, in order (see lists_checkpoint_fields).
    template <typename... T>
    void
    fields (const T &...values)
    {
      (put (values), ...);
    }

    void
    put (const std::string &s)
    {
      put<std::uint64_t> (s.size ());
      data.append (s);
    }

    const std::string &
    payload () const
    {
      return data;
    }

  private:
    std::string data;
  };

  /// Reads what CheckpointWriter wrote, in the same order; refuses to read
  /// past the end.
  class CheckpointReader
  {
  public:
    explicit CheckpointReader (const std::string &payload)
        : data (payload.begin (), payload.end ())
    {
    }

    template <typename T>
    void
    get (T &value)
    {
      static_assert (std::is_trivially_copyable_v<T>,
                     "checkpoints store trivially copyable values only");
      if constexpr (lists_checkpoint_fields<T>::value)
        T::checkpoint_fields (*this, value);
      else
        take (&value, sizeof (T));
    }

    template <typename T>
    void
    get (std::vector<T> &values)
    {
      static_assert (std::is_trivially_copyable_v<T>,
                     "checkpoints store trivially copyable values only");
      std::uint64_t n = 0;
      get (n);
      // A record written member by member takes at least one byte.
      const std::size_t least_bytes = lists_checkpoint_fields<T>::value
                                        ? 1
                                        : std::max<std::size_t> (sizeof (T), 1);
      AssertThrow (n <= (data.size () - cursor) / least_bytes,
                   dealii::ExcMessage ("the checkpoint is inconsistent: a "
                                       "list runs past its end"));
      values.resize (n);
      if constexpr (lists_checkpoint_fields<T>::value)
        for (T &value : values)
          T::checkpoint_fields (*this, value);
      else
        take (values.data (), n * sizeof (T));
    }

    /// The members of a record, in the order they were written.
    template <typename... T>
    void
    fields (T &...values)
    {
      (get (values), ...);
    }

    void
    get (std::string &s)
    {
      std::uint64_t n = 0;
      get (n);
      AssertThrow (n <= data.size () - cursor,
                   dealii::ExcMessage ("the checkpoint is inconsistent: a "
                                       "string runs past its end"));
      s.assign (data.data () + cursor, n);
      cursor += n;
    }

    bool
    at_end () const
    {
      return cursor == data.size ();
    }

  private:
    void
    take (void *to, const std::size_t n)
    {
      AssertThrow (
        n <= data.size () - cursor,
        dealii::ExcMessage ("the checkpoint is inconsistent: it ends early"));
      if (n > 0)
        std::memcpy (to, data.data () + cursor, n);
      cursor += n;
    }

    /// A vector, not a string: GCC's -Wmaybe-uninitialized misreads a
    /// copy out of a string's small buffer.
    std::vector<char> data;
    std::size_t       cursor = 0;
  };

  /**
   * Write @p payload to @p file atomically: header (magic, format version,
   * dimension, payload length, FNV-1a checksum) and payload go to
   * "<file>.tmp", which is flushed to disk (fsync) and then renamed over
   * @p file. An interrupted write leaves the previous @p file intact; the
   * temporary file is never read.
   */
  void
  write_checkpoint_file (const std::string &file,
                         const unsigned int dimension,
                         const std::string &payload);

  /// The payload of @p file after checking its header, length and checksum;
  /// refuses a missing, truncated, corrupted or foreign file, naming it.
  std::string
  read_checkpoint_file (const std::string &file, const unsigned int dimension);

  template <int dim>
  void
  save (CheckpointWriter &out, const Particles<dim> &p);

  template <int dim>
  void
  load (CheckpointReader &in, Particles<dim> &p);
} // namespace demfe::dem

#endif
