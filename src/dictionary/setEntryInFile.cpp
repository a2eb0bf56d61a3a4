// In-place editing of one entry (spumeDictionary -set): only the bytes of the
// value change, so comments and layout elsewhere survive.
#include <cctype>
#include <fstream>
#include <sstream>

#include "dictionary/Dictionary.hpp"
#include "dictionary/DictionaryParser.hpp"

namespace Spume {

namespace {

std::vector<std::string> pathParts(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '/');) {
    if (!p.empty()) parts.push_back(p);
  }
  return parts;
}

std::string padded(const std::string& key) { return key + std::string(key.size() < 16 ? 16 - key.size() : 1, ' '); }

// New entries (and any missing sub-dictionaries) as indented lines.
std::string block(const std::vector<std::string>& parts, std::size_t i, const std::string& value,
                  const std::string& indent) {
  if (i + 1 == parts.size()) return indent + padded(parts[i]) + value + ";\n";
  return indent + parts[i] + "\n" + indent + "{\n" + block(parts, i + 1, value, indent + "    ") + indent + "}\n";
}

// The same on one line, for a dictionary written on one line.
std::string compact(const std::vector<std::string>& parts, std::size_t i, const std::string& value) {
  if (i + 1 == parts.size()) return parts[i] + " " + value + ";";
  return parts[i] + " { " + compact(parts, i + 1, value) + " }";
}

}  // namespace

void setEntryInFile(const std::filesystem::path& file, const std::string& path, const std::string& value) {
  const std::string fileName = file.string();
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw FatalError("cannot open file '" + fileName + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const Dictionary dict = DictionaryParser::parseString(text, fileName);
  const auto parts = pathParts(path);
  if (parts.empty()) throw FatalError("no entry name given to set in '" + fileName + "'");

  const auto editable = [&](const Entry& e, const std::string& what) {
    if (e.file() != fileName) {
      throw FatalError("cannot set '" + path + "' in '" + fileName + "': " + what + " comes from file '" + e.file() +
                       "' (line " + std::to_string(e.line()) + "); edit that file");
    }
    if (!e.hasRange_) {
      throw FatalError("cannot set '" + path + "' in '" + fileName + "': " + what + " is a copy made by a $macro" +
                       " (line " + std::to_string(e.line()) + ")");
    }
  };

  const Dictionary* d = &dict;
  const Entry* holder = nullptr;  // the entry whose sub-dictionary is d
  std::size_t i = 0;
  for (; i + 1 < parts.size(); ++i) {
    const auto it = d->index_.find(parts[i]);
    if (it == d->index_.end()) break;
    if (!it->second->isDict()) {
      throw FatalError("cannot set '" + path + "' in '" + fileName + "': '" + parts[i] + "' (line " +
                       std::to_string(it->second->line()) + ") is not a dictionary");
    }
    holder = it->second;
    d = &it->second->dict();
  }

  std::string out;
  bool existed = false;
  if (i + 1 == parts.size()) {
    if (const auto it = d->index_.find(parts.back()); it != d->index_.end()) {
      const Entry& e = *it->second;
      editable(e, "the entry");
      // A sub-dictionary's range is its braces, which a plain value replaces with `value;`.
      const std::string replacement = e.isDict() ? value + ";" : value;
      const bool space = e.valueBegin_ > 0 && !std::isspace(static_cast<unsigned char>(text[e.valueBegin_ - 1]));
      out = text.substr(0, e.valueBegin_) + (space ? " " : "") + replacement + text.substr(e.valueEnd_);
      existed = true;
    }
  }
  if (!existed) {
    if (!holder) {
      out = text;
      if (!out.empty() && out.back() != '\n') out += '\n';
      out += block(parts, i, value, "");
    } else {
      editable(*holder, "dictionary '" + holder->keyword() + "'");
      const std::size_t brace = holder->valueEnd_ - 1;
      const std::size_t lineStart = text.rfind('\n', brace == 0 ? 0 : brace - 1);
      const std::size_t from = lineStart == std::string::npos ? 0 : lineStart + 1;
      const std::string before = text.substr(from, brace - from);
      if (before.find_first_not_of(" \t") == std::string::npos && from > holder->valueBegin_) {
        out = text.substr(0, from) + block(parts, i, value, before + "    ") + text.substr(from);
      } else {
        const bool space = brace > 0 && !std::isspace(static_cast<unsigned char>(text[brace - 1]));
        out = text.substr(0, brace) + (space ? " " : "") + compact(parts, i, value) + " " + text.substr(brace);
      }
    }
  }

  // Never write a file that no longer reads back with the new value in place.
  try {
    const Dictionary check = DictionaryParser::parseString(out, fileName);
    const Entry* e = check.findEntry(path);
    const Dictionary* parent = parts.size() == 1 ? &check : check.findDict(path.substr(0, path.rfind('/')));
    const std::size_t expected = i + 1 == parts.size() ? d->size() + (existed ? 0 : 1) : 1;
    if (!e || !parent || (i + 1 == parts.size() && parent->size() != expected)) {
      throw FatalError("the value does not read back as the single entry '" + path + "'");
    }
  } catch (const FatalError& err) {
    throw FatalError("setting '" + path + "' to '" + value + "' would leave '" + fileName +
                     "' unreadable: " + err.what());
  }

  const std::filesystem::path tmp = fileName + ".spumeDictionary.tmp";
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    os << out;
    if (!os) throw FatalError("cannot write '" + tmp.string() + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw FatalError("cannot replace '" + fileName + "': " + ec.message());
}

}  // namespace Spume
