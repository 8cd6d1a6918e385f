// Fixture of Layering.TheCheckFindsIncludesThatGoUp: the core must not include OMPL.
#include <ompl/base/State.h>
