#pragma once
// Whether standard error is a terminal: progress bars redraw themselves in place (\r) only
// there; into a file or a pipe they write a line now and then instead.
#include <cstdio>

#include <unistd.h>

namespace photogonio {

inline bool stderr_is_terminal() { return ::isatty(::fileno(stderr)) == 1; }

}  // namespace photogonio
