#include "io/TimeDirectory.hpp"

#include <fcntl.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "parallel/Communicator.hpp"

namespace Spume {

namespace {

namespace fs = std::filesystem;

std::string listText(const std::vector<std::string>& words) {
  std::string text = "(";
  for (std::size_t i = 0; i < words.size(); ++i) text += (i ? " " : "") + words[i];
  return text + ")";
}

void writeTextFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw FatalError("cannot write '" + file.string() + "': " + std::strerror(errno));
}

// Time and type names become file names: one plain path component each.
void checkFileName(const std::string& name, const std::string& what) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || name.front() == '.')
    throw FatalError("writeTimeDirectory: " + what + " '" + name + "' cannot be used as a file name");
}

// Put the complete directory `fresh` in place of `target`. RENAME_EXCHANGE
// swaps the two names in one step, so `target` is a complete directory at
// every moment (the old one, then the new one) and a crash leaves at worst a
// stale `fresh`, which listTimeDirectories ignores and the next write removes.
// A filesystem without the exchange (EINVAL) gets the old one renamed aside
// first: a crash between those two renames leaves both complete copies under
// hidden names, never a half-written `target`.
void replaceDirectory(const fs::path& fresh, const fs::path& target, const fs::path& aside) {
  if (!fs::exists(fs::symlink_status(target))) {
    fs::rename(fresh, target);
    return;
  }
  if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(fresh);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS)
    throw FatalError("cannot replace '" + target.string() + "': " + std::strerror(errno));
  fs::remove_all(aside);
  fs::rename(target, aside);
  fs::rename(fresh, target);
  fs::remove_all(aside);
}

// Why Spume may not replace `dir` ("" if it may): a time directory it wrote
// holds its state file and .vtp files, nothing else.
std::string foreignReason(const fs::path& dir) {
  std::error_code ec;
  const auto status = fs::symlink_status(dir, ec);
  if (ec || !fs::exists(status)) return "";
  if (!fs::is_directory(status)) return "is not a directory";
  if (!fs::is_regular_file(dir / "state")) return "has no state file";
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const auto ext = entry.path().extension();
    if (name != "state" && !(entry.is_regular_file() && (ext == ".vtp" || ext == ".pvtp")))
      return "holds '" + name + "'";
  }
  return "";
}

// The fields written besides position: "id" and "type" first (a restart
// needs them), then the selection, or every field if there is none.
std::vector<std::string> writtenFields(const ParticleSet& particles, const std::vector<std::string>& selection) {
  std::vector<std::string> names{"id", "type"};
  const std::vector<std::string> wanted = selection.empty() ? particles.fieldNames() : selection;
  for (const auto& name : wanted) {
    if (name == "position" || std::find(names.begin(), names.end(), name) != names.end()) continue;
    if (!particles.hasField(name)) {
      std::string available;
      for (const auto& f : particles.fieldNames()) available += " " + f;
      throw FatalError("writeTimeDirectory: no field '" + name + "' to write; fields:" + available);
    }
    names.push_back(name);
  }
  return names;
}

template <class T>
T zero() {
  if constexpr (std::is_same_v<T, Vec3>)
    return Vec3::Zero();
  else
    return T{};
}

template <class T>
void appendValues(std::vector<T>& field, std::vector<T>& values) {
  if (field.empty())
    field = std::move(values);
  else
    field.insert(field.end(), values.begin(), values.end());
}

std::string xmlAttribute(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

}  // namespace

namespace {

// A set's piece of rank r: "<set>_<r>.vtp".
std::string pieceName(const std::string& set, int rank) { return set + "_" + std::to_string(rank) + ".vtp"; }

// The .pvtp that ties a set's pieces together (VTK's PPolyData): the arrays
// as the pieces hold them (VtpFile.hpp's types), then one Piece per rank.
std::string pvtpText(const ParticleSet& particles, const std::vector<std::string>& names, const std::string& set,
                     int pieces) {
  std::string x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"";
  x += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  x += "\" header_type=\"UInt64\">\n  <PPolyData GhostLevel=\"0\">\n    <PPointData>\n";
  for (const auto& name : names) {
    const auto& field = particles.fields().at(name);
    const char* type = std::holds_alternative<std::vector<label>>(field)      ? "Int32"
                       : std::holds_alternative<std::vector<globalId>>(field) ? "Int64"
                                                                              : "Float64";
    const int components = std::holds_alternative<std::vector<Vec3>>(field) ? 3 : 1;
    x += "      <PDataArray type=\"" + std::string(type) + "\" Name=\"" + xmlAttribute(name) +
         "\" NumberOfComponents=\"" + std::to_string(components) + "\"/>\n";
  }
  x += "    </PPointData>\n    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" "
       "NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (int r = 0; r < pieces; ++r) x += "    <Piece Source=\"" + xmlAttribute(pieceName(set, r)) + "\"/>\n";
  x += "  </PPolyData>\n</VTKFile>\n";
  return x;
}

}  // namespace

