// The records with padding bytes (heat records, bonds, surface contacts)
// go into a checkpoint member by member: two lists with the same members
// but different padding bytes must give the same payload, and reading it
// back must give the members again. Written as raw bytes, the padding of
// the two lists (0x00 and 0xff) would make the payloads differ.
#include <demfe/dem/checkpoint.h>
#include <demfe/dem/contact_energy.h>
#include <demfe/dem/laws/brittle_bond.h>
#include <demfe/dem/surface_mesh.h>

#include "../test_tools.h"

#include <cstring>

using namespace demfe;
using namespace demfe::dem;

namespace
{
  /// @p n records made by @p fill (which sets every member), on storage
  /// first filled with the byte @p padding.
  template <typename Record, typename Fill>
  std::vector<Record>
  records_on (const unsigned char padding, const unsigned int n, Fill fill)
  {
    std::vector<Record> records (n);
    std::memset (
      static_cast<void *> (records.data ()), padding, n * sizeof (Record));
    for (unsigned int k = 0; k < n; ++k)
      fill (records[k], k);
    return records;
  }

  template <typename Record, typename Fill, typename Same>
  void
  check_record (testing::Checker  &check,
                const std::string &name,
                Fill               fill,
                Same               same)
  {
    static_assert (lists_checkpoint_fields<Record>::value);
    const unsigned int n = 3;
    CheckpointWriter   zeros, ones;
    zeros.put (records_on<Record> (0x00, n, fill));
    ones.put (records_on<Record> (0xff, n, fill));
    check.is_true (name + ": the payload does not depend on the padding",
                   zeros.payload () == ones.payload ());
    check.is_true (name + ": the payload is smaller than the raw bytes",
                   zeros.payload ().size () <
                     sizeof (std::uint64_t) + n * sizeof (Record));

    CheckpointReader    in (ones.payload ());
    std::vector<Record> back;
    in.get (back);
    bool all_same = back.size () == n && in.at_end ();
    for (unsigned int k = 0; all_same && k < n; ++k)
      all_same = same (back[k], records_on<Record> (0x00, n, fill)[k]);
    check.is_true (name + ": read back, the members are the written ones",
                   all_same);
  }

  template <int dim>
  void
  check_dim (testing::Checker &check)
  {
    const std::string d = std::to_string (dim) + "D ";
    check_record<laws::BrittleBond::State<dim>> (
      check,
      d + "bond",
      [] (laws::BrittleBond::State<dim> &b, const unsigned int k)
      {
        b.i      = k;
        b.j      = 2 * k + 1;
        b.intact = k % 2 == 0;
        for (unsigned int c = 0; c < dim; ++c)
          b.displacement[c] = 1e-6 * (k + c);
      },
      [] (const laws::BrittleBond::State<dim> &a,
          const laws::BrittleBond::State<dim> &b)
      {
        return a.i == b.i && a.j == b.j && a.intact == b.intact &&
               a.displacement == b.displacement;
      });
    check_record<SurfaceContact<dim>> (
      check,
      d + "surface contact",
      [] (SurfaceContact<dim> &s, const unsigned int k)
      {
        s.particle = k;
        s.surface  = 1;
        s.facet    = 7 * k;
        for (unsigned int c = 0; c < dim; ++c)
        {
          s.weights[c] = 1. / dim;
          s.point[c]   = 0.1 * k + c;
          s.force[c]   = -2. * c;
        }
        s.moment    = AngularVector<dim> ();
        s.slip_work = 1e-9 * k;
        s.share     = 0.5;
      },
      [] (const SurfaceContact<dim> &a, const SurfaceContact<dim> &b)
      {
        return a.particle == b.particle && a.surface == b.surface &&
               a.facet == b.facet && a.weights == b.weights &&
               a.point == b.point && a.force == b.force &&
               a.moment == b.moment && a.slip_work == b.slip_work &&
               a.share == b.share;
      });
  }
} // namespace

int
main ()
{
  return testing::guarded_main (
    []
    {
      testing::Checker check;
      check_record<HeatRecord> (
        check,
        "heat record",
        [] (HeatRecord &h, const unsigned int k)
        {
          h.i                = k;
          h.j                = k + 5;
          h.wall             = k == 1;
          h.effective_radius = 1e-3 * (k + 1);
          h.slip_work        = 3e-8 * k;
        },
        [] (const HeatRecord &a, const HeatRecord &b)
        {
          return a.i == b.i && a.j == b.j && a.wall == b.wall &&
                 a.effective_radius == b.effective_radius &&
                 a.slip_work == b.slip_work;
        });
      check_dim<2> (check);
      check_dim<3> (check);
      return check.exit_code ();
    });
}
