#pragma once
// Files of the gooch distribution the command reads at run time: the paper
// suite (`gooch figures`' default) and the bench plot scripts. Found from
// where the running executable is, never from a path compiled in, so that an
// installed prefix can move and knows nothing of the tree it was built in:
//   <exe>/<bindir to datadir>/gooch/<relative>  an installed gooch (share/gooch/)
//   <exe>/<build folder to source>/<relative>   the gooch of a build tree
//   $GOOCH_SOURCE_DIR/<relative>                 a source tree named (test binaries, which lie deeper)
// (both are relative paths fixed at configure time: harness/core/CMakeLists.txt).

#include <filesystem>
#include <string>

namespace gooch {

// The first of the places above holding `relative` (e.g. "references/paper");
// when none does, the installed one, so that a message names where it belongs.
std::filesystem::path data_file(const std::string& relative);

}  // namespace gooch
