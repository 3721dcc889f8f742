#include <demfe/dem/checkpoint.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace demfe::dem
{
  namespace
  {
    constexpr char magic[8] = {'D', 'E', 'M', 'F', 'E', 'C', 'K', '1'};
    // 2: surface motion and contacts, the thermal surface terms and the
    // stability monitor's counters joined the payload. 4: the particles'
    // global ids. 5: contact histories without the empty slots' padding.
    // 6: records with padding (bonds, heat and surface contacts) written
    // member by member.
    constexpr std::uint32_t version = 9;

    struct Header
    {
      char          magic[8];
      std::uint32_t version;
      std::uint32_t dimension;
      std::uint64_t length;
      std::uint64_t checksum;
    };

    /// FNV-1a, 64 bit: enough to catch a torn or damaged file.
    std::uint64_t
    checksum (const std::string &data)
    {
      std::uint64_t h = 14695981039346656037ull;
      for (const char c : data)
      {
        h ^= static_cast<unsigned char> (c);
        h *= 1099511628211ull;
      }
      return h;
    }

    void
    write_all (const int fd, const char *data, std::size_t n)
    {
      while (n > 0)
      {
        const ssize_t written = ::write (fd, data, n);
        AssertThrow (written > 0,
                     dealii::ExcMessage ("writing a checkpoint failed"));
        data += written;
        n -= written;
      }
    }
  } // namespace

  void
  write_checkpoint_file (const std::string &file,
                         const unsigned int dimension,
                         const std::string &payload)
  {
    Header header;
    std::copy (std::begin (magic), std::end (magic), header.magic);
    header.version   = version;
    header.dimension = dimension;
    header.length    = payload.size ();
    header.checksum  = checksum (payload);

    const std::string temporary = file + ".tmp";
    const int         fd =
      ::open (temporary.c_str (), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    AssertThrow (fd >= 0,
                 dealii::ExcMessage ("cannot open '" + temporary +
                                     "' to write a checkpoint"));
    write_all (fd, reinterpret_cast<const char *> (&header), sizeof (header));
    write_all (fd, payload.data (), payload.size ());
    const bool synced = ::fsync (fd) == 0;
    const bool closed = ::close (fd) == 0;
    AssertThrow (synced && closed,
                 dealii::ExcMessage ("cannot flush the checkpoint '" +
                                     temporary + "' to disk"));
    std::error_code error;
    std::filesystem::rename (temporary, file, error);
    AssertThrow (!error,
                 dealii::ExcMessage ("cannot rename '" + temporary + "' to '" +
                                     file + "': " + error.message ()));
    // The rename itself reaches the disk with the directory.
    const std::string directory =
      std::filesystem::path (file).parent_path ().string ();
    const int dir =
      ::open (directory.empty () ? "." : directory.c_str (), O_RDONLY);
    if (dir >= 0)
    {
      ::fsync (dir);
      ::close (dir);
    }
  }

  std::string
  read_checkpoint_file (const std::string &file, const unsigned int dimension)
  {
    // A directory or a device (/dev/zero) is no checkpoint; reading one
    // failed with a stream message or never ended.
    std::error_code error;
    AssertThrow (std::filesystem::is_regular_file (file, error),
                 dealii::ExcMessage (
                   "parameter 'Restart/File' = '" + file + "': " +
                   (std::filesystem::exists (file, error) ? "not a regular file"
                                                          : "no such file") +
                   "; allowed: a checkpoint.bin"));
    std::ifstream in (file, std::ios::binary);
    AssertThrow (in,
                 dealii::ExcMessage ("parameter 'Restart/File' = '" + file +
                                     "': the checkpoint cannot be read"));
    const std::string content ((std::istreambuf_iterator<char> (in)),
                               std::istreambuf_iterator<char> ());
    const std::string refused =
      "parameter 'Restart/File' = '" + file + "' is refused: ";
    Header header;
    AssertThrow (
      content.size () >= sizeof (header) &&
        std::equal (std::begin (magic), std::end (magic), content.begin ()),
      dealii::ExcMessage (refused + "not a demfe checkpoint"));
    std::copy (content.begin (),
               content.begin () + sizeof (header),
               reinterpret_cast<char *> (&header));
    AssertThrow (header.version == version,
                 dealii::ExcMessage (refused + "format version " +
                                     std::to_string (header.version) +
                                     ", this build reads version " +
                                     std::to_string (version) +
                                     "; rerun the scene from its start"));
    AssertThrow (header.dimension == dimension,
                 dealii::ExcMessage (
                   refused + "it holds a " + std::to_string (header.dimension) +
                   "D scene, this one is " + std::to_string (dimension) + "D"));
    AssertThrow (content.size () - sizeof (header) == header.length,
                 dealii::ExcMessage (
                   refused + "its length is " +
                   std::to_string (content.size () - sizeof (header)) +
                   " bytes instead of " + std::to_string (header.length) +
                   " (truncated or damaged)"));
    std::string payload = content.substr (sizeof (header));
    AssertThrow (checksum (payload) == header.checksum,
                 dealii::ExcMessage (refused + "its checksum does not match "
                                               "(the file is damaged)"));
    return payload;
  }

  template <int dim>
  void
  save (CheckpointWriter &out, const Particles<dim> &p)
  {
    out.put (p.position);
    out.put (p.velocity);
    out.put (p.angular_velocity);
    out.put (p.force);
    out.put (p.torque);
    out.put (p.radius);
    out.put (p.mass);
    out.put (p.inverse_mass);
    out.put (p.inverse_inertia);
    out.put (p.material);
    out.put (p.id);
    out.put<std::uint64_t> (p.next_id);
  }

  template <int dim>
  void
  load (CheckpointReader &in, Particles<dim> &p)
  {
    in.get (p.position);
    in.get (p.velocity);
    in.get (p.angular_velocity);
    in.get (p.force);
    in.get (p.torque);
    in.get (p.radius);
    in.get (p.mass);
    in.get (p.inverse_mass);
    in.get (p.inverse_inertia);
    in.get (p.material);
    in.get (p.id);
    in.get (p.next_id);
    const std::size_t n = p.size ();
    AssertThrow (p.velocity.size () == n && p.angular_velocity.size () == n &&
                   p.force.size () == n && p.torque.size () == n &&
                   p.radius.size () == n && p.mass.size () == n &&
                   p.inverse_mass.size () == n &&
                   p.inverse_inertia.size () == n && p.material.size () == n &&
                   p.id.size () == n,
                 dealii::ExcMessage ("the checkpoint is inconsistent: "
                                     "particle arrays of different sizes"));
    p.index_ids ();
  }

  template void
  save<2> (CheckpointWriter &, const Particles<2> &);
  template void
  save<3> (CheckpointWriter &, const Particles<3> &);
  template void
  load<2> (CheckpointReader &, Particles<2> &);
  template void
  load<3> (CheckpointReader &, Particles<3> &);
} // namespace demfe::dem
