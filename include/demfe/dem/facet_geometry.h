#ifndef demfe_dem_facet_geometry_h
#define demfe_dem_facet_geometry_h

#include <deal.II/base/point.h>

#include <algorithm>
#include <array>

namespace demfe::dem
{
  /// The point of a facet closest to a query point, with its barycentric
  /// weights (sum 1).
  template <int dim> struct FacetPoint
  {
    dealii::Point<dim>      point;
    std::array<double, dim> weights;
  };

  /// Closest point of the segment [a, b] to @p x.
  inline FacetPoint<2>
  closest_point (const std::array<dealii::Point<2>, 2> &v,
                 const dealii::Point<2>                &x)
  {
    const dealii::Tensor<1, 2> ab = v[1] - v[0];
    const double t = std::clamp ((x - v[0]) * ab / ab.norm_square (), 0., 1.);
    return {v[0] + t * ab, {{1. - t, t}}};
  }

  /**
   * Closest point of the triangle (a, b, c) to @p x: the Voronoi regions of
   * the vertices, then of the edges, are tested through the dot products of
   * the edge vectors with x - a, x - b and x - c; otherwise the projection
   * lies inside and the weights are the ratios of the sub-areas.
   */
  inline FacetPoint<3>
  closest_point (const std::array<dealii::Point<3>, 3> &v,
                 const dealii::Point<3>                &x)
  {
    const dealii::Tensor<1, 3> ab = v[1] - v[0], ac = v[2] - v[0];
    const auto at = [&] (const double wa, const double wb, const double wc)
    {
      return FacetPoint<3>{dealii::Point<3> (wa * v[0] + wb * v[1] + wc * v[2]),
                           {{wa, wb, wc}}};
    };
    const dealii::Tensor<1, 3> ax = x - v[0];
    const double               d1 = ab * ax, d2 = ac * ax;
    if (d1 <= 0. && d2 <= 0.)
      return at (1., 0., 0.);
    const dealii::Tensor<1, 3> bx = x - v[1];
    const double               d3 = ab * bx, d4 = ac * bx;
    if (d3 >= 0. && d4 <= d3)
      return at (0., 1., 0.);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0. && d1 >= 0. && d3 <= 0.)
    {
      const double t = d1 / (d1 - d3);
      return at (1. - t, t, 0.);
    }
    const dealii::Tensor<1, 3> cx = x - v[2];
    const double               d5 = ab * cx, d6 = ac * cx;
    if (d6 >= 0. && d5 <= d6)
      return at (0., 0., 1.);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0. && d2 >= 0. && d6 <= 0.)
    {
      const double t = d2 / (d2 - d6);
      return at (1. - t, 0., t);
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0. && d4 - d3 >= 0. && d5 - d6 >= 0.)
    {
      const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      return at (0., 1. - t, t);
    }
    const double wb = vb / (va + vb + vc), wc = vc / (va + vb + vc);
    return at (1. - wb - wc, wb, wc);
  }

  /// A unit normal of the facet (either side).
  inline dealii::Tensor<1, 2>
  facet_normal (const std::array<dealii::Point<2>, 2> &v)
  {
    const dealii::Tensor<1, 2> t = v[1] - v[0];
    return dealii::Tensor<1, 2> ({-t[1], t[0]}) / t.norm ();
  }

  inline dealii::Tensor<1, 3>
  facet_normal (const std::array<dealii::Point<3>, 3> &v)
  {
    const dealii::Tensor<1, 3> n = cross_product_3d (v[1] - v[0], v[2] - v[0]);
    return n / n.norm ();
  }

  /// Distance of each vertex to the opposite side (the other vertex in 2D):
  /// weight_a times it is the distance of the point to that side.
  inline std::array<double, 2>
  vertex_heights (const std::array<dealii::Point<2>, 2> &v)
  {
    const double l = (v[1] - v[0]).norm ();
    return {{l, l}};
  }

  inline std::array<double, 3>
  vertex_heights (const std::array<dealii::Point<3>, 3> &v)
  {
    const double twice_area =
      cross_product_3d (v[1] - v[0], v[2] - v[0]).norm ();
    return {{twice_area / (v[2] - v[1]).norm (),
             twice_area / (v[2] - v[0]).norm (),
             twice_area / (v[1] - v[0]).norm ()}};
  }
} // namespace demfe::dem

#endif