std::vector<std::string> writeTimeDirectory(const fs::path& caseDir, const std::string& timeName, scalar time,
                                            const ParticleSet& particles, const Dictionary& state,
                                            const std::vector<std::string>& fields, VtkCompression compression,
                                            const Communicator& comm) {
  const bool pieces = comm.parallel();
  // Checks every rank makes on its own particles, agreed on before any file
  // is touched.
  std::string problem;
  const auto& typeNames = particles.typeNames();
  std::vector<std::vector<std::size_t>> rows(typeNames.size());
  std::vector<std::string> names;
  try {
    checkFileName(timeName, "time name");
    std::set<std::string> distinct;
    for (const auto& name : typeNames) {
      checkFileName(name, "particle type name");
      if (!distinct.insert(name).second)
        throw FatalError("writeTimeDirectory: particle type '" + name + "' listed twice");
    }
    const auto& types = particles.types();
    const auto nTypes = static_cast<label>(typeNames.size());
    std::vector<std::size_t> counts(typeNames.size(), 0);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (types[i] < 0 || types[i] >= nTypes)
        throw FatalError("writeTimeDirectory: particle " + std::to_string(i) + " (id " +
                         std::to_string(particles.ids()[i]) + ") has type " + std::to_string(types[i]) + ", but " +
                         std::to_string(nTypes) + " type names are defined");
      ++counts[types[i]];
    }
    for (std::size_t t = 0; t < rows.size(); ++t) rows[t].reserve(counts[t]);
    for (std::size_t i = 0; i < particles.size(); ++i) rows[types[i]].push_back(i);
    names = writtenFields(particles, fields);
    if (const std::string why = foreignReason(caseDir / timeName); !why.empty())
      throw FatalError("'" + (caseDir / timeName).string() + "' " + why +
                       ", so Spume did not write it: it is not replaced (its files would be lost). Move it away.");
  } catch (const FatalError& e) {
    problem = e.what();
  }
  comm.throwFirst(problem);
  // A set is written when some rank has a particle of it (every rank then
  // writes its piece, empty or not).
  std::vector<double> total(rows.size());
  for (std::size_t t = 0; t < rows.size(); ++t) total[t] = static_cast<double>(rows[t].size());
  comm.sum(total.data(), total.size());

  const fs::path tmp = caseDir / ("." + timeName + ".tmp");
  std::vector<std::string> sets;
  for (std::size_t t = 0; t < rows.size(); ++t)
    if (total[t] > 0) sets.push_back(typeNames[t]);
  // The first rank prepares the hidden directory, every rank writes its
  // files into it, and the first rank puts it in place once all have: a
  // directory with a time for a name is always complete.
  const auto agree = [&](const std::string& mine) {
    try {
      comm.throwFirst(mine);
    } catch (const FatalError&) {
      std::error_code ec;
      if (comm.master()) fs::remove_all(tmp, ec);
      throw;
    }
  };
  std::string failed;
  if (comm.master()) {
    try {
      fs::create_directories(caseDir);
      fs::remove_all(tmp);
      fs::create_directory(tmp);
    } catch (const fs::filesystem_error& e) {
      failed = std::string("writeTimeDirectory: ") + e.what();
    }
  }
  agree(failed);
  try {
    for (std::size_t t = 0; t < rows.size(); ++t) {
      if (total[t] == 0) continue;
      const std::string file = pieces ? pieceName(typeNames[t], comm.rank()) : typeNames[t] + ".vtp";
      writeVtpFile(tmp / file, particles, rows[t], names, time, compression);
    }
  } catch (const std::exception& e) {
    failed = e.what();
  }
  agree(failed);
  if (comm.master()) {
    try {
      if (pieces)
        for (const auto& set : sets) writeTextFile(tmp / (set + ".pvtp"), pvtpText(particles, names, set, comm.size()));
      Dictionary written(state);
      written.add("dimensions", std::to_string(particles.dimension()));
      written.add("typeNames", listText(typeNames));
      written.add("sets", listText(sets));
      if (pieces) written.add("pieces", std::to_string(comm.size()));
      writeTextFile(tmp / "state", written.toString());
      replaceDirectory(tmp, caseDir / timeName, caseDir / ("." + timeName + ".old"));
    } catch (const std::exception& e) {
      failed = e.what();
      if (failed.rfind("writeTimeDirectory", 0) != 0) failed = "writeTimeDirectory: " + failed;
    }
  }
  agree(failed);
  return sets;
}

