// spumeDictionary: print, expand, query and set dictionary entries, with the
// options of OpenFOAM's foamDictionary and the file last.
#include <iostream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"

namespace {

constexpr const char* usage =
    "Usage: spumeDictionary [OPTIONS] FILE\n"
    "\n"
    "Print, expand, query and change a dictionary in OpenFOAM syntax.\n"
    "\n"
    "Options:\n"
    "  -expand          print the dictionary with #include and $macros resolved\n"
    "  -entry NAME      select one entry; NAME may be scoped, e.g. solvers/p\n"
    "  -value           with -entry: print only the value\n"
    "  -keywords        print the keywords of the dictionary (of NAME with -entry)\n"
    "  -set VALUE       with -entry: set the value of an entry the file has,\n"
    "                   keeping the rest of the file byte for byte\n"
    "  -add VALUE       with -entry: the same, adding the entry if absent\n"
    "  -help            print this message\n"
    "\n"
    "Without -entry, the whole dictionary is printed (always expanded).\n";

struct Options {
  bool expand = false, value = false, keywords = false, set = false, add = false;
  std::string entry, setValue, file;
};

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto operand = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw Spume::FatalError("option " + a + " needs an argument\n\n" + usage);
      return args[++i];
    };
    if (a == "-expand") {
      o.expand = true;
    } else if (a == "-value") {
      o.value = true;
    } else if (a == "-keywords") {
      o.keywords = true;
    } else if (a == "-entry") {
      o.entry = operand();
    } else if (a == "-set" || a == "-add") {
      o.set = true;
      o.add = a == "-add";
      o.setValue = operand();
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      throw Spume::FatalError("unknown option '" + a + "'\n\n" + usage);
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      throw Spume::FatalError("more than one file given ('" + o.file + "' and '" + a + "')\n\n" + usage);
    }
  }
  if (o.file.empty()) throw Spume::FatalError(std::string("no dictionary file given\n\n") + usage);
  if ((o.set || o.value) && o.entry.empty()) throw Spume::FatalError("-set, -add and -value need -entry NAME");
  return o;
}

void printKeywords(const Spume::Dictionary& d) {
  for (const auto& k : d.keys()) std::cout << k << '\n';
}

std::string lastComponent(const std::string& name) {
  const auto slash = name.find_last_of('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-help" || a == "--help" || a == "-h") {
        std::cout << usage;
        return 0;
      }
    }
    const Options o = parse(argc, argv);
    if (o.set) {
      // One value, as it would stand between the keyword and its ';' (a
      // value holding "; other entry" would write a second entry).
      const Spume::Dictionary probe = Spume::Dictionary::fromString("value " + o.setValue + ";", "the value of -set");
      if (probe.size() != 1 || !probe.found("value"))
        throw Spume::FatalError("the value '" + o.setValue + "' is not the value of one entry");
      // A mistyped entry is not silently added (foamDictionary adds only with -add).
      if (!o.add) Spume::Dictionary::fromFile(o.file).lookupEntry(o.entry);
      Spume::setEntryInFile(o.file, o.entry, o.setValue);
      return 0;
    }
    const Spume::Dictionary dict = Spume::Dictionary::fromFile(o.file);
    if (o.entry.empty()) {
      if (o.keywords) {
        printKeywords(dict);
      } else {
        std::cout << dict.toString();
      }
      return 0;
    }
    const Spume::Entry& e = dict.lookupEntry(o.entry);
    if (o.keywords) {
      printKeywords(e.dict());
    } else if (o.value) {
      std::cout << (e.isDict() ? e.dict().toString() : e.valueString() + "\n");
    } else {
      // Print the entry as it would appear in a file, under its own name.
      Spume::Dictionary one;
      if (e.isDict()) {
        Spume::Dictionary& sub = one.addDict(lastComponent(o.entry));
        sub = e.dict();
      } else {
        one.add(lastComponent(o.entry), e.valueString());
      }
      std::cout << one.toString();
    }
    return 0;
  } catch (const std::exception& err) {
    return Spume::reportFatal(err, "spumeDictionary");
  }
}
