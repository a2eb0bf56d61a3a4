#include "dictionary/DictionaryParser.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <sstream>

#include "core/buildConfig.hpp"

namespace Spume {

namespace {

constexpr const char* unsupportedDirectives[] = {"includeFunc",  "includeFuncIfPresent",
                                                 "includeModel", "calc",
                                                 "codeStream",   "eval",
                                                 "if",           "ifeq",
                                                 "else",         "elif",
                                                 "endif",        "message",
                                                 "warn",         "error",
                                                 "default",      "overwrite",
                                                 "merge",        "word",
                                                 "dynamicCode"};

bool isUnsupportedDirective(const std::string& name) {
  return std::find(std::begin(unsupportedDirectives), std::end(unsupportedDirectives), name) !=
         std::end(unsupportedDirectives);
}

std::string describe(const RawToken& t) {
  switch (t.kind) {
    case RawToken::Kind::String:
      return "\"" + t.text + "\"";
    case RawToken::Kind::Variable:
      return "$" + t.text;
    case RawToken::Kind::Directive:
      return "#" + t.text;
    case RawToken::Kind::Verbatim:
      return "#{...#}";
    case RawToken::Kind::End:
      return "end of file";
    default:
      return t.text;
  }
}

char closing(char open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

std::size_t countTokens(const Dictionary& d) {
  std::size_t n = 0;
  for (const auto& e : d.entries()) n += 1 + (e->isDict() ? countTokens(e->dict()) : e->tokens().size());
  return n;
}

// Keys visible from `scope` (itself and its parents), for "did you mean".
std::vector<std::string> visibleKeys(const Dictionary& scope) {
  std::vector<std::string> keys;
  for (const Dictionary* d = &scope; d; d = d->parent()) {
    const auto k = d->keys();
    keys.insert(keys.end(), k.begin(), k.end());
  }
  return keys;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto close = closestMatches(name, candidates);
  if (close.empty()) return "";
  std::string s = "\n    did you mean";
  for (std::size_t i = 0; i < close.size(); ++i) s += (i ? " or '" : " '") + close[i] + "'";
  return s + "?";
}

void appendDictTokens(std::vector<Token>& out, const Dictionary& d, const std::string& file, int line) {
  auto punct = [&](char c) { out.push_back(Token{Token::Kind::Punctuation, std::string(1, c), file, line}); };
  for (const auto& e : d.entries()) {
    out.push_back(Token{e->isPattern() ? Token::Kind::String : Token::Kind::Word, e->keyword(), file, line});
    if (e->isDict()) {
      punct('{');
      appendDictTokens(out, e->dict(), file, line);
      punct('}');
    } else {
      for (const auto& t : e->tokens()) out.push_back(Token{t.kind, t.text, file, line});
      punct(';');
    }
  }
}

}  // namespace

Token DictionaryParser::makeToken(const RawToken& t, const std::string& file) {
  Token out;
  switch (t.kind) {
    case RawToken::Kind::String:
      out.kind = Token::Kind::String;
      break;
    case RawToken::Kind::Number:
      out.kind = Token::Kind::Number;
      break;
    case RawToken::Kind::Punctuation:
      out.kind = Token::Kind::Punctuation;
      break;
    case RawToken::Kind::Verbatim:
      out.kind = Token::Kind::Verbatim;
      break;
    default:
      out.kind = Token::Kind::Word;
      break;
  }
  out.text = t.text;
  out.file = file;
  out.line = t.line;
  return out;
}

std::string DictionaryParser::readFileText(const std::filesystem::path& file, const std::string& displayName,
                                           const std::string& fromFile, int fromLine) {
  // A directory opens as an empty stream on Linux: it would read as an
  // empty dictionary.
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw FatalIOError("'" + displayName + "' is a directory, not a dictionary file",
                       fromFile.empty() ? displayName : fromFile, fromLine);
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw FatalIOError("cannot open file '" + displayName + "'", fromFile.empty() ? displayName : fromFile, fromLine);
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Dictionary DictionaryParser::parseFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::string text = readFileText(file, name, "", 0);
  return parseString(text, name);
}

Dictionary DictionaryParser::parseString(const std::string& text, const std::string& name) {
  DictionaryParser p;
  std::error_code ec;
  p.includeStack_.push_back(std::filesystem::weakly_canonical(std::filesystem::absolute(name, ec), ec).string());
  Dictionary d;
  d.file_ = name;
  d.name_ = name;
  d.line_ = 1;
  Tokenizer tok(text, name);
  p.parseEntries(d, tok, false, 0, false, nullptr);
  return d;
}

std::vector<Token> DictionaryParser::parseValue(const std::string& text, const Dictionary& scope) {
  DictionaryParser p;
  Tokenizer tok(text, scope.file());
  ValueResult v = p.readValue(scope, tok, "<value>", 1, true);
  if (tok.peek().kind != RawToken::Kind::End) {
    throw FatalIOError("a value may not contain ';' outside brackets: '" + text + "'", scope.file(), tok.peek().line);
  }
  return std::move(v.tokens);
}

void DictionaryParser::count(std::size_t n, const std::string& file, int line) {
  tokenCount_ += n;
  if (tokenCount_ > maxTokens) {
    throw FatalIOError("dictionary too large after expansion (more than " + std::to_string(maxTokens) +
                           " tokens): check for runaway $macro copies",
                       file, line);
  }
}

void DictionaryParser::parseEntries(Dictionary& dict, Tokenizer& tok, bool inBraces, int depth, bool skipHeader,
                                    std::size_t* closeEnd) {
  for (;;) {
    RawToken t = tok.next();
    switch (t.kind) {
      case RawToken::Kind::End:
        if (inBraces) {
          throw FatalIOError("unterminated dictionary '" + dict.name() + "': end of file before its closing '}'",
                             tok.file(), dict.line());
        }
        return;
      case RawToken::Kind::Punctuation:
        if (t.text[0] == '}') {
          if (!inBraces) throw FatalIOError("unbalanced '}': no dictionary is open", tok.file(), t.line);
          *closeEnd = t.end;
          return;
        }
        if (t.text[0] == ';') break;  // a stray ';', e.g. after '}'
        throw FatalIOError("expected a keyword, found '" + t.text + "'", tok.file(), t.line);
      case RawToken::Kind::Directive:
        directive(dict, tok, t, depth);
        break;
      case RawToken::Kind::Variable:
        mergeMacroDict(dict, tok, t);
        break;
      case RawToken::Kind::Word:
      case RawToken::Kind::String:
        parseKeywordEntry(dict, tok, std::move(t), depth, skipHeader);
        break;
      default:
        throw FatalIOError("expected a keyword, found '" + describe(t) + "'", tok.file(), t.line);
    }
  }
}

void DictionaryParser::parseKeywordEntry(Dictionary& dict, Tokenizer& tok, RawToken key, int depth, bool skipHeader) {
  auto e = std::make_unique<Entry>();
  e->keyword_ = std::move(key.text);
  e->file_ = tok.file();
  e->line_ = key.line;
  if (key.kind == RawToken::Kind::String) {
    e->pattern_ = true;
    e->makePattern();
  }
  count(1, tok.file(), key.line);
  if (tok.peek().isPunctuation('{')) {
    if (depth + 1 > maxNesting) {
      throw FatalIOError("dictionaries nested deeper than " + std::to_string(maxNesting) + " levels", tok.file(),
                         key.line);
    }
    const RawToken open = tok.next();
    auto sub = std::make_shared<Dictionary>();
    sub->file_ = tok.file();
    sub->line_ = key.line;
    sub->name_ = dict.name_ + "/" + e->keyword_;
    // Macros inside resolve through the parent before the sub-dictionary is attached.
    sub->parent_ = &dict;
    std::size_t closeEnd = open.end;
    parseEntries(*sub, tok, true, depth + 1, false, &closeEnd);
    e->dict_ = std::move(sub);
    e->valueBegin_ = open.begin;
    e->valueEnd_ = closeEnd;
    e->hasRange_ = true;
  } else {
    ValueResult v = readValue(dict, tok, e->keyword_, key.line, false);
    e->tokens_ = std::move(v.tokens);
    e->dict_ = std::move(v.dict);
    e->valueBegin_ = v.begin;
    e->valueEnd_ = v.end;
    e->hasRange_ = v.hasRange;
  }
  // An included file's own header describes that file, not the including one.
  if (skipHeader && e->keyword_ == "FoamFile" && e->isDict()) return;
  dict.insert(std::move(e));
}

DictionaryParser::ValueResult DictionaryParser::readValue(const Dictionary& scope, Tokenizer& tok,
                                                          const std::string& keyword, int keywordLine, bool untilEnd) {
  ValueResult r;
  std::vector<Token>& out = scratch_;
  out.clear();
  struct Open {
    char c;
    int line;
    std::string file;
  };
  std::vector<Open> open;
  // Files included inside the value: their texts and tokenizers, innermost last.
  std::deque<std::string> texts;
  std::vector<std::unique_ptr<Tokenizer>> nested;
  Tokenizer* cur = &tok;
  int lastLine = keywordLine;
  bool valueOnKeywordLine = false;
  const auto missingSemicolon = [&]() {
    return FatalIOError("missing ';' after the value of keyword '" + keyword + "'", tok.file(), keywordLine);
  };

  for (;;) {
    if (cur->peek().kind == RawToken::Kind::End) {
      if (!nested.empty()) {
        nested.pop_back();
        includeStack_.pop_back();
        cur = nested.empty() ? &tok : nested.back().get();
        continue;
      }
      if (!open.empty()) {
        throw FatalIOError(std::string("unbalanced '") + open.back().c + "': end of file before its closing '" +
                               closing(open.back().c) + "'",
                           open.back().file, open.back().line);
      }
      if (untilEnd) break;
      throw missingSemicolon();
    }
    RawToken t = cur->next();
    const bool inMain = cur == &tok;
    if (inMain) {
      if (open.empty() && valueOnKeywordLine && t.line > lastLine &&
          (t.kind == RawToken::Kind::Word || t.kind == RawToken::Kind::Directive)) {
        // A keyword-like token starting a new line after a complete-looking value:
        // far more often a forgotten ';' than a value continued on the next line.
        throw missingSemicolon();
      }
      if (t.line == keywordLine) valueOnKeywordLine = true;
      lastLine = t.line;
    }

    if (t.kind == RawToken::Kind::Punctuation) {
      const char c = t.text[0];
      if (c == ';' && open.empty()) {
        if (!inMain) {
          throw FatalIOError("';' outside brackets in a file included inside the value of '" + keyword + "'",
                             cur->file(), t.line);
        }
        if (!r.hasRange) {
          r.begin = r.end = t.begin;
          r.hasRange = true;
        }
        break;
      }
      if (c == '(' || c == '[' || c == '{') {
        open.push_back({c, t.line, cur->file()});
        if (open.size() > static_cast<std::size_t>(maxNesting)) {
          throw FatalIOError("brackets nested deeper than " + std::to_string(maxNesting) + " levels", cur->file(),
                             t.line);
        }
      } else if (c == ')' || c == ']' || c == '}') {
        if (open.empty()) {
          if (c == '}' && inMain && !untilEnd) throw missingSemicolon();
          throw FatalIOError(std::string("unbalanced '") + c + "': no matching opening bracket", cur->file(), t.line);
        }
        if (closing(open.back().c) != c) {
          throw FatalIOError(std::string("unbalanced brackets: '") + c + "' closes the '" + open.back().c +
                                 "' opened at line " + std::to_string(open.back().line),
                             cur->file(), t.line);
        }
        open.pop_back();
      }
      out.push_back(makeToken(t, cur->file()));
      count(1, cur->file(), t.line);
    } else if (t.kind == RawToken::Kind::Variable) {
      const Entry* m = findMacro(scope, t.text, cur->file(), t.line);
      if (!m) {
        throw FatalIOError("macro '$" + t.text + "' is undefined in dictionary '" + scope.name() + "'" +
                               didYouMean(t.text, visibleKeys(scope)),
                           cur->file(), t.line);
      }
      m->markUsed();
      if (m->isDict() && inMain && open.empty() && out.empty() && !untilEnd && tok.peek().isPunctuation(';')) {
        // `key $dict;` makes key a copy of the dictionary.
        r.dict = std::make_shared<Dictionary>(m->dict());
        clearRanges(*r.dict);
        count(countTokens(*r.dict), cur->file(), t.line);
        r.begin = t.begin;
        r.end = t.end;
        r.hasRange = true;
        tok.next();
        break;
      }
      const std::size_t before = out.size();
      if (m->isDict()) {
        out.push_back(Token{Token::Kind::Punctuation, "{", cur->file(), t.line});
        appendDictTokens(out, m->dict(), cur->file(), t.line);
        out.push_back(Token{Token::Kind::Punctuation, "}", cur->file(), t.line});
      } else {
        for (const auto& mt : m->tokens()) out.push_back(Token{mt.kind, mt.text, cur->file(), t.line});
      }
      count(out.size() - before, cur->file(), t.line);
    } else if (t.kind == RawToken::Kind::Directive) {
      if (t.text == "include" || t.text == "includeIfPresent" || t.text == "sinclude") {
        const RawToken fileTok = cur->next();
        if (fileTok.kind != RawToken::Kind::String && fileTok.kind != RawToken::Kind::Word) {
          throw FatalIOError("expected a file name after '#" + t.text + "', found '" + describe(fileTok) + "'",
                             cur->file(), t.line);
        }
        const std::filesystem::path path = includePath(scope, *cur, fileTok);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) {
          if (t.text != "include") continue;
          throw FatalIOError("cannot find include file '" + fileTok.text + "' (looked for '" + path.string() + "')",
                             cur->file(), t.line);
        }
        const std::string canon = std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec).string();
        if (std::find(includeStack_.begin(), includeStack_.end(), canon) != includeStack_.end()) {
          throw FatalIOError(
              "include cycle: '" + cur->file() + "' includes '" + path.string() + "', which is already being read",
              cur->file(), t.line);
        }
        if (includeStack_.size() > static_cast<std::size_t>(maxIncludeDepth)) {
          throw FatalIOError("includes nested deeper than " + std::to_string(maxIncludeDepth) + " levels", cur->file(),
                             t.line);
        }
        texts.push_back(readFileText(path, path.string(), cur->file(), t.line));
        includeStack_.push_back(canon);
        nested.push_back(std::make_unique<Tokenizer>(texts.back(), path.string()));
        cur = nested.back().get();
        continue;
      }
      throw FatalIOError((isUnsupportedDirective(t.text) ? "directive '#" + t.text + "' is not supported by Spume"
                                                         : "unknown directive '#" + t.text + "'"),
                         cur->file(), t.line);
    } else {
      out.push_back(makeToken(t, cur->file()));
      count(1, cur->file(), t.line);
    }
    if (inMain) {
      if (!r.hasRange) r.begin = t.begin;
      r.end = t.end;
      r.hasRange = true;
    }
  }
  r.tokens.assign(std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
  return r;
}

void DictionaryParser::mergeMacroDict(Dictionary& dict, Tokenizer& tok, const RawToken& t) {
  const Entry* m = findMacro(dict, t.text, tok.file(), t.line);
  if (!m) {
    throw FatalIOError("macro '$" + t.text + "' is undefined in dictionary '" + dict.name() + "'" +
                           didYouMean(t.text, visibleKeys(dict)),
                       tok.file(), t.line);
  }
  if (!m->isDict()) {
    throw FatalIOError("macro '$" + t.text + "' names a value, not a dictionary: it cannot stand as an entry",
                       tok.file(), t.line);
  }
  m->markUsed();
  // Copy first: the source may be this dictionary or one it is part of.
  Dictionary copy(m->dict());
  clearRanges(copy);
  count(countTokens(copy), tok.file(), t.line);
  dict.mergeFrom(std::move(copy));
  if (tok.peek().isPunctuation(';')) tok.next();
}

void DictionaryParser::directive(Dictionary& dict, Tokenizer& tok, const RawToken& t, int depth) {
  const std::string& name = t.text;
  if (name == "include" || name == "includeIfPresent" || name == "sinclude") {
    const RawToken fileTok = tok.next();
    if (fileTok.kind != RawToken::Kind::String && fileTok.kind != RawToken::Kind::Word) {
      throw FatalIOError("expected a file name after '#" + name + "', found '" + describe(fileTok) + "'", tok.file(),
                         t.line);
    }
    include(dict, tok, t, fileTok, name != "include", depth);
  } else if (name == "includeEtc" || name == "includeEtcIfPresent") {
    const RawToken fileTok = tok.next();
    if (fileTok.kind != RawToken::Kind::String && fileTok.kind != RawToken::Kind::Word) {
      throw FatalIOError("expected a file name after '#" + name + "', found '" + describe(fileTok) + "'", tok.file(),
                         t.line);
    }
    includeEtc(dict, tok, t, fileTok, name == "includeEtcIfPresent", depth);
  } else if (name == "remove") {
    std::vector<RawToken> keys;
    RawToken arg = tok.next();
    if (arg.isPunctuation('(')) {
      for (RawToken k = tok.next(); !k.isPunctuation(')'); k = tok.next()) {
        if (k.kind != RawToken::Kind::Word && k.kind != RawToken::Kind::String) {
          throw FatalIOError("expected a keyword in the list of #remove, found '" + describe(k) + "'", tok.file(),
                             k.line);
        }
        keys.push_back(std::move(k));
      }
    } else if (arg.kind == RawToken::Kind::Word || arg.kind == RawToken::Kind::String) {
      keys.push_back(std::move(arg));
    } else {
      throw FatalIOError("expected a keyword or a list of keywords after #remove, found '" + describe(arg) + "'",
                         tok.file(), t.line);
    }
    for (const auto& k : keys) {
      if (k.kind == RawToken::Kind::Word) {
        dict.remove(k.text);
        continue;
      }
      Entry probe;
      probe.keyword_ = k.text;
      probe.file_ = tok.file();
      probe.line_ = k.line;
      probe.makePattern();
      for (std::size_t i = dict.entries_.size(); i-- > 0;) {
        if (probe.matches(dict.entries_[i]->keyword_)) dict.removeAt(i);
      }
    }
  } else if (name == "inputMode") {
    warning("#inputMode is ignored: Spume always merges later entries into earlier ones", tok.file(), t.line);
    if (tok.peek().kind == RawToken::Kind::Word) tok.next();
  } else if (isUnsupportedDirective(name)) {
    throw FatalIOError("directive '#" + name + "' is not supported by Spume", tok.file(), t.line);
  } else {
    throw FatalIOError("unknown directive '#" + name + "'", tok.file(), t.line);
  }
}

std::filesystem::path DictionaryParser::includePath(const Dictionary& scope, const Tokenizer& tok,
                                                    const RawToken& fileToken) {
  // $VAR and ${VAR} in a file name: a dictionary entry first, then the environment.
  const std::string& s = fileToken.text;
  std::string expanded;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] != '$') {
      expanded += s[i++];
      continue;
    }
    std::string var;
    if (i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t close = s.find('}', i + 2);
      if (close == std::string::npos) {
        throw FatalIOError("unterminated '${' in include file name '" + s + "'", tok.file(), fileToken.line);
      }
      var = s.substr(i + 2, close - i - 2);
      i = close + 1;
    } else {
      std::size_t j = i + 1;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      var = s.substr(i + 1, j - i - 1);
      i = j;
    }
    const Entry* e = var.empty() ? nullptr : findMacro(scope, var, tok.file(), fileToken.line);
    if (e && !e->isDict() && e->tokens().size() == 1) {
      e->markUsed();
      expanded += e->tokens()[0].text;
    } else if (const char* env = var.empty() ? nullptr : std::getenv(var.c_str())) {
      expanded += env;
    } else {
      throw FatalIOError("cannot expand '$" + var + "' in include file name '" + s + "'", tok.file(), fileToken.line);
    }
  }
  std::filesystem::path p(expanded);
  if (p.is_relative()) p = std::filesystem::path(tok.file()).parent_path() / p;
  return p.lexically_normal();
}

