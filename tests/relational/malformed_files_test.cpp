// The malformed-file corpus: every file in tests/data/malformed says in its header which kind of
// file it is ("# kind: rules"), which objects exist ("# objects: 60 61"), which symbols it uses
// if not the desktop world's ("# symbols: PATH"), and the error it must give
// ("# expect: LINE:COL: message"). Reading it must throw exactly that, never crash.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"

using namespace nidplan::relational;
using namespace nidplan::relational::io;

namespace {

std::string header(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  const std::string tag = "# " + key + ": ";
  while (std::getline(in, line))
    if (line.rfind(tag, 0) == 0)
      return line.substr(tag.size());
  return "";
}

void parse(const std::string& path, const std::string& kind, const std::string& text,
           const SymbolTable& symbols, const std::string& objects_line) {
  ObjectTable objects;
  std::istringstream names(objects_line);
  for (std::string n; names >> n;)
    objects.intern(n);
  const NewObjects policy = objects_line.empty() ? NewObjects::Add : NewObjects::Reject;
  if (kind == "symbols")
    readSymbols(text, path);
  else if (kind == "rules")
    readRules(text, path, symbols, objects, policy);
  else if (kind == "state")
    readState(text, path, symbols, objects, policy);
  else if (kind == "reward")
    readGoal(text, path, symbols, objects, policy);
  else
    FAIL() << path << ": unknown kind '" << kind << "'";
}

}  // namespace

TEST(MalformedFiles, EveryFileGivesItsExpectedError) {
  const std::string dir = std::string(NIDPLAN_TEST_DATA) + "/malformed";
  const std::string sym = std::string(NIDPLAN_SOURCE_DIR) + "/domains/desktop/symbols.dat";
  const SymbolTable symbols = readSymbols(nidplan::util::readFile(sym), sym);
  std::size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    const std::string text = nidplan::util::readFile(path);
    const std::string kind = header(text, "kind");
    const std::string expect = header(text, "expect");
    ASSERT_FALSE(expect.empty()) << path << " has no '# expect:' line";
    const std::string own = header(text, "symbols");  // another domain's symbols, if named
    const std::string own_path = std::string(NIDPLAN_SOURCE_DIR) + "/" + own;
    const SymbolTable other =
        own.empty() ? SymbolTable() : readSymbols(nidplan::util::readFile(own_path), own_path);
    try {
      parse(path, kind, text, own.empty() ? symbols : other, header(text, "objects"));
      ADD_FAILURE() << path << ": no error, expected " << expect;
    } catch (const nidplan::util::InputError& e) {
      const std::string want = path + ":" + expect;
      EXPECT_EQ(std::string(e.what()).substr(0, want.size()), want) << "file " << path;
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": wrong exception type: " << e.what();
    }
    ++checked;
  }
  EXPECT_GE(checked, 30u);
}
