#pragma once
// waterGauge: the water depth at a station, as a wave gauge measures it.
// The station is a vertical line through `position`, its foot (on the
// floor); up is -g (physicalProperties) unless `up` says otherwise. The
// gauge reads the fluid within a footprint around the line: a strip of
// `width` across the line in 2D, a square of side `width` in plan in 3D.
//
// Depth from the volume: each fluid particle stands for its lattice cell,
// l0 on a side, and adds the part of that cell inside the footprint,
//
//   h = sum_j |cell_j  within the footprint| l0 / |footprint|   (2D: a length, 3D: an area),
//
// over the particles above the foot. A still layer of k particle rows reads
// k l0 wherever the line stands between the lattice's columns. A sheet of
// water flying over the station adds only its own volume, where the top of
// the highest particle (hTop, also written) would read the sheet's height.
//
// Writes postProcessing/<name>/<startTime>/waterGauge.dat: Time h hTop
// particles, every step or every writeInterval seconds (the values of the
// step at or just past each row's time).
#include <fstream>
#include <memory>
#include <vector>

#include "FlushClock.hpp"
#include "SensorSupport.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class WaterGauge final : public FunctionObject {
 public:
  WaterGauge(const std::string& name, const Dictionary& dict, Case& c);
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { out_->flush(); }
  void end() override { out_->flush(); }

  // The last reading: the depth from the volume, the top of the highest
  // particle (0 when dry) and the particles in the footprint.
  scalar depth() const { return depth_; }
  scalar top() const { return top_; }
  label particles() const { return count_; }

 private:
  void sample();

  Vec3 foot_, up_, across1_, across2_;
  scalar width_ = 0;
  std::vector<char> fluidType_;
  sensors::RowClock rows_;
  scalar depth_ = 0, top_ = 0;
  label count_ = 0;
  std::unique_ptr<std::ofstream> out_;
  FlushClock flush_;
};

}  // namespace Spume