void DictionaryParser::include(Dictionary& dict, Tokenizer& tok, const RawToken& t, const RawToken& fileToken,
                               bool optional, int depth) {
  const std::filesystem::path path = includePath(dict, tok, fileToken);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (optional) return;
    throw FatalIOError("cannot find include file '" + fileToken.text + "' (looked for '" + path.string() + "')",
                       tok.file(), t.line);
  }
  includeFile(dict, tok, t, path, depth);
}

namespace {

std::vector<std::filesystem::path> etcDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* d = std::getenv("SPUME_ETC"); d && *d) dirs.emplace_back(d);
  if (const char* d = std::getenv("SPUME_DIR"); d && *d) dirs.emplace_back(std::filesystem::path(d) / "etc");
  dirs.emplace_back(SPUME_ETC_SOURCE_DIR);
  dirs.emplace_back(SPUME_ETC_INSTALL_DIR);
  return dirs;
}

}  // namespace

void DictionaryParser::includeEtc(Dictionary& dict, Tokenizer& tok, const RawToken& t, const RawToken& fileToken,
                                  bool optional, int depth) {
  const std::filesystem::path name = fileToken.text;
  if (name.is_absolute() || name.empty() ||
      std::find(name.begin(), name.end(), std::filesystem::path("..")) != name.end()) {
    throw FatalIOError("#includeEtc takes a file name relative to Spume's etc directory, not '" + fileToken.text + "'",
                       tok.file(), t.line);
  }
  std::string searched;
  std::error_code ec;
  for (const auto& dir : etcDirectories()) {
    const std::filesystem::path path = (dir / name).lexically_normal();
    if (std::filesystem::is_regular_file(path, ec)) return includeFile(dict, tok, t, path, depth);
    searched += (searched.empty() ? "" : ", ") + path.string();
  }
  if (optional) return;
  throw FatalIOError("cannot find '" + fileToken.text + "' in Spume's etc directories (looked for " + searched + ")",
                     tok.file(), t.line);
}

