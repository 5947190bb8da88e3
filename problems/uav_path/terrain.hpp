#pragma once
// The ground under the path: a height field z_g(x, y) with its gradient, evaluated in batches so
// that one virtual call serves every check point of a path.

#include <cstddef>
#include <limits>

#include "scenario.hpp"

namespace columba::uav {

class Terrain {
 public:
  virtual ~Terrain() = default;

  // Writes z_g at the n points (x[i], y[i]) into z; when dzdx and dzdy are not null, also the
  // gradient. Must be thread-safe and must not allocate.
  virtual void heights(std::size_t n, const double* x, const double* y, double* z, double* dzdx,
                       double* dzdy) const = 0;

  // False where the terrain is unknown (outside a raster, on a nodata cell); start and goal must
  // lie where it is known.
  virtual bool defined_at(double /*x*/, double /*y*/) const { return true; }

  // The terrain as the upper envelope of smooth pieces, z_g = max_p piece_p, for constrained
  // solvers: a constraint per piece (piece_p + clearance − z <= 0) is smooth where z_g has a
  // crease. The default is one piece, the terrain itself.
  virtual int pieces() const { return 1; }
  virtual void piece_heights(int /*piece*/, std::size_t n, const double* x, const double* y,
                             double* z, double* dzdx, double* dzdy) const {
    heights(n, x, y, z, dzdx, dzdy);
  }

  // Where the ground rises highest above the segment from a to b (x, y, z each): the fraction t
  // in [0, 1] maximising z_g(a + t·(b − a)) − (a_z + t·(b_z − a_z)), where the segment comes
  // closest to the terrain or cuts deepest into it. The whole-segment check (docs/spec.md §2.3)
  // checks the segment there, so that a ridge between two samples is seen. The default searches
  // (33 even points, then golden sections around the best of them); a raster overrides it with
  // the exact maximum over its bilinear patches. A peak rising less than `floor` need not be
  // found (any t of a rise below floor will do): the violation asks only whether it clears.
  struct SegmentPeak {
    double t = 0;
    // The horizontal normal of a crease of the terrain that the peak sits on, (0, 0) if none: a
    // piecewise terrain's highest point is often on a crease, and stays on it as the segment
    // moves, which its derivative must know (segment_peaks.hpp).
    double crease_x = 0, crease_y = 0;
  };
  virtual SegmentPeak highest_point(const double* a, const double* b, double floor) const;

  // An upper bound of z_g over the rectangle [x0, x1] × [y0, y1], cheap enough to spare most
  // segments the search above: +∞ (no bound) by default.
  virtual double bound_over(double /*x0*/, double /*x1*/, double /*y0*/, double /*y1*/) const {
    return std::numeric_limits<double>::infinity();
  }

  double height(double x, double y) const {
    double z = 0;
    heights(1, &x, &y, &z, nullptr, nullptr);
    return z;
  }
};

// docs/spec.md §2.1: z_g = A·|sin(x/5 + 1) + sin(y/5) + cos(α·r) + sin(β·r)|, r = √(x² + y²).
// The gradient is undefined where the sum inside |·| is 0 (a crease of the terrain; we use 0,
// the midpoint of the one-sided slopes' signs) and at the origin, where ∂r/∂x is taken as 0.
// Its two smooth pieces are A·S and −A·S (S the sum inside |·|): the crease is the terrain's
// zero level, the valley floor where low paths fly.
class AnalyticTerrain final : public Terrain {
 public:
  explicit AnalyticTerrain(const AnalyticTerrainSpec& spec) : spec_(spec) {}
  void heights(std::size_t n, const double* x, const double* y, double* z, double* dzdx,
               double* dzdy) const override;
  int pieces() const override { return 2; }
  void piece_heights(int piece, std::size_t n, const double* x, const double* y, double* z,
                     double* dzdx, double* dzdy) const override;

 private:
  AnalyticTerrainSpec spec_;
};

}  // namespace columba::uav