ParticleSet readTimeDirectory(const fs::path& dir, Dictionary* stateOut) {
  const fs::path stateFile = dir / "state";
  std::error_code ec;
  if (!fs::is_regular_file(stateFile, ec)) throw FatalError("cannot read '" + stateFile.string() + "': no such file");
  Dictionary state = Dictionary::fromFile(stateFile);
  for (const char* keyword : {"dimensions", "typeNames", "sets"})
    if (!state.found(keyword))
      throw FatalIOError(std::string("keyword '") + keyword + "' missing in the state of a time directory",
                         stateFile.string(), 0);
  const auto dimension = state.get<label>("dimensions");
  if (dimension != 2 && dimension != 3)
    throw FatalIOError("dimensions must be 2 or 3, got " + std::to_string(dimension), stateFile.string(),
                       state.lookupEntry("dimensions").line());
  const auto typeNames = state.get<std::vector<word>>("typeNames");
  const auto sets = state.get<std::vector<word>>("sets");

  ParticleSet particles(dimension);
  particles.setTypeNames(typeNames);
  // Every set carries the same arrays: the first one defines the fields (name
  // -> index of the field type in FieldData), the others must match it.
  std::map<std::string, std::size_t> layout;
  fs::path firstFile;
  std::size_t total = 0;
  // A parallel run's directory holds each set in pieces, one per rank.
  int pieces = 0;
  if (state.found("pieces")) {
    pieces = state.get<label>("pieces");
    if (pieces < 1)
      throw FatalIOError("pieces must be at least 1, got " + std::to_string(pieces), stateFile.string(),
                         state.lookupEntry("pieces").line());
  }
  std::vector<std::pair<std::string, fs::path>> files;
  for (const auto& set : sets) {
    if (pieces == 0) files.emplace_back(set, dir / (set + ".vtp"));
    for (int r = 0; r < pieces; ++r) files.emplace_back(set, dir / pieceName(set, r));
  }
  for (const auto& [set, file] : files) {
    const auto type = particles.findType(set);
    if (type < 0)
      throw FatalIOError("set '" + set + "' is not one of the typeNames", stateFile.string(),
                         state.lookupEntry("sets").line());
    const std::string where = quoted(file);
    VtpData data = readVtpFile(file);

    auto ids = data.arrays.find("id");
    auto types = data.arrays.find("type");
    if (ids == data.arrays.end() || !std::holds_alternative<std::vector<globalId>>(ids->second))
      throw FatalError("cannot read " + where + ": no Int64 array 'id'");
    if (types == data.arrays.end() || !std::holds_alternative<std::vector<label>>(types->second))
      throw FatalError("cannot read " + where + ": no Int32 array 'type'");
    for (const auto t : std::get<std::vector<label>>(types->second))
      if (t != type)
        throw FatalError("cannot read " + where + ": a particle has type " + std::to_string(t) + ", set '" + set +
                         "' is type " + std::to_string(type));
    if (layout.empty()) {
      firstFile = file;
      for (const auto& [name, values] : data.arrays) {
        layout[name] = values.index();
        std::visit(
            [&](const auto& v) {
              using T = typename std::decay_t<decltype(v)>::value_type;
              particles.addField<T>(name, zero<T>());
            },
            values);
      }
    }
    for (const auto& [name, index] : layout) {
      auto found = data.arrays.find(name);
      if (found == data.arrays.end()) throw FatalError("cannot read " + where + ": no array '" + name + "'");
      if (found->second.index() != index)
        throw FatalError("cannot read " + where + ": array '" + name + "' has another type than in " +
                         quoted(firstFile));
    }
    for (const auto& [name, values] : data.arrays)
      if (!layout.count(name))
        throw FatalError("cannot read " + where + ": array '" + name + "' is not in " + quoted(firstFile));

    total += data.points.size();
    // The first set's arrays become the fields and the others are appended:
    // at 1 M particles one more copy costs as much as the rest of the read.
    appendValues(particles.positions(), data.points);
    for (auto& [name, values] : data.arrays)
      std::visit(
          [&](auto& v) { appendValues(particles.field<typename std::decay_t<decltype(v)>::value_type>(name), v); },
          values);
  }
  // Every field now has `total` values; this only records the size.
  particles.resize(total);
  // A NaN or inf read from disk would only show steps later, far from its
  // file (or send the pressure solver through its iteration limit on a NaN
  // residual): it is named where it is read.
  if (const auto bad = particles.firstNonFinite()) {
    const std::size_t i = bad->index;
    const std::string set = typeNames[particles.types()[i]];
    throw FatalError("cannot read " + quoted(dir / (set + (pieces ? ".pvtp" : ".vtp"))) + ": " +
                     (bad->field == "position" ? std::string("the position") : "field '" + bad->field + "'") +
                     " of particle " + std::to_string(particles.ids()[i]) + " is not finite");
  }
  if (stateOut) *stateOut = std::move(state);
  return particles;
}