void DictionaryParser::includeFile(Dictionary& dict, Tokenizer& tok, const RawToken& t,
                                   const std::filesystem::path& path, int depth) {
  std::error_code ec;
  const std::string canon = std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec).string();
  if (std::find(includeStack_.begin(), includeStack_.end(), canon) != includeStack_.end()) {
    throw FatalIOError(
        "include cycle: '" + tok.file() + "' includes '" + path.string() + "', which is already being read", tok.file(),
        t.line);
  }
  if (includeStack_.size() > static_cast<std::size_t>(maxIncludeDepth)) {
    throw FatalIOError("includes nested deeper than " + std::to_string(maxIncludeDepth) + " levels", tok.file(),
                       t.line);
  }
  const std::string text = readFileText(path, path.string(), tok.file(), t.line);
  includeStack_.push_back(canon);
  Tokenizer sub(text, path.string());
  parseEntries(dict, sub, false, depth, true, nullptr);
  includeStack_.pop_back();
}

namespace {

const Dictionary& parentOf(const Dictionary& d, const std::string& macro, const std::string& file, int line) {
  if (!d.parent()) {
    throw FatalIOError("macro '$" + macro + "': dictionary '" + d.name() + "' has no parent", file, line);
  }
  return *d.parent();
}

}  // namespace

