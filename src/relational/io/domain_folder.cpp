#include "nidplan/relational/io/domain_folder.h"

#include <sys/stat.h>

#include "nidplan/relational/io/object_numbers.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"

namespace nidplan::relational::io {

DomainFiles DomainFiles::inFolder(const std::string& dir) {
  const std::string d = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  return {d + "symbols.dat", d + "rules.dat", d + "state.dat", d + "reward.dat",
          d + kObjectNamesFile};
}

bool hasObjectNames(const DomainFiles& files) {
  struct stat st {};
  return !files.objects.empty() && ::stat(files.objects.c_str(), &st) == 0;
}

Domain loadDomain(const DomainFiles& files, const std::vector<std::string>& more_objects) {
  Domain d;
  if (hasObjectNames(files))
    readObjectNames(util::readFile(files.objects), files.objects, d.objects);
  d.symbols = readSymbols(util::readFile(files.symbols), files.symbols);
  d.state = readState(util::readFile(files.state), files.state, d.symbols, d.objects);
  d.state_where.file = files.state;
  for (const std::string& name : more_objects)
    if (!d.objects.find(name))
      d.objects.intern(name);
  d.state.setObjectCount(d.objects.size());
  checkArgumentWidths(d.symbols, d.objects.size());
  d.rules =
      readRules(util::readFile(files.rules), files.rules, d.symbols, d.objects, NewObjects::Reject);
  d.rules.ensureDefaultRule();
  d.goal = readGoal(util::readFile(files.reward), files.reward, d.symbols, d.objects,
                    NewObjects::Reject);
  return d;
}

}  // namespace nidplan::relational::io
