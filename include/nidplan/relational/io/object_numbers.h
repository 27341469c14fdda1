#pragma once
// Numbered objects and their names. libPRADA names objects by numbers only, so a problem whose
// objects have names (robot_table's a, table; every PPDDL problem's) is written with numbers
// 60, 61, ... and a side file, objects.dat, that keeps each number's name. nidplan reads the
// side file first, so the numbered files read back to the named objects, in the same order,
// and plans and messages speak in names; libPRADA never opens it.
//
// The side file: one object a line, in the problem's object order, `NUMBER NAME`; `#` starts
// a comment. Its order is the object order, also for objects no literal of the state names
// (libPRADA's state file has no object list to say so).

#include <string>

#include "nidplan/relational/object.h"

namespace nidplan::relational::io {

/// The side file's name in a problem folder.
inline constexpr const char* kObjectNamesFile = "objects.dat";
/// The first number given to an object (libPRADA's examples number objects from 60).
constexpr int kFirstObjectNumber = 60;

/// A table whose names are the numbers 60, 61, ... of `named`'s objects, in order; writing with
/// it gives numbered files.
ObjectTable numberedObjects(const ObjectTable& named);

/// The side file for `named` (numbered as numberedObjects numbers it).
std::string writeObjectNames(const ObjectTable& named);

/// Reads a side file into an empty table: its names in order, each also found by its number.
/// Errors (FILE:LINE:COL) for a number that is not a whole number, a name missing or given
/// twice, a number given twice, anything after the name.
void readObjectNames(const std::string& text, const std::string& file, ObjectTable& objects);

}  // namespace nidplan::relational::io