const Entry* DictionaryParser::searchIn(const Dictionary& d, const std::string& key, bool recursive) {
  return d.search(key, recursive);
}

// OpenFOAM's dot scoping: ":a.b" starts at the top (handled by the caller);
// leading dots go up one parent per extra dot; "a.b" enters a.
const Entry* DictionaryParser::dotScoped(const Dictionary& d, const std::string& key, bool recursive,
                                         const std::string& macro, const std::string& file, int line) {
  std::size_t pos = key.find('.');
  if (pos == std::string::npos) return searchIn(d, key, recursive);
  if (pos == 0) {
    const Dictionary* p = &d;
    std::size_t i = 1;
    for (; i < key.size() && key[i] == '.'; ++i) p = &parentOf(*p, macro, file, line);
    return dotScoped(*p, key.substr(i), false, macro, file, line);
  }
  const Entry* first = searchIn(d, key.substr(0, pos), false);
  // Keywords may contain dots themselves: try a.b, a.b.c, ... as whole keys.
  while (!(first && first->isDict())) {
    pos = key.find('.', pos + 1);
    first = searchIn(d, key.substr(0, pos), false);
    if (pos == std::string::npos) return first;
  }
  return dotScoped(first->dict(), key.substr(pos), false, macro, file, line);
}

const Entry* DictionaryParser::findMacro(const Dictionary& scope, const std::string& name, const std::string& file,
                                         int line) {
  if (name.empty()) return nullptr;
  if (name.find('/') != std::string::npos) {
    // As in OpenFOAM (checked against foamDictionary v1912), no part of a
    // slash path searches the parents: "../x" is x in the parent itself.
    const Dictionary* d = name[0] == '/' ? &scope.topDict() : &scope;
    std::vector<std::string> parts;
    std::stringstream ss(name);
    for (std::string part; std::getline(ss, part, '/');) {
      if (!part.empty()) parts.push_back(part);
    }
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts[i] == ".") continue;
      if (parts[i] == "..") {
        d = &parentOf(*d, name, file, line);
        continue;
      }
      const Entry* e = searchIn(*d, parts[i], false);
      if (!e) return nullptr;
      if (i + 1 == parts.size()) return e;
      if (!e->isDict()) return nullptr;
      d = &e->dict();
    }
    return nullptr;
  }
  if (name[0] == ':' || name[0] == '^') return dotScoped(scope.topDict(), name.substr(1), false, name, file, line);
  return dotScoped(scope, name, true, name, file, line);
}

void DictionaryParser::clearRanges(Dictionary& d) {
  for (const auto& e : d.entries_) {
    e->hasRange_ = false;
    if (e->dict_) clearRanges(*e->dict_);
  }
}

}  // namespace Spume
