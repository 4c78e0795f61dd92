/* api_header_c11 / api_header_cxx17: evd.h must compile on its own (nothing included before it)
 * as C11 and as C++17 with -Wall -Wextra -Wpedantic -Werror. This file is the whole TU. */
#include <evd.h>
