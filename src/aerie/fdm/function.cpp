// FIRST COMMIT STUB: declarations only; the compiler follows.
#include "aerie/fdm/function.hpp"
