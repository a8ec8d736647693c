#pragma once
// The output-error fit: the quantities of the vertical model (vertical_model.hpp) that make its re-simulated heights
// match the measured ones over every piece of every flight, each piece from a start state of its own, by
// Levenberg-Marquardt (Eigen's unsupported module). The 95 % interval of each quantity is the wider of the fit's
// Jacobian interval and the sandwich interval clustered by piece (noise that the rotors add is correlated within a
// piece, which the plain interval ignores); a quantity whose interval is wider than a quarter of its scale, or that
// nothing in the flights moves, is reported as not identifiable and kept at its assumed value.

#include <array>
#include <string>
#include <vector>

#include "pogo/identify/vertical_model.hpp"
#include "pogo/identify/windows.hpp"

namespace pogo::identify {

enum class Quantity { kThrustScale, kMotorTimeConstant, kDragZ, kSpringK, kDamping, kRestLength, kMinLength, kStopRestitution };
inline constexpr std::size_t kQuantities = 8;

struct QuantityInfo {
  const char* key;    ///< its key in the plant parameter file
  const char* unit;
  double scale;       ///< its typical size: what "identifiable" is judged against
  double lower;       ///< the fit keeps it within [lower, upper]
  double upper;
};
const QuantityInfo& info(Quantity q);
double get(const VerticalParams& p, Quantity q);
void set(VerticalParams& p, Quantity q, double value);

/// One flight ready for the fit.
struct FitFlight {
  const FlightSeries* series = nullptr;
  ThrustInput input{{}, {}, 0.0};
  std::vector<Window> windows;
};

struct Estimate {
  double value = 0.0;
  double half_width_95 = 0.0;  ///< NaN when not identifiable
  bool identifiable = false;
  bool fitted = false;         ///< false: held at the assumed value from the start (not asked for)
  std::string reason;          ///< why not identifiable
};

struct FitResult {
  VerticalParams params;
  std::array<Estimate, kQuantities> estimates;
  double rms_m = 0.0;
  int residuals = 0;
  int windows = 0;
  int bounce_windows = 0;
  int hard_stops = 0;        ///< in the re-simulated pieces
  int iterations = 0;
  double min_length_reached_m = 0.0;
  /// Per flight, per window: the re-simulation at its poses (for figures and the per-bounce table).
  std::vector<std::vector<VerticalTrace>> traces;
  std::vector<std::vector<VerticalState>> starts;
  std::vector<std::vector<std::size_t>> first_pose;  ///< per flight, per window: the pose index of its first sample
};

/// Fits the quantities marked in `free` from `prior` (which gives every other one). Throws std::invalid_argument when
/// there is no window to fit.
FitResult fit_output_error(const std::vector<FitFlight>& flights, const VerticalParams& prior,
                           const std::array<bool, kQuantities>& free);

/// Student's t two-sided 95 % quantile for `dof` degrees of freedom.
double t95(int dof);

}  // namespace pogo::identify
