#include "aerie/fdm/xml.hpp"
