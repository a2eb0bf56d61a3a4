#pragma once
// Time directories: <case>/<timeName>/ holds one VTK XML PolyData file per
// particle type ("fluid.vtp", "wall.vtp", ...; binary appended, 64-bit
// headers, positions and every floating field in Float64 so that the
// directory is an exact restart point, a TimeValue field data array) and
// "state", a dictionary of the non-particle state (time, step, deltaT, ...).
// A directory is written as ".<timeName>.tmp" and renamed when complete.
//
// A parallel run (Communicator::parallel) writes each set in pieces, one per
// rank ("fluid_0.vtp", "fluid_1.vtp", ...), tied together by "fluid.pvtp"
// (VTK's PPolyData, which ParaView opens as one data set), and the state
// says how many ("pieces N"). readTimeDirectory reads either layout whole,
// so a parallel run restarts on any number of ranks, or serially.
#include <filesystem>
#include <string>
#include <vector>

#include "dictionary/Dictionary.hpp"
#include "io/VtpFile.hpp"
#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"

namespace Spume {

// Write `particles` into caseDir/timeName. `fields` selects the point arrays
// written besides position (empty: every field; a name that is not a field
// is a FatalError). "id" and "type" are always written, so the directory can
// be read back. An existing directory of that name is replaced atomically;
// one that Spume did not write (foreignTimeDirectories) is a FatalError.
// Returns the names of the sets written (type names with at least one
// particle), in type order. The state file is
// `state` with `dimensions`, `typeNames` and `sets` added. Collective in a
// parallel run: every rank writes its particles, and an error on any rank
// is an AgreedError on all of them. Compression is
// lossless: at 1 M particles lz4 makes the files 30% smaller for up to twice
// the CPU time of an uncompressed write, zlib 47% smaller at 15 to 30 times
// the time (benchVtkWrite), so the default is none.
std::vector<std::string> writeTimeDirectory(const std::filesystem::path& caseDir, const std::string& timeName,
                                            scalar time, const ParticleSet& particles, const Dictionary& state,
                                            const std::vector<std::string>& fields = {},
                                            VtkCompression compression = VtkCompression::none,
                                            const Communicator& comm = Communicator::world());

// Read every set of a time directory back into one ParticleSet (types in the
// order the state lists them, particles in the order they were written), and
// the state dictionary if `state` is given. Errors name the file.
ParticleSet readTimeDirectory(const std::filesystem::path& dir, Dictionary* state = nullptr);

// Complete time directories of a case (a numeric name and a "state" file),
// sorted by time value.
struct TimeDirectoryInfo {
  scalar time;
  std::string name;
};
std::vector<TimeDirectoryInfo> listTimeDirectories(const std::filesystem::path& caseDir);

// The time a directory's name gives; false when the name is not a finite number
// (or is hidden: ".0.1.tmp").
bool timeFromName(const std::string& name, scalar& value);

// Remove caseDir/name: renamed to a hidden name first, so that an interrupted
// removal never leaves a directory that looks like a time with files missing.
void removeTimeDirectory(const std::filesystem::path& caseDir, const std::string& name);

// Directories with a time for a name that Spume did not write (no state
// file, or files besides the state and .vtp files), sorted by time, with the
// reason: Spume never replaces one, since its other files would be lost.
struct ForeignDirectory {
  scalar time;
  std::string name;
  std::string why;  // "has no state file", "holds 'notes.txt'"
};
std::vector<ForeignDirectory> foreignTimeDirectories(const std::filesystem::path& caseDir);

// <case>/<caseName>.pvd: every written set at every time with its time value,
// so ParaView opens the run as one time series. Rebuilt from the complete time
// directories on disk (so a restart or purgeWrite keeps it right) and written
// atomically.
void writePvdIndex(const std::filesystem::path& caseDir);

}  // namespace Spume