std::vector<TimeDirectoryInfo> listTimeDirectories(const fs::path& caseDir) {
  std::vector<TimeDirectoryInfo> times;
  std::error_code ec;
  if (!fs::is_directory(caseDir, ec)) return times;
  try {
    for (const auto& entry : fs::directory_iterator(caseDir)) {
      const std::string name = entry.path().filename().string();
      // Hidden names are writes in progress or interrupted (".0.1.tmp").
      if (name.empty() || name.front() == '.') continue;
      scalar value = 0;
      if (!timeFromName(name, value)) continue;
      if (!entry.is_directory() || !fs::is_regular_file(entry.path() / "state")) continue;
      times.push_back({value, name});
    }
  } catch (const fs::filesystem_error& e) {
    throw FatalError(std::string("listTimeDirectories: ") + e.what());
  }
  std::sort(times.begin(), times.end(),
            [](const auto& a, const auto& b) { return a.time != b.time ? a.time < b.time : a.name < b.name; });
  return times;
}

bool timeFromName(const std::string& name, scalar& value) {
  if (name.empty() || name.front() == '.') return false;
  const char* end = name.data() + name.size();
  const auto result = std::from_chars(name.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

void removeTimeDirectory(const fs::path& caseDir, const std::string& name) {
  const fs::path aside = caseDir / ("." + name + ".removed");
  std::error_code ec;
  fs::remove_all(aside, ec);
  fs::rename(caseDir / name, aside, ec);
  fs::remove_all(ec ? caseDir / name : aside);
}

std::vector<ForeignDirectory> foreignTimeDirectories(const fs::path& caseDir) {
  std::vector<ForeignDirectory> found;
  std::error_code ec;
  if (!fs::is_directory(caseDir, ec)) return found;
  try {
    for (const auto& entry : fs::directory_iterator(caseDir)) {
      const std::string name = entry.path().filename().string();
      scalar value = 0;
      if (!timeFromName(name, value)) continue;
      if (std::string why = foreignReason(entry.path()); !why.empty()) found.push_back({value, name, why});
    }
  } catch (const fs::filesystem_error& e) {
    throw FatalError(std::string("foreignTimeDirectories: ") + e.what());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return found;
}

void writePvdIndex(const fs::path& caseDir) {
  fs::path dir = fs::absolute(caseDir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  const std::string caseName = dir.filename().string();
  if (caseName.empty()) throw FatalError("writePvdIndex: '" + caseDir.string() + "' has no name to call the index");

  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  xml += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  xml += "\">\n  <Collection>\n";
  // ParaView matches the pieces of successive times by part number, so a set
  // keeps the number it got when it first appeared.
  std::map<std::string, std::size_t> parts;
  for (const auto& time : listTimeDirectories(caseDir)) {
    const Dictionary state = Dictionary::fromFile(caseDir / time.name / "state");
    const auto sets = state.get<std::vector<word>>("sets");
    const std::string extension = state.found("pieces") ? ".pvtp" : ".vtp";
    for (const auto& set : sets) {
      const auto part = parts.emplace(set, parts.size()).first->second;
      xml += "    <DataSet timestep=\"" + xmlAttribute(time.name) + "\" group=\"\" part=\"" + std::to_string(part) +
             "\" file=\"" + xmlAttribute(time.name + "/" + set + extension) + "\"/>\n";
    }
  }
  xml += "  </Collection>\n</VTKFile>\n";

  const fs::path tmp = caseDir / ("." + caseName + ".pvd.tmp");
  try {
    writeTextFile(tmp, xml);
  } catch (const FatalError&) {
    std::error_code ec;
    fs::remove(tmp, ec);  // a full disk leaves no partial index behind
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, caseDir / (caseName + ".pvd"), ec);
  if (ec) throw FatalError("writePvdIndex: cannot rename '" + tmp.string() + "': " + ec.message());
}

}  // namespace Spume
