// Fixture of Layering.TheCheckFindsIncludesThatGoUp: geometry must not include mechanics.
#include "cmgp/mechanics/ModeQp.h"
