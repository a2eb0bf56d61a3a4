#pragma once
// One particle set as a VTK XML PolyData file (.vtp): binary appended data,
// 64-bit headers, positions and floating fields in Float64, one vertex cell
// per particle (so ParaView draws points), the time as a "TimeValue" field
// data array. The interface keeps VTK out of Spume's headers.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "particles/ParticleSet.hpp"

namespace Spume {

// A path in quotes for messages (built by appending: GCC 12 warns falsely
// about "'" + std::string).
inline std::string quoted(const std::filesystem::path& file) {
  std::string text(1, '\'');
  text += file.string();
  text += '\'';
  return text;
}

// Compression of the appended data blocks. Float64 particle data compresses
// little (see benchVtkWrite), so restart output defaults to none.
enum class VtkCompression { none, zlib, lz4 };

// Write particles `rows` (valid indices into `particles`) with the point
// arrays `fields` (names of fields of `particles`; "position" is the points,
// never an array). FatalError naming the file if VTK fails to write it.
// Rows that are not one contiguous block are gathered into memory that each
// thread keeps for its next write (about 92 bytes per particle of the
// largest set with U, p, n, id and type).
void writeVtpFile(const std::filesystem::path& file, const ParticleSet& particles, const std::vector<std::size_t>& rows,
                  const std::vector<std::string>& fields, scalar time,
                  VtkCompression compression = VtkCompression::none);

// The contents of a .vtp file written by writeVtpFile (or any file that keeps
// to its types): Float64 1 component -> scalar, Float64 3 -> Vec3, Int32 ->
// label, Int64 -> globalId. Any other array, a file VTK cannot read, or arrays
// whose length differs from the number of points are a FatalError naming the file.
struct VtpData {
  std::vector<Vec3> points;
  std::map<std::string, ParticleSet::FieldData> arrays;
};
VtpData readVtpFile(const std::filesystem::path& file);

}  // namespace Spume
