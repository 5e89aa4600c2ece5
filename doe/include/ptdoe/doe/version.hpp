#pragma once
// What `doe --version` prints: the version, the commit the binary was built from, the compiler
// and the versions of the libraries it uses.

#include <string>

namespace ptdoe::doe {

std::string version_text();

}  // namespace ptdoe::doe
