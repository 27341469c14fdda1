# Sourced by tools/demo and tools/check-examples: where the IPPC competition problems are. They
# are not nidplan's to ship; NIDPLAN_IPPC_DIR names their folder (relative: from the repository
# root), as for the tests (tests/support/ippc_problems.h, docs/planners.md). CTest passes the
# folder CMake was configured with as NIDPLAN_IPPC_DEFAULT_DIR.

nidplan_ippc_dir() {
  local root dir
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  dir=${NIDPLAN_IPPC_DIR:-${NIDPLAN_IPPC_DEFAULT_DIR:-}}
  # the default is CMake's (the top-level CMakeLists.txt), read from there so that the two agree
  [ -n "$dir" ] || dir=$(sed -n 's/^set(NIDPLAN_IPPC_DIR "\([^"]*\)".*/\1/p' "$root/CMakeLists.txt")
  case $dir in
    /*) ;;
    *) dir=$root/$dir ;;
  esac
  echo "$dir"
}

# nidplan_ippc_missing: 0 (with a message on stderr saying what to fetch) when they are not there
nidplan_ippc_missing() {
  local dir
  dir=$(nidplan_ippc_dir)
  [ -f "$dir/ippc2008/triangle-tireworld/p01.pddl" ] && return 1
  echo "nidplan: the IPPC problems are not in $dir: fetch the IPPC 2004/2006/2008 competition" \
    "PPDDL files (the ippc-2008 repository or the mdpsim distribution; the public repository" \
    "luisenp/mdp-lib has them in data/ppddl) and point NIDPLAN_IPPC_DIR at the folder that" \
    "holds ippc2006/tireworld and ippc2008/{triangle-tireworld,blocksworld,ex-blocksworld}" >&2
  return 0
}
