// wall particles: walls made of particles, as spumeGen lays them (Koshizuka
// & Oka 1996): wall particles, fixed, in the pressure equation and the
// operators, and dummy particles behind them, which only fill the number
// density of the wall particles. The walls act through the neighbour lists,
// so this model adds nothing of its own; it names the particle types.
#include <sstream>

#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class MpsParticleWalls final : public MpsWall {
 public:
  static inline const Keyword<word> fluidType{"fluidType", "fluid", "-", "the particle type that is the fluid"};
  static inline const Keyword<word> wallType{"wallType", "wall", "-",
                                             "the type of the wall particles (in the pressure equation)"};
  static inline const Keyword<word> dummyType{"dummyType", "dummy", "-",
                                              "the type of the dummy particles (number density only)"};
  explicit MpsParticleWalls(const Dictionary& d)
      : fluid_(fluidType.read(d)), wall_(wallType.read(d)), dummy_(dummyType.read(d)), dict_(d.name()) {}
  static std::vector<KeywordInfo> keywords() { return {fluidType.info(), wallType.info(), dummyType.info()}; }

  void assignTypes(ParticleSet& p, MpsContext& c) const override {
    c.fluid = p.typeIndex(fluid_);
    c.wall = p.typeIndex(wall_);
    c.dummy = p.typeIndex(dummy_);
    for (std::size_t t = 0; t < p.typeNames().size(); ++t) {
      const auto k = static_cast<label>(t);
      if (k == c.fluid || k == c.wall || k == c.dummy) continue;
      std::ostringstream msg;
      msg << "mps: the particles hold type '" << p.typeNames()[t] << "', which the wall model 'particles' does not "
          << "know (fluidType '" << fluid_ << "', wallType '" << wall_ << "', dummyType '" << dummy_ << "' in "
          << (dict_.empty() ? std::string("system/schemes wall { }") : dict_) << ")";
      throw FatalError(msg.str());
    }
  }
  bool solvesWallPressure() const override { return true; }

 private:
  word fluid_, wall_, dummy_;
  std::string dict_;
};

SPUME_REGISTER(MpsWall, MpsParticleWalls, "particles", "wall and dummy particles (Koshizuka & Oka 1996)")

}  // namespace Spume
