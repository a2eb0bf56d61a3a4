#pragma once
// All particles of a case (fluid, walls, dummies, bodies) in one set, fields
// by name in structure-of-arrays form. The integer field "type" indexes
// typeNames(); the writer writes one file per type ("fluid.vtp", ...).
// "position" (Vec3) and "id" (globalId, stable for the whole run) always exist.
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace Spume {

class ParticleSet {
 public:
  using FieldData = std::variant<std::vector<scalar>, std::vector<Vec3>, std::vector<label>, std::vector<globalId>>;

  explicit ParticleSet(int dimension = 2);

  int dimension() const { return dimension_; }
  std::size_t size() const { return size_; }
  // Resize every field; new entries take the field's default value.
  void resize(std::size_t n);

  // Add a field (no-op returning the existing one if present with that type).
  template <class T>
  std::vector<T>& addField(const std::string& name, const T& init = T{});
  template <class T>
  std::vector<T>& field(const std::string& name);
  template <class T>
  const std::vector<T>& field(const std::string& name) const;
  bool hasField(const std::string& name) const { return fields_.count(name) != 0; }
  void removeField(const std::string& name);
  std::vector<std::string> fieldNames() const;
  const std::map<std::string, FieldData>& fields() const { return fields_; }
  std::map<std::string, FieldData>& fields() { return fields_; }

  std::vector<Vec3>& positions() { return field<Vec3>("position"); }
  const std::vector<Vec3>& positions() const { return field<Vec3>("position"); }
  std::vector<globalId>& ids() { return field<globalId>("id"); }
  const std::vector<globalId>& ids() const { return field<globalId>("id"); }
  std::vector<label>& types() { return field<label>("type"); }
  const std::vector<label>& types() const { return field<label>("type"); }

  // Particle types: "fluid", "wall", "dummy", ... The index is the value of
  // the "type" field.
  const std::vector<std::string>& typeNames() const { return typeNames_; }
  label typeIndex(const std::string& name);       // adds the name if new
  label findType(const std::string& name) const;  // -1 if absent
  void setTypeNames(std::vector<std::string> names) { typeNames_ = std::move(names); }

  // Apply a permutation to every field: new[i] = old[perm[i]]; a shorter
  // perm also drops the particles it does not name.
  void reorder(const std::vector<label>& perm);
  // Append a copy of each particle `from` names (every field, id included:
  // the caller gives the copies their own ids).
  void append(const std::vector<label>& from);

  // Becomes a copy of o, in its own storage where it can: a field of the
  // same name and type is copied into the vector it has (no allocation when
  // the sizes hold, as for the snapshot a run keeps every few steps; a fresh
  // allocation costs a page fault a page on first touch).
  void copyFrom(const ParticleSet& o);

  // The first value that is not finite: a position ("position") or a value
  // of a floating field, and its particle's index; none when all are.
  struct NonFinite {
    std::string field;
    std::size_t index;
  };
  std::optional<NonFinite> firstNonFinite() const;

 private:
  int dimension_;
  std::size_t size_ = 0;
  std::map<std::string, FieldData> fields_;
  std::map<std::string, FieldData> defaults_;  // one-element vectors holding the init value
  std::vector<std::string> typeNames_;
};

}  // namespace Spume
