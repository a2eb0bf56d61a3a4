#pragma once
// The model of a family that a dictionary names under `key` (the keyword k
// is "key/type"), the way system/schemes names its models:
//   key { type name; ... }   the named model, reading that sub-dictionary
//   key { ... }              k's default, reading that sub-dictionary
//   key name;                the named model, with no parameters
//   (absent)                 k's default, with no parameters
// The family's factory takes the model's dictionary (F::Table over
// const Dictionary&). `name`, if given, receives the model's name.
#include <memory>
#include <string_view>
#include <vector>

#include "dictionary/Keyword.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

template <class F>
std::unique_ptr<F> selectModel(const Dictionary& parent, const Keyword<word>& k, word* name = nullptr) {
  static const Dictionary empty;
  const std::string key(k.name(), std::string_view(k.name()).find('/'));
  const Entry* e = parent.findEntry(key);
  word chosen = k.defaultValue();
  std::unique_ptr<F> model;
  if (!e) {
    model = F::Table::New(chosen, parent.file(), parent.line(), empty);
  } else if (e->isDict()) {
    const Dictionary& d = e->dict();
    if (d.found("type")) {
      chosen = Dictionary::convert<word>(d.lookupEntry("type"));
      model = F::Table::New(d, "type", d);
    } else {
      model = F::Table::New(chosen, d.file(), d.line(), d);
    }
  } else {
    chosen = Dictionary::convert<word>(*e);
    model = F::Table::New(chosen, e->file(), e->line(), empty);
  }
  if (name) *name = chosen;
  return model;
}

// The models of family F that a dictionary lists under `key`, any number,
//   key { name { type X; ... } name2 { type Y; ... } }
// in the order written; none when the entry is absent. An entry of the list
// that is not a dictionary is a located error.
template <class F>
std::vector<std::unique_ptr<F>> selectModels(const Dictionary& parent, const std::string& key) {
  std::vector<std::unique_ptr<F>> models;
  const Dictionary* d = parent.findDict(key);
  if (!d) return models;
  for (const auto& e : d->entries()) {
    if (!e->isDict()) throw FatalIOError(key + ": '" + e->keyword() + "' is not a dictionary { type ...; }", *e);
    e->markUsed();
    models.push_back(F::Table::New(e->dict(), "type", e->dict()));
  }
  return models;
}

}  // namespace Spume
