#include "cmgp/domain/Plan.h"

namespace cmgp {

const char* planEventName(PlanEvent event) {
    switch (event) {
        case PlanEvent::kStart:
            return "start";
        case PlanEvent::kMove:
            return "move";
        case PlanEvent::kRelocate:
            return "relocate";
    }
    return "?";
}

}  // namespace cmgp
