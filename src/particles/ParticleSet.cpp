#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace Spume {

ParticleSet::ParticleSet(int dimension) : dimension_(dimension) {
  if (dimension != 2 && dimension != 3)
    throw FatalError("ParticleSet: dimension must be 2 or 3, got " + std::to_string(dimension));
  addField<Vec3>("position", Vec3::Zero());
  addField<globalId>("id", 0);
  addField<label>("type", 0);
}

void ParticleSet::resize(std::size_t n) {
  for (auto& [name, data] : fields_) {
    const auto& def = defaults_.at(name);
    std::visit(
        [&](auto& v) {
          using V = std::decay_t<decltype(v)>;
          v.resize(n, std::get<V>(def)[0]);
        },
        data);
  }
  size_ = n;
}

template <class T>
std::vector<T>& ParticleSet::addField(const std::string& name, const T& init) {
  auto it = fields_.find(name);
  if (it != fields_.end()) {
    if (!std::holds_alternative<std::vector<T>>(it->second))
      throw FatalError("ParticleSet: field '" + name + "' exists with another type");
    return std::get<std::vector<T>>(it->second);
  }
  defaults_[name] = std::vector<T>{init};
  auto& data = fields_[name];
  data = std::vector<T>(size_, init);
  return std::get<std::vector<T>>(data);
}

template <class T>
std::vector<T>& ParticleSet::field(const std::string& name) {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw FatalError("ParticleSet: no field '" + name + "'");
  if (!std::holds_alternative<std::vector<T>>(it->second))
    throw FatalError("ParticleSet: field '" + name + "' has another type");
  return std::get<std::vector<T>>(it->second);
}

template <class T>
const std::vector<T>& ParticleSet::field(const std::string& name) const {
  return const_cast<ParticleSet*>(this)->field<T>(name);
}

#define SPUME_PARTICLESET_INSTANTIATE(T)                                           \
  template std::vector<T>& ParticleSet::addField<T>(const std::string&, const T&); \
  template std::vector<T>& ParticleSet::field<T>(const std::string&);              \
  template const std::vector<T>& ParticleSet::field<T>(const std::string&) const;
SPUME_PARTICLESET_INSTANTIATE(scalar)
SPUME_PARTICLESET_INSTANTIATE(Vec3)
SPUME_PARTICLESET_INSTANTIATE(label)
SPUME_PARTICLESET_INSTANTIATE(globalId)
#undef SPUME_PARTICLESET_INSTANTIATE

void ParticleSet::removeField(const std::string& name) {
  if (name == "position" || name == "id" || name == "type")
    throw FatalError("ParticleSet: field '" + name + "' cannot be removed");
  fields_.erase(name);
  defaults_.erase(name);
}

std::vector<std::string> ParticleSet::fieldNames() const {
  std::vector<std::string> names;
  for (const auto& [name, data] : fields_) names.push_back(name);
  return names;
}

label ParticleSet::typeIndex(const std::string& name) {
  label i = findType(name);
  if (i >= 0) return i;
  typeNames_.push_back(name);
  return static_cast<label>(typeNames_.size() - 1);
}

label ParticleSet::findType(const std::string& name) const {
  auto it = std::find(typeNames_.begin(), typeNames_.end(), name);
  return it == typeNames_.end() ? -1 : static_cast<label>(it - typeNames_.begin());
}

void ParticleSet::copyFrom(const ParticleSet& o) {
  if (this == &o) return;
  bool same = fields_.size() == o.fields_.size();
  auto b = o.fields_.begin();
  for (auto a = fields_.begin(); same && a != fields_.end(); ++a, ++b)
    same = a->first == b->first && a->second.index() == b->second.index();
  if (!same) {
    *this = o;
    return;
  }
  b = o.fields_.begin();
  for (auto a = fields_.begin(); a != fields_.end(); ++a, ++b)
    std::visit(
        [&](auto& v) {
          using V = std::decay_t<decltype(v)>;
          v = std::get<V>(b->second);
        },
        a->second);
  dimension_ = o.dimension_;
  size_ = o.size_;
  defaults_ = o.defaults_;
  typeNames_ = o.typeNames_;
}

void ParticleSet::reorder(const std::vector<label>& perm) {
  if (perm.size() > size_) throw FatalError("ParticleSet::reorder: more indices than particles");
  for (auto& [name, data] : fields_) {
    std::visit(
        [&](auto& v) {
          // The scratch keeps the storage a field had before: reordered
          // every few dozen steps, the fields then swap between two
          // allocations instead of touching fresh pages (a page fault
          // each) every time.
          static thread_local std::decay_t<decltype(v)> scratch;
          // The calling thread's scratch (in the loop below, the name
          // would be each thread's own).
          auto& tmp = scratch;
          tmp.resize(perm.size());
          const std::size_t n = perm.size();
          const label* pp = perm.data();
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) tmp[i] = v[static_cast<std::size_t>(pp[i])];
          v.swap(tmp);
        },
        data);
  }
  size_ = perm.size();
}

void ParticleSet::append(const std::vector<label>& from) {
  for (label i : from)
    if (i < 0 || static_cast<std::size_t>(i) >= size_)
      throw FatalError("ParticleSet::append: no particle " + std::to_string(i));
  for (auto& [name, data] : fields_)
    std::visit(
        [&](auto& v) {
          v.reserve(size_ + from.size());
          for (label i : from) v.push_back(v[static_cast<std::size_t>(i)]);
        },
        data);
  size_ += from.size();
}

std::optional<ParticleSet::NonFinite> ParticleSet::firstNonFinite() const {
  for (const auto& [name, data] : fields_) {
    std::optional<NonFinite> bad;
    std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          for (std::size_t i = 0; i < v.size() && !bad; ++i) {
            if constexpr (std::is_same_v<T, scalar>) {
              if (!std::isfinite(v[i])) bad = NonFinite{name, i};
            } else if constexpr (std::is_same_v<T, Vec3>) {
              if (!v[i].allFinite()) bad = NonFinite{name, i};
            }
          }
        },
        data);
    if (bad) return bad;
  }
  return std::nullopt;
}

}  // namespace Spume
