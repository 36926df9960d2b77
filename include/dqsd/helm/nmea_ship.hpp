#pragma once
// The other end of `dqsd helm` (issue #31, item 3): a simulated ship that an autopilot steers from
// the helm's APB, and that reports itself and its traffic in NMEA 0183. The own ship sails on the
// MMG reference model (KVLCC2, as sim::simulate) with the heading autopilot steering the APB's
// heading to steer, as a track pilot does; the scenario's targets act by their behaviours
// (sim::TargetMover). It writes RMC, HDT and ROT every report_s, and AIS (types 1 and 5, or 18 for
// craft under 30 m) for every target, encoded by io/ais_encoder (apart from the decoder). No
// sockets and no clock: `dqsd simulate --nmea-in --nmea-out` wires them.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/plan/problem.hpp"

namespace dqsd::helm {

struct NmeaShipOptions {
  double start_unix_s = 0.0;   ///< UTC of the scenario's t = 0 (the RMC times)
  double step_s = 0.5;         ///< model step
  double report_s = 1.0;       ///< RMC, HDT, ROT this often
  double ais_s = 10.0;         ///< a position report of every target this often
  double ais_static_s = 60.0;  ///< a static report (type 5) of every class A target this often
  double time_limit_s = 0.0;   ///< 0: three times the straight passage
};

enum class NmeaShipStatus { sailing, reached_goal, time_limit, contact };
const char* to_string(NmeaShipStatus s);

struct NmeaShipResult {
  NmeaShipStatus status = NmeaShipStatus::sailing;
  std::string contact_with;
  double t_s = 0.0;
  std::optional<double> least_distance_m;   ///< reference point to reference point, any target
  long apb = 0;                             ///< valid APBs steered on
  long apb_invalid = 0;                     ///< APBs with status V (the heading held)
  long xte = 0;                             ///< XTE sentences received
  double xte_max_m = 0.0, xte_rms_m = 0.0;  ///< of the cross-track errors the XTEs reported
  long lines = 0, bad = 0;  ///< lines fed; of them not a good sentence, or a field not a number
  std::vector<motion::ShipState> own_track;  ///< every report_s
};

class NmeaShip {
 public:
  NmeaShip(plan::Problem scenario, NmeaShipOptions options);
  ~NmeaShip();
  NmeaShip(const NmeaShip&) = delete;
  NmeaShip& operator=(const NmeaShip&) = delete;

  /// Takes a line from the helm: APB (the heading to steer, if its status is A) and XTE.
  void feed(std::string_view line);
  /// Sails dt_s on and returns the sentences that fell due (without CR/LF); the first call's
  /// sentences include the reports of t = 0.
  std::vector<std::string> advance(double dt_s);
  bool finished() const { return result_.status != NmeaShipStatus::sailing; }
  const NmeaShipResult& result() const { return result_; }
  double time_unix_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  NmeaShipResult result_;
};

}  // namespace dqsd::helm
