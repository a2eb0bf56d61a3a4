#pragma once
// A region of system/particleDict that spumeGen fills with particles, chosen
// by its `type` entry from libregions.so:
//
//   regions { water { type fluidBox; min (0 0 0); max (0.2 0.4 0); } }
//
// A region reads its own sub-dictionary (and, where it needs them, the case's
// other dictionaries) and appends its particles to the ones already made.
#include <memory>
#include <optional>
#include <string>

#include "geometry/GeneratedParticles.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class Case;

class Region {
 public:
  static constexpr const char* familyName = "region";
  static constexpr const char* pluginName = "regions";
  // (case, the region's sub-dictionary, its name, particle spacing l0)
  using Table = RunTimeSelectionTable<Region, const Case&, const Dictionary&, const std::string&, scalar>;

  // Select by the `type` entry of `dict`; the region reads its other entries.
  static std::unique_ptr<Region> New(const Case& c, const Dictionary& dict, const std::string& name, scalar l0);
  // system/particleDict as spumeGen reads it: l0 (checked) and the regions,
  // each selected and named after its entry, in the order written.
  static scalar spacing(const Dictionary& particleDict);
  static std::vector<std::unique_ptr<Region>> list(const Case& c, const Dictionary& particleDict, scalar l0);
  static std::vector<KeywordInfo> particleDictKeywords();

  Region(const Case& c, const Dictionary& dict, const std::string& name, scalar l0);
  virtual ~Region() = default;

  const Case& theCase() const { return case_; }
  const Dictionary& dict() const { return dict_; }
  const std::string& name() const { return name_; }
  int dimension() const;
  scalar spacing() const { return l0_; }
  // particleDict's maxParticles: the lattice generators refuse more nodes.
  double maxParticles() const { return maxParticles_; }
  static double maxParticles(const Dictionary& particleDict);
  // particleDict's latticeOrigin: the scene lattice is latticeOrigin + (i + 1/2) l0 (z = 0 in 2D).
  Vec3 latticeOrigin() const;
  static Vec3 latticeOrigin(const Dictionary& particleDict, int dim);
  // A box region [min, max] anchored on its own corner holds whole cells of
  // l0 only: a size along an axis that is not a whole number of l0 is a
  // warning at the region's line, with the size the particles fill.
  void warnIfNotWholeSpacings(const Vec3& min, const Vec3& max, const std::string& what) const;

  // Append this region's particles to g, each tagged with regionIndex.
  virtual void generate(int regionIndex, GeneratedParticles& g) const = 0;
  // Volume (area in 2D) of the solid the particles fill, to compare with
  // particles x l0^d; none where that comparison means nothing.
  virtual std::optional<scalar> volume() const = 0;

 private:
  const Case& case_;
  const Dictionary& dict_;
  std::string name_;
  scalar l0_;
  double maxParticles_;
};

}  // namespace Spume
