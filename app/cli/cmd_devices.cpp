// seaway devices: the device types a case's `devices` list takes, each with its keys, from the
// component registry (case/components.h): the docs' device tables.

#include <iostream>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/case/components.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway devices [--markdown] [--out FILE]\n\n"
    "Lists the device types a case's `devices` list takes (type: NAME), from the registry\n"
    "the case parser uses. --markdown prints each type's paragraph and its table of keys\n"
    "(meaning, quantity, default): the device reference of the docs (doc/case-file.md);\n"
    "--out writes it to FILE (atomically) instead of standard output.\n";

int runDevices(Args& args) {
  const bool markdown = args.flag("markdown");
  const auto out = args.value("out");
  args.finish();
  std::string text;
  if (markdown) {
    text = deviceDocs();
  } else {
    for (const DeviceType* t : deviceTypes()) {
      text += t->type + ":";
      for (const ComponentKey& k : t->keys)
        text += " " + k.name;
      text += "\n";
    }
  }
  if (out) {
    AtomicFile file(*out);
    file.stream() << text;
    file.commit();
  } else {
    std::cout << text;
  }
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"devices", "the device types of the case file and their keys", kHelp,
                       runDevices});

}  // namespace seaway::cli
